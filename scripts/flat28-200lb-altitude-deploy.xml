<?xml version="1.0"?>
<!--
  Deployment at an altitude: the 200 lb test vehicle released at 1,500 ft and 220 ft/s falls
  freely until it passes 1,200 ft above the ground.
-->
<runscript name="flat28-200lb deployed at 1,200 ft AGL">
  <use aircraft="flat28-200lb" initialize="release-1500ft-220fps"/>
  <run start="0.0" end="600" dt="0.00833333">
    <event name="deploy at altitude">
      <condition>position/h-agl-ft le 1200</condition>
      <set name="parachute/deploy-cmd" value="1"/>
    </event>
  </run>
</runscript>
