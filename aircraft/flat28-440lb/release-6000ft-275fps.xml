<?xml version="1.0"?>
<!-- Release: level at 6000 ft, 275 ft/s, heading 0 deg. -->
<initialize name="release-6000ft-275fps">
  <ubody unit="FT/SEC">275</ubody>
  <latitude unit="DEG">0.0</latitude>
  <longitude unit="DEG">0.0</longitude>
  <psi unit="DEG">0</psi>
  <altitude unit="FT">6000</altitude>
</initialize>
