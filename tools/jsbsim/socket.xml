<?xml version="1.0"?>
<!-- JSBSim's UDP stream, as a host publishes it to the live bridge (format jsbsim): one
     "<LABELS>" datagram, then one comma-separated datagram per frame, 7 significant
     digits (the precision of Debian's JSBSim; it has no precision attribute).  The order
     differs from output.xml's and there are extra signals on purpose: the bridge maps the
     columns by name.  JSBSim resolves the name attribute by reverse DNS: "localhost",
     not "127.0.0.1". -->
<output name="localhost" type="SOCKET" protocol="UDP" port="PORT" rate="120">
  <property> velocities/vc-kts </property>
  <property> accelerations/a-pilot-x-ft_sec2 </property>
  <property> accelerations/a-pilot-y-ft_sec2 </property>
  <property> accelerations/a-pilot-z-ft_sec2 </property>
  <property> attitude/phi-rad </property>
  <property> attitude/theta-rad </property>
  <property> attitude/psi-rad </property>
  <property> velocities/p-rad_sec </property>
  <property> velocities/q-rad_sec </property>
  <property> velocities/r-rad_sec </property>
  <property> accelerations/gravity-ft_sec2 </property>
  <property> position/h-agl-ft </property>
</output>
