<?xml version="1.0"?>
<!--
  The parachutes' forces on a JSBSim model, applied at the riser attachment (jsbchute
  sets the forces' locations to the model's parachutes/attach-x-in, -y-in and -z-in
  when it declares them, else to its CG). Written by jsbchute.coupling.reactions (run
  python -m jsbchute.coupling.reactions in the JSBSim root to write it again); its docstring
  explains it.
  This file flies 2 canopies (slots 1 to 2); parachute-reactions.xml flies four, and a model with
  fewer canopies may include parachute-reactions-1.xml or -2.xml, which load and step faster.

  Each canopy of a drop has a slot parachutes/slot-K/ whose constants jsbchute writes at
  each opening; the functions below evaluate its inflation schedule every step - drag
  area (C_D S)(T), the included plus apparent air mass (eqns 8 and 9) and its rate - and
  their sums, which the forces apply:

  - parachute-drag (WIND frame, against the air-relative velocity):
    D = qbar (C_D S)(T).
  - parachute-mass (WIND frame): (dm/dt) v + m_air a_t, the air mass terms of eqn 1
    along the path, with the system's acceleration along the path
    a_t = (M_b g sin(gamma) + X_t - D_b - D - (dm/dt) v) / (M_b + m_air),
    M_b the model's mass, D_b its own aerodynamic drag, X_t its other external
    reactions and the planet rotation's inertial forces on M_b along the path
    (written by jsbchute), gamma the air-relative flight path angle below the
    horizontal, sin(gamma) = (v_down - wind_down) / v.
  - parachute-normal-north, -east, -down (LOCAL frame): the air mass's share of the
    acceleration across the path, m_air M_b g cos(gamma) / (M_b + m_air) along the unit
    normal, as m_air M_b g / (M_b + m_air) times (sin(gamma) e_n, sin(gamma) e_e,
    -cos(gamma)^2), e the path's unit vector.

  JSBSim publishes only the sum of all external reactions (forces/fb*-external-lbs),
  so each force's function also copies its value to external_reactions/NAME/magnitude-lbs:
  jsbchute rebuilds the parachutes' own force on the payload from these, whatever
  other external reactions the model has.
