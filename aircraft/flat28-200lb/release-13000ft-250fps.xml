<?xml version="1.0"?>
<!-- Release: level at 13000 ft, 250 ft/s, heading 0 deg. -->
<initialize name="release-13000ft-250fps">
  <ubody unit="FT/SEC">250</ubody>
  <latitude unit="DEG">0.0</latitude>
  <longitude unit="DEG">0.0</longitude>
  <psi unit="DEG">0</psi>
  <altitude unit="FT">13000</altitude>
</initialize>
