<?xml version="1.0" encoding="UTF-8"?>
<!--
  tcap: Cyclone DDS configuration for a single machine (local clusters, tests).

  Traffic never leaves the host: the only interface is the loopback address, multicast is
  off, and discovery (SPDP) goes by unicast to the fixed per-participant ports on 127.0.0.1.
  ParticipantIndex "auto" gives each participant of a domain on this host its own index
  (and so a predictable unicast port) in 0..MaxAutoParticipantIndex; discovery probes all of
  them. 31 leaves room for a 12-camera rig plus fusion, a monitor and a recorder, with spare
  indices for restarted nodes whose old index is not yet free.

  Use it with Participant({domain_id, LoopbackConfigXml()}) (common/dds/config.h), or
  CYCLONEDDS_URI=file:///path/to/loopback.xml for tools such as ddsperf.
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface address="127.0.0.1"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
      <!-- Loopback has a 64 KiB MTU: bigger datagrams mean fewer fragments for masks. -->
      <MaxMessageSize>65000B</MaxMessageSize>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>31</MaxAutoParticipantIndex>
      <!-- Cyclone adds its own address as a peer when multicast is off; listed anyway so the
           file says what it does. -->
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
