<?xml version="1.0"?>
<!--
  Field-test condition of Heinrich (1972), Table I: 200 lb suspended weight under the
  28 ft solid flat canopy at 6000 ft, released at 250 ft/s and deployed 0.5 s later.
-->
<runscript name="flat28-200lb at 6000 ft">
  <use aircraft="flat28-200lb" initialize="release-6000ft-250fps"/>
  <run start="0.0" end="1800" dt="0.00833333">
    <event name="Table IV porosity">
      <condition>simulation/sim-time-sec ge 0.0</condition>
      <set name="parachute/porosity" value="0.0505"/>
    </event>
    <event name="deploy">
      <description>Deployment 0.5 s after release.</description>
      <condition>simulation/sim-time-sec ge 0.5</condition>
      <set name="parachute/deploy-cmd" value="1"/>
    </event>
  </run>
</runscript>
