<?xml version="1.0" encoding="UTF-8"?>
<!--
  tcap: Cyclone DDS configuration template for a LAN without multicast (switches that drop
  it, cloud networks, network namespaces joined by veth pairs).

  Discovery goes by unicast to an explicit list of peers. The list is not in this file: the
  marker comment inside <Peers> is replaced by one <Peer address="..."/> per host, either
    - by the cluster tooling: LanUnicastConfigXml(peers) in common/dds/config.h, or
    - from the environment when a node is given this file as its config path:
      TCAP_DDS_PEERS="10.0.0.2,10.0.0.3,fusion.local" (commas or spaces between hosts).
  Listing every host of the rig on every node is simplest; the minimum is that each edge
  lists the fusion host and the fusion host lists every edge.
  Used raw (CYCLONEDDS_URI pointing at this file) the marker is just a comment and the node
  only finds participants on its own host.

  The interface is chosen automatically (the first non-loopback one); the tooling can name
  one instead (LanUnicastConfigXml's network_interface argument).
  ParticipantIndex "auto" makes unicast ports predictable so peers can be probed; up to 32
  participants per host and domain.
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface autodetermine="true"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>31</MaxAutoParticipantIndex>
      <Peers>
        <!-- tcap:peers -->
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
