<?xml version="1.0"?>
<!-- Release: level at 21000 ft, 400 ft/s, heading 0 deg. -->
<initialize name="release-21000ft-400fps">
  <ubody unit="FT/SEC">400</ubody>
  <latitude unit="DEG">0.0</latitude>
  <longitude unit="DEG">0.0</longitude>
  <psi unit="DEG">0</psi>
  <altitude unit="FT">21000</altitude>
</initialize>
