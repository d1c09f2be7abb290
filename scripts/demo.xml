<?xml version="1.0"?>
<!--
  The default demonstration of jsbchute drop: the paper's 200 lb test vehicle under its 28 ft
  flat canopy, released level at 13,000 ft and 250 ft/s, deployed 1 s after release.
-->
<runscript name="jsbchute demo: flat28-200lb at 13,000 ft">
  <use aircraft="flat28-200lb" initialize="release-13000ft-250fps"/>
  <run start="0.0" end="1800" dt="0.00833333">
    <event name="deploy">
      <description>Deployment 1 s after release.</description>
      <condition>simulation/sim-time-sec ge 1.0</condition>
      <set name="parachute/deploy-cmd" value="1"/>
    </event>
  </run>
</runscript>
