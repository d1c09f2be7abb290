<?xml version="1.0"?>
<fdm_config name="flat28-200lb" version="2.0" release="BETA">
  <fileheader>
    <author>jsbchute</author>
    <filecreationdate>2026-12-14</filecreationdate>
    <description>200 lb suspended weight under a 28 ft solid flat circular parachute: a test
      vehicle of the USAF field tests tabulated by Heinrich (1972), Table I.</description>
    <reference refID="Heinrich 1972" author="H. G. Heinrich"
      title="A linearised theory of parachute opening dynamics, The Aeronautical Journal 76 (744)"
      date="December 1972"/>
    <note>The paper gives the suspended weight and the canopy; the vehicle's shape is not given.
      It is modelled as a cylinder 2 ft across and 3 ft long (inertia of a uniform cylinder) with a
      bluff-body drag coefficient of 0.8 on its 3.14 ft^2 frontal area.</note>
  </fileheader>
  <metrics>
    <wingarea unit="FT2">3.14</wingarea>
    <wingspan unit="FT">2.0</wingspan>
    <chord unit="FT">2.0</chord>
    <location name="AERORP" unit="IN"><x>0</x><y>0</y><z>0</z></location>
  </metrics>
  <mass_balance>
    <ixx unit="SLUG*FT2">3.1</ixx>
    <iyy unit="SLUG*FT2">6.2</iyy>
    <izz unit="SLUG*FT2">6.2</izz>
    <emptywt unit="LBS">200</emptywt>
    <location name="CG" unit="IN"><x>0</x><y>0</y><z>0</z></location>
  </mass_balance>
  <ground_reactions>
    <contact type="STRUCTURE" name="BOTTOM">
      <location unit="IN"><x>0</x><y>0</y><z>-12</z></location>
      <static_friction>0.8</static_friction>
      <dynamic_friction>0.5</dynamic_friction>
      <spring_coeff unit="LBS/FT">20000</spring_coeff>
      <damping_coeff unit="LBS/FT/SEC">2000</damping_coeff>
    </contact>
  </ground_reactions>
  <system file="parachute-flat28"/>
  <external_reactions file="../../systems/parachute-reactions.xml"/>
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
</fdm_config>
