<?xml version="1.0"?>
<!--
  A 2,200 lb A-22 container under a G-12E, released eastbound at 1,500 ft and 220 ft/s
  (about 130 knots) with a 15 ft static line: deployment is commanded when the load is
  15 ft from the aircraft, which flies on level at the release velocity.
-->
<runscript name="g12-a22 static-line drop">
  <use aircraft="g12-a22" initialize="release-1500ft-220fps"/>
  <run start="0.0" end="600" dt="0.00833333">
    <event name="static line stretched">
      <condition>parachute/aircraft-distance-ft ge 15.0</condition>
      <set name="parachute/deploy-cmd" value="1"/>
    </event>
  </run>
</runscript>
