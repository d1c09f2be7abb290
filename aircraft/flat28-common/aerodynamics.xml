<?xml version="1.0"?>
<!--
  Aerodynamics of the payload shared by the flat28-* test vehicles (included by their
  <aerodynamics file="../flat28-common/aerodynamics.xml"/>): a bluff body's drag on the
  reference area of metrics.xml. The parachute's forces are the external reactions of
  systems/parachute-reactions.xml.
-->
<aerodynamics>
  <!-- Body drag coefficient of the payload on its frontal area (assumed: a bluff body). -->
  <property value="0.8">aero/payload-cd</property>
  <axis name="DRAG">
    <function name="aero/force/drag">
      <product>
        <property>aero/qbar-psf</property>
        <property>metrics/Sw-sqft</property>
        <property>aero/payload-cd</property>
      </product>
    </function>
  </axis>
  <!-- A bluff body with its riser at the CG: no aerodynamic moments. -->
  <axis name="PITCH"/>
</aerodynamics>
