<?xml version="1.0"?>
<!--
  Ground contact shared by the flat28-* test vehicles (included by their
  <ground_reactions file="../flat28-common/ground-reactions.xml"/>): one structural contact
  at the bottom of the 2 ft cylinder, 12 in below the CG.
-->
<ground_reactions>
  <contact type="STRUCTURE" name="BOTTOM">
    <location unit="IN"><x>0</x><y>0</y><z>-12</z></location>
    <static_friction>0.8</static_friction>
    <dynamic_friction>0.5</dynamic_friction>
    <spring_coeff unit="LBS/FT">20000</spring_coeff>
    <damping_coeff unit="LBS/FT/SEC">2000</damping_coeff>
  </contact>
</ground_reactions>
