<?xml version="1.0"?>
<!--
  The parachute's forces on a JSBSim model, applied at the riser attachment
  (here the CG). jsbchute sets their magnitudes (and the direction of
  parachute-normal) at every step of the inflation:
  - parachute-drag, WIND frame, against the air-relative velocity:
    1/2 rho v^2 (C_D S)(T), JSBSim's qbar times parachute/drag-area-ft2.
  - parachute-mass, WIND frame: the included and apparent air mass terms of
    eqn 1 along the path, (dm/dt) v + m_air (dv/dt).
  - parachute-normal, LOCAL (north-east-down) frame: the air mass's share of
    the acceleration normal to the path, -m_air a_n.
-->
<external_reactions>
  <force name="parachute-drag" frame="WIND">
    <function>
      <product>
        <property>aero/qbar-psf</property>
        <property>parachute/drag-area-ft2</property>
      </product>
    </function>
    <location unit="IN"><x>0</x><y>0</y><z>0</z></location>
    <direction><x>-1</x><y>0</y><z>0</z></direction>
  </force>
  <force name="parachute-mass" frame="WIND">
    <location unit="IN"><x>0</x><y>0</y><z>0</z></location>
    <direction><x>-1</x><y>0</y><z>0</z></direction>
  </force>
  <force name="parachute-normal" frame="LOCAL">
    <location unit="IN"><x>0</x><y>0</y><z>0</z></location>
    <direction><x>0</x><y>0</y><z>1</z></direction>
  </force>
</external_reactions>
