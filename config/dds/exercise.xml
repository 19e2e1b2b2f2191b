<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS 0.10.2: one exercise of several ships across machines on one LAN segment (docs/dds.md "Several
     ships in one exercise"). Every simulator, console and station of the exercise uses this file and the
     exercise's own domain id (shipsim run/console/station/dds-echo ... -dds-domain N -dds-config THIS).
     - SHIPSIM_DDS_INTERFACE (environment) names the one interface the exercise runs on, e.g. eth1 or the test's
       veth. It has no default: unset, Cyclone refuses to start ("SHIPSIM_DDS_INTERFACE: set SHIPSIM_DDS_INTERFACE
       to ...") instead of choosing an interface itself, possibly on the wrong network.
     - Multicast: SPDP discovery on 239.255.0.1 finds every participant on the segment with no peer list, and
       ShipState goes out once per sample to all the consoles and stations that read it, instead of once per
       reader (AllowMulticast true). Where multicast is not available: a copy with
       AllowMulticast false, multicast="false" and a Peers list of the machines (docs/dds.md).
     - ParticipantIndex auto: fixed, predictable ports (7400 + 250 domain + 10/11 + 2 index) that a firewall can
       open; MaxAutoParticipantIndex bounds the participants on one machine (a simulator, its console and a few
       tools each take one), SHIPSIM_DDS_MAX_PARTICIPANTS, default 9.
     - SPDP every 5 s instead of 30 s: a simulator restarted during an exercise is found again within seconds.
     - One receive thread (Internal/MultipleReceiveThreads false): Cyclone 0.10's per-socket receive threads sit in
       recvmsg and are woken at shutdown by a packet sent to their own socket; with the interface gone (a cable
       pulled, a veth deleted) that packet cannot be sent and dds_delete waits for them for ever, so a simulator
       would neither finish its run nor obey SIGTERM. The single thread waits on a socket waitset that is woken
       without the network (tests/tools/dds_link_loss_test.sh fails without this line). -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces><NetworkInterface name="${SHIPSIM_DDS_INTERFACE:?set SHIPSIM_DDS_INTERFACE to the exercise network interface}" multicast="true"/></Interfaces>
      <AllowMulticast>true</AllowMulticast>
      <EnableMulticastLoopback>true</EnableMulticastLoopback>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>${SHIPSIM_DDS_MAX_PARTICIPANTS:-9}</MaxAutoParticipantIndex>
      <SPDPInterval>5s</SPDPInterval>
    </Discovery>
    <Internal>
      <MultipleReceiveThreads>false</MultipleReceiveThreads>
    </Internal>
  </Domain>
</CycloneDDS>
