<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS for lrodomd and its readers on the same computer: loopback only, no multicast,
     discovery by unicast to 127.0.0.1 (participant indices 0..32), no shared memory. A planner or
     ROS 2 node on this host reads lrodomd's topics; nothing leaves the machine. To publish onto
     the vehicle's network, name its interface in NetworkInterface and drop the Peers.
     A stock ROS 2 node on Fast DDS sees lrodomd through this file with ROS_LOCALHOST_ONLY=1.

     LRODOM_DDS_TAG, when set, becomes the Discovery Tag: programs with different tags ignore
     each other, so parallel test runs on one host stay apart. Unset, it is empty: no tag. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces><NetworkInterface name="lo" multicast="false"/></Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>32</MaxAutoParticipantIndex>
      <Peers><Peer Address="127.0.0.1"/></Peers>
      <Tag>${LRODOM_DDS_TAG}</Tag>
    </Discovery>
    <SharedMemory><Enable>false</Enable></SharedMemory>
  </Domain>
</CycloneDDS>
