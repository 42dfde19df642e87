<?xml version="1.0"?>
<!-- washout's FlightGear protocol: copy into FlightGear's Protocol/ folder
     (/usr/share/games/flightgear/Protocol/) and start FlightGear with
       generic=socket,out,120,127.0.0.1,5600,udp,washout
     then `washout live` with format flightgear and listen 127.0.0.1:5600 (docs/hosts.md).
     One line per frame, the fields in this order: the flight model's time (it stops
     while paused), Euler angles (rad), body rates (rad/s), the specific force at the
     pilot in body axes (ft/s^2, about -32 in z in level flight), the flight model's
     gravity (ft/s^2), and the freeze flag. -->
<PropertyList>
  <generic>
    <output>
      <line_separator>newline</line_separator>
      <var_separator>,</var_separator>
      <chunk><name>t</name><type>double</type><format>%.10g</format><node>/fdm/jsbsim/simulation/sim-time-sec</node></chunk>
      <chunk><name>phi</name><type>double</type><format>%.10g</format><node>/fdm/jsbsim/attitude/phi-rad</node></chunk>
      <chunk><name>theta</name><type>double</type><format>%.10g</format><node>/fdm/jsbsim/attitude/theta-rad</node></chunk>
      <chunk><name>psi</name><type>double</type><format>%.10g</format><node>/fdm/jsbsim/attitude/psi-rad</node></chunk>
      <chunk><name>p</name><type>double</type><format>%.10g</format><node>/fdm/jsbsim/velocities/p-rad_sec</node></chunk>
      <chunk><name>q</name><type>double</type><format>%.10g</format><node>/fdm/jsbsim/velocities/q-rad_sec</node></chunk>
      <chunk><name>r</name><type>double</type><format>%.10g</format><node>/fdm/jsbsim/velocities/r-rad_sec</node></chunk>
      <chunk><name>fx</name><type>double</type><format>%.10g</format><node>/accelerations/pilot/x-accel-fps_sec</node></chunk>
      <chunk><name>fy</name><type>double</type><format>%.10g</format><node>/accelerations/pilot/y-accel-fps_sec</node></chunk>
      <chunk><name>fz</name><type>double</type><format>%.10g</format><node>/accelerations/pilot/z-accel-fps_sec</node></chunk>
      <chunk><name>g</name><type>double</type><format>%.10g</format><node>/fdm/jsbsim/accelerations/gravity-ft_sec2</node></chunk>
      <chunk><name>frozen</name><type>bool</type><format>%d</format><node>/sim/freeze/master</node></chunk>
    </output>
  </generic>
</PropertyList>