-->
<external_reactions>
  <property>parachutes/slot-1/inflating</property>
  <property>parachutes/slot-1/start-time-sec</property>
  <property value="1.0">parachutes/slot-1/filling-time-sec</property>
  <property value="1.0">parachutes/slot-1/area-exponent</property>
  <property>parachutes/slot-1/start-area-fraction</property>
  <property value="1.0">parachutes/slot-1/end-area-fraction</property>
  <property>parachutes/slot-1/start-drag-area-ft2</property>
  <property>parachutes/slot-1/end-drag-area-ft2</property>
  <property>parachutes/slot-1/air-mass-scale-ft3</property>
  <property>parachutes/slot-1/drag-area-ft2</property>
  <property>parachutes/slot-1/air-mass-slugs</property>
  <property>parachutes/slot-1/air-mass-rate-slugs_sec</property>
  <property>parachutes/slot-2/inflating</property>
  <property>parachutes/slot-2/start-time-sec</property>
  <property value="1.0">parachutes/slot-2/filling-time-sec</property>
  <property value="1.0">parachutes/slot-2/area-exponent</property>
  <property>parachutes/slot-2/start-area-fraction</property>
  <property value="1.0">parachutes/slot-2/end-area-fraction</property>
  <property>parachutes/slot-2/start-drag-area-ft2</property>
  <property>parachutes/slot-2/end-drag-area-ft2</property>
  <property>parachutes/slot-2/air-mass-scale-ft3</property>
  <property>parachutes/slot-2/drag-area-ft2</property>
  <property>parachutes/slot-2/air-mass-slugs</property>
  <property>parachutes/slot-2/air-mass-rate-slugs_sec</property>
  <property>parachutes/air-mass-slugs</property>
  <property>parachutes/aircraft-distance-ft</property>
  <property>parachutes/other-force-along-path-lbs</property>
  <property>parachutes/path-down</property>
  <property>parachutes/release/time-sec</property>
  <property>parachutes/release/altitude-ft</property>
  <property>parachutes/release/v-north-fps</property>
  <property>parachutes/release/v-east-fps</property>
  <property>parachutes/air-mass-acts</property>
  <property>parachutes/wind/follows</property>
  <property>parachutes/wind/altitude-ft</property>
  <property>parachutes/wind/north-fps</property>
  <property>parachutes/wind/north-gradient-fps_ft</property>
  <property>parachutes/wind/east-fps</property>
  <property>parachutes/wind/east-gradient-fps_ft</property>
  <property value="1.0">parachutes/release/distance-wanted</property>
  <property>parachutes/riser/tracking</property>
  <property>parachutes/riser/canopy-share</property>
  <property>parachutes/riser/peak-lbs</property>
  <property>parachutes/riser/peak-time-sec</property>
  <property>external_reactions/parachute-drag/magnitude-lbs</property>
  <property>external_reactions/parachute-mass/magnitude-lbs</property>
  <property>external_reactions/parachute-normal-north/magnitude-lbs</property>
  <property>external_reactions/parachute-normal-east/magnitude-lbs</property>
  <property>external_reactions/parachute-normal-down/magnitude-lbs</property>
  <function name="parachutes/slot-1/area-fraction"><ifthen><property>parachutes/slot-1/inflating</property><sum><property>parachutes/slot-1/start-area-fraction</property><product><difference><property>parachutes/slot-1/end-area-fraction</property><property>parachutes/slot-1/start-area-fraction</property></difference><pow><min><max><quotient><difference><property>simulation/sim-time-sec</property><property>parachutes/slot-1/start-time-sec</property></difference><property>parachutes/slot-1/filling-time-sec</property></quotient><value>0.0</value></max><value>1.0</value></min><property>parachutes/slot-1/area-exponent</property></pow></product></sum><value>0.0</value></ifthen></function>
  <function copyto="parachutes/slot-1/drag-area-ft2"><ifthen><property>parachutes/slot-1/inflating</property><sum><property>parachutes/slot-1/start-drag-area-ft2</property><product><difference><property>parachutes/slot-1/end-drag-area-ft2</property><property>parachutes/slot-1/start-drag-area-ft2</property></difference><pow><min><max><quotient><difference><property>simulation/sim-time-sec</property><property>parachutes/slot-1/start-time-sec</property></difference><property>parachutes/slot-1/filling-time-sec</property></quotient><value>0.0</value></max><value>1.0</value></min><property>parachutes/slot-1/area-exponent</property></pow></product></sum><property>parachutes/slot-1/drag-area-ft2</property></ifthen></function>
  <function copyto="parachutes/slot-1/air-mass-slugs"><ifthen><property>parachutes/slot-1/inflating</property><ifthen><nq><property>parachutes/slot-1/air-mass-scale-ft3</property><value>0.0</value></nq><product><property>atmosphere/rho-slugs_ft3</property><property>parachutes/slot-1/air-mass-scale-ft3</property><sum><product><value>0.06754745576155852</value><max><difference><value>1.058</value><quotient><pow><difference><property>parachutes/slot-1/area-fraction</property><value>1.31</value></difference><value>2.0</value></pow><value>1.62</value></quotient></difference><value>0.0</value></max></product><product><value>0.025330295910584444</value><pow><property>parachutes/slot-1/area-fraction</property><value>1.5</value></pow></product></sum></product><value>0.0</value></ifthen><property>parachutes/slot-1/air-mass-slugs</property></ifthen></function>
  <function copyto="parachutes/slot-1/air-mass-rate-slugs_sec"><ifthen><property>parachutes/slot-1/inflating</property><ifthen><and><nq><property>parachutes/slot-1/air-mass-scale-ft3</property><value>0.0</value></nq><le><quotient><difference><property>simulation/sim-time-sec</property><property>parachutes/slot-1/start-time-sec</property></difference><property>parachutes/slot-1/filling-time-sec</property></quotient><value>1.000000001</value></le></and><quotient><product><property>atmosphere/rho-slugs_ft3</property><property>parachutes/slot-1/air-mass-scale-ft3</property><sum><ifthen><gt><difference><value>1.058</value><quotient><pow><difference><property>parachutes/slot-1/area-fraction</property><value>1.31</value></difference><value>2.0</value></pow><value>1.62</value></quotient></difference><value>0.0</value></gt><product><value>-0.08339192069328212</value><difference><property>parachutes/slot-1/area-fraction</property><value>1.31</value></difference></product><value>0.0</value></ifthen><product><value>0.037995443865876666</value><pow><property>parachutes/slot-1/area-fraction</property><value>0.5</value></pow></product></sum><difference><property>parachutes/slot-1/end-area-fraction</property><property>parachutes/slot-1/start-area-fraction</property></difference><product><property>parachutes/slot-1/area-exponent</property><pow><min><max><quotient><difference><property>simulation/sim-time-sec</property><property>parachutes/slot-1/start-time-sec</property></difference><property>parachutes/slot-1/filling-time-sec</property></quotient><value>0.0</value></max><value>1.0</value></min><difference><property>parachutes/slot-1/area-exponent</property><value>1.0</value></difference></pow></product></product><property>parachutes/slot-1/filling-time-sec</property></quotient><value>0.0</value></ifthen><value>0.0</value></ifthen></function>
  <function name="parachutes/slot-2/area-fraction"><ifthen><property>parachutes/slot-2/inflating</property><sum><property>parachutes/slot-2/start-area-fraction</property><product><difference><property>parachutes/slot-2/end-area-fraction</property><property>parachutes/slot-2/start-area-fraction</property></difference><pow><min><max><quotient><difference><property>simulation/sim-time-sec</property><property>parachutes/slot-2/start-time-sec</property></difference><property>parachutes/slot-2/filling-time-sec</property></quotient><value>0.0</value></max><value>1.0</value></min><property>parachutes/slot-2/area-exponent</property></pow></product></sum><value>0.0</value></ifthen></function>
  <function copyto="parachutes/slot-2/drag-area-ft2"><ifthen><property>parachutes/slot-2/inflating</property><sum><property>parachutes/slot-2/start-drag-area-ft2</property><product><difference><property>parachutes/slot-2/end-drag-area-ft2</property><property>parachutes/slot-2/start-drag-area-ft2</property></difference><pow><min><max><quotient><difference><property>simulation/sim-time-sec</property><property>parachutes/slot-2/start-time-sec</property></difference><property>parachutes/slot-2/filling-time-sec</property></quotient><value>0.0</value></max><value>1.0</value></min><property>parachutes/slot-2/area-exponent</property></pow></product></sum><property>parachutes/slot-2/drag-area-ft2</property></ifthen></function>
  <function copyto="parachutes/slot-2/air-mass-slugs"><ifthen><property>parachutes/slot-2/inflating</property><ifthen><nq><property>parachutes/slot-2/air-mass-scale-ft3</property><value>0.0</value></nq><product><property>atmosphere/rho-slugs_ft3</property><property>parachutes/slot-2/air-mass-scale-ft3</property><sum><product><value>0.06754745576155852</value><max><difference><value>1.058</value><quotient><pow><difference><property>parachutes/slot-2/area-fraction</property><value>1.31</value></difference><value>2.0</value></pow><value>1.62</value></quotient></difference><value>0.0</value></max></product><product><value>0.025330295910584444</value><pow><property>parachutes/slot-2/area-fraction</property><value>1.5</value></pow></product></sum></product><value>0.0</value></ifthen><property>parachutes/slot-2/air-mass-slugs</property></ifthen></function>
  <function copyto="parachutes/slot-2/air-mass-rate-slugs_sec"><ifthen><property>parachutes/slot-2/inflating</property><ifthen><and><nq><property>parachutes/slot-2/air-mass-scale-ft3</property><value>0.0</value></nq><le><quotient><difference><property>simulation/sim-time-sec</property><property>parachutes/slot-2/start-time-sec</property></difference><property>parachutes/slot-2/filling-time-sec</property></quotient><value>1.000000001</value></le></and><quotient><product><property>atmosphere/rho-slugs_ft3</property><property>parachutes/slot-2/air-mass-scale-ft3</property><sum><ifthen><gt><difference><value>1.058</value><quotient><pow><difference><property>parachutes/slot-2/area-fraction</property><value>1.31</value></difference><value>2.0</value></pow><value>1.62</value></quotient></difference><value>0.0</value></gt><product><value>-0.08339192069328212</value><difference><property>parachutes/slot-2/area-fraction</property><value>1.31</value></difference></product><value>0.0</value></ifthen><product><value>0.037995443865876666</value><pow><property>parachutes/slot-2/area-fraction</property><value>0.5</value></pow></product></sum><difference><property>parachutes/slot-2/end-area-fraction</property><property>parachutes/slot-2/start-area-fraction</property></difference><product><property>parachutes/slot-2/area-exponent</property><pow><min><max><quotient><difference><property>simulation/sim-time-sec</property><property>parachutes/slot-2/start-time-sec</property></difference><property>parachutes/slot-2/filling-time-sec</property></quotient><value>0.0</value></max><value>1.0</value></min><difference><property>parachutes/slot-2/area-exponent</property><value>1.0</value></difference></pow></product></product><property>parachutes/slot-2/filling-time-sec</property></quotient><value>0.0</value></ifthen><value>0.0</value></ifthen></function>
  <function copyto="parachutes/air-mass-slugs"><sum><property>parachutes/slot-1/air-mass-slugs</property><property>parachutes/slot-2/air-mass-slugs</property></sum></function>
  <function name="parachutes/air-mass-rate-slugs_sec"><sum><property>parachutes/slot-1/air-mass-rate-slugs_sec</property><property>parachutes/slot-2/air-mass-rate-slugs_sec</property></sum></function>
  <function copyto="parachutes/aircraft-distance-ft"><ifthen><property>parachutes/release/distance-wanted</property><pow><sum><pow><difference><property>position/from-start-neu-n-ft</property><product><property>parachutes/release/v-north-fps</property><difference><property>simulation/sim-time-sec</property><property>parachutes/release/time-sec</property></difference></product></difference><value>2.0</value></pow><pow><difference><property>position/from-start-neu-e-ft</property><product><property>parachutes/release/v-east-fps</property><difference><property>simulation/sim-time-sec</property><property>parachutes/release/time-sec</property></difference></product></difference><value>2.0</value></pow><pow><difference><property>position/h-sl-ft</property><property>parachutes/release/altitude-ft</property></difference><value>2.0</value></pow></sum><value>0.5</value></pow><property>parachutes/aircraft-distance-ft</property></ifthen></function>
  <function copyto="atmosphere/wind-north-fps"><ifthen><property>parachutes/wind/follows</property><sum><property>parachutes/wind/north-fps</property><product><property>parachutes/wind/north-gradient-fps_ft</property><difference><sum><property>position/h-sl-ft</property><product><property>velocities/h-dot-fps</property><property>simulation/dt</property></product></sum><property>parachutes/wind/altitude-ft</property></difference></product></sum><property>atmosphere/wind-north-fps</property></ifthen></function>
  <function copyto="atmosphere/wind-east-fps"><ifthen><property>parachutes/wind/follows</property><sum><property>parachutes/wind/east-fps</property><product><property>parachutes/wind/east-gradient-fps_ft</property><difference><sum><property>position/h-sl-ft</property><product><property>velocities/h-dot-fps</property><property>simulation/dt</property></product></sum><property>parachutes/wind/altitude-ft</property></difference></product></sum><property>atmosphere/wind-east-fps</property></ifthen></function>
  <function name="parachutes/riser/force-lbs" type="post"><ifthen><property>parachutes/riser/tracking</property><pow><sum><pow><difference><property>forces/fbx-external-lbs</property><product><property>parachutes/riser/canopy-share</property><sum><property>forces/fbx-aero-lbs</property><property>forces/fbx-external-lbs</property></sum></product></difference><value>2.0</value></pow><pow><difference><property>forces/fby-external-lbs</property><product><property>parachutes/riser/canopy-share</property><sum><property>forces/fby-aero-lbs</property><property>forces/fby-external-lbs</property></sum></product></difference><value>2.0</value></pow><pow><difference><property>forces/fbz-external-lbs</property><product><property>parachutes/riser/canopy-share</property><sum><property>forces/fbz-aero-lbs</property><property>forces/fbz-external-lbs</property></sum></product></difference><value>2.0</value></pow></sum><value>0.5</value></pow><value>0.0</value></ifthen></function>
  <function copyto="parachutes/riser/peak-time-sec" type="post"><ifthen><property>parachutes/riser/tracking</property><ifthen><gt><property>parachutes/riser/force-lbs</property><property>parachutes/riser/peak-lbs</property></gt><property>simulation/sim-time-sec</property><property>parachutes/riser/peak-time-sec</property></ifthen><property>parachutes/riser/peak-time-sec</property></ifthen></function>
  <function copyto="parachutes/riser/peak-lbs" type="post"><ifthen><property>parachutes/riser/tracking</property><max><property>parachutes/riser/peak-lbs</property><property>parachutes/riser/force-lbs</property></max><property>parachutes/riser/peak-lbs</property></ifthen></function>
  <function copyto="parachutes/air-mass-acts"><or><nq><property>parachutes/air-mass-slugs</property><value>0.0</value></nq><nq><property>parachutes/air-mass-rate-slugs_sec</property><value>0.0</value></nq></or></function>
  <function name="parachutes/path-north"><ifthen><property>parachutes/air-mass-acts</property><quotient><difference><property>velocities/v-north-fps</property><property>atmosphere/total-wind-north-fps</property></difference><property>velocities/vt-fps</property></quotient><value>0.0</value></ifthen></function>
  <function name="parachutes/path-east"><ifthen><property>parachutes/air-mass-acts</property><quotient><difference><property>velocities/v-east-fps</property><property>atmosphere/total-wind-east-fps</property></difference><property>velocities/vt-fps</property></quotient><value>0.0</value></ifthen></function>
  <function copyto="parachutes/path-down"><ifthen><property>parachutes/air-mass-acts</property><quotient><difference><property>velocities/v-down-fps</property><property>atmosphere/total-wind-down-fps</property></difference><property>velocities/vt-fps</property></quotient><value>0.0</value></ifthen></function>
  <function name="parachutes/air-mass-share-lbs"><ifthen><property>parachutes/air-mass-acts</property><quotient><product><property>parachutes/air-mass-slugs</property><property>inertia/mass-slugs</property><property>accelerations/gravity-ft_sec2</property></product><sum><property>inertia/mass-slugs</property><property>parachutes/air-mass-slugs</property></sum></quotient><value>0.0</value></ifthen></function>
  <force name="parachute-drag" frame="WIND"><function copyto="external_reactions/parachute-drag/magnitude-lbs"><product><property>aero/qbar-psf</property><sum name="parachutes/drag-area-ft2"><property>parachutes/slot-1/drag-area-ft2</property><property>parachutes/slot-2/drag-area-ft2</property></sum></product></function><location unit="IN"><x>0</x><y>0</y><z>0</z></location><direction><x>-1</x><y>0</y><z>0</z></direction></force>
  <force name="parachute-mass" frame="WIND"><function copyto="external_reactions/parachute-mass/magnitude-lbs"><ifthen><property>parachutes/air-mass-acts</property><sum><product><property>parachutes/air-mass-rate-slugs_sec</property><property>velocities/vt-fps</property></product><product><property>parachutes/air-mass-slugs</property><quotient><difference><sum><product><property>inertia/mass-slugs</property><property>accelerations/gravity-ft_sec2</property><property>parachutes/path-down</property></product><property>parachutes/other-force-along-path-lbs</property></sum><sum><property>forces/fwx-aero-lbs</property><property>external_reactions/parachute-drag/magnitude-lbs</property><product><property>parachutes/air-mass-rate-slugs_sec</property><property>velocities/vt-fps</property></product></sum></difference><sum><property>inertia/mass-slugs</property><property>parachutes/air-mass-slugs</property></sum></quotient></product></sum><value>0.0</value></ifthen></function><location unit="IN"><x>0</x><y>0</y><z>0</z></location><direction><x>-1</x><y>0</y><z>0</z></direction></force>
  <force name="parachute-normal-north" frame="LOCAL"><function copyto="external_reactions/parachute-normal-north/magnitude-lbs"><product><property>parachutes/air-mass-share-lbs</property><property>parachutes/path-down</property><property>parachutes/path-north</property></product></function><location unit="IN"><x>0</x><y>0</y><z>0</z></location><direction><x>1</x><y>0</y><z>0</z></direction></force>
  <force name="parachute-normal-east" frame="LOCAL"><function copyto="external_reactions/parachute-normal-east/magnitude-lbs"><product><property>parachutes/air-mass-share-lbs</property><property>parachutes/path-down</property><property>parachutes/path-east</property></product></function><location unit="IN"><x>0</x><y>0</y><z>0</z></location><direction><x>0</x><y>1</y><z>0</z></direction></force>
  <force name="parachute-normal-down" frame="LOCAL"><function copyto="external_reactions/parachute-normal-down/magnitude-lbs"><product><property>parachutes/air-mass-share-lbs</property><difference><product><property>parachutes/path-down</property><property>parachutes/path-down</property></product><value>1.0</value></difference></product></function><location unit="IN"><x>0</x><y>0</y><z>0</z></location><direction><x>0</x><y>0</y><z>1</z></direction></force>
</external_reactions>
