<?xml version="1.0" encoding="UTF-8" ?>
<!--
  QoS of every convoy topic, one writer and one reader profile per topic role. The executables
  hard-code no QoS: they load this file (or the one given with -qos FILE, or the file named by
  FASTDDS_DEFAULT_PROFILES_FILE / FASTRTPS_DEFAULT_PROFILES_FILE) and create each entity from
  its profile. Profile names: "<role>_writer" / "<role>_reader"; a profile set such as
  "lossy_radio" overrides a role as "lossy_radio.<role>_writer" (roles it leaves out keep the
  plain profile). tests/dds/test_qos_profiles.cpp loads every profile and checks its values.

  Wall-clock durations (leases, heartbeats) are sized for time warps 1 to 40: the fastest
  stream (navigation, 10 Hz sim) then comes every 2.5 to 100 ms of wall time.

  No profile sets a deadline, a lifespan or a topic liveliness lease. In Fast DDS 2.9 each of
  them restarts a timer on every sample written or received, and every restart wakes the
  participant's event thread: a fifth of the fleet's CPU at warp 10 (docs/performance.md).
  What they would watch is watched in sim time by the code that acts on it: the agent drops a
  contact or a neighbour error that goes silent (AgentParams, ConvoyPd), the frontseat zeroes
  thrust on stale navigation, the sim server on stale commands, and a vehicle whose process
  dies is noticed by its participant's lease as well.

  Every profile turns data sharing off. Fast DDS 2.9 picks it by itself (AUTO) for a bounded
  type between local processes (the sim clock): the writer then locks a mutex in each reader's
  shared memory to wake it, and a reader killed while holding it stalls the writer (seen: a
  SIGKILLed ground station left "Interprocess mutex timeout when locking" in the sim server,
  whose clock stopped). Delivery goes over the participant's transports instead.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <!-- Keyed topics state their resource limits: Fast DDS's default of 10 instances per
         reader silently dropped the bids of the third auction (every (task, bidder) pair is an
         instance). Limits below allow 200 vehicles and thousands of auctions. -->

    <!-- ==== participants ==== -->

    <!-- Transports. convoy_local: UDPv4 on the loopback interface only (nothing leaves the
         machine; loopback has no multicast, so discovery goes to unicast initial peers, and
         maxInitialPeersRange covers up to 64 participants per domain; each executable cuts it to
         its fleet's size plus 16, discovery_range.h). convoy_shm: shared
         memory between local processes, for the user data. convoy_udp: UDPv4 on every
         interface with datagrams under a common MTU, for containers and hosts (shared memory
         does not cross network namespaces) and for packet-level network degradation.
         convoy_local_narrow: convoy_local with datagrams under 1400 B (the narrow_radio set). -->
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>convoy_local</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList><address>127.0.0.1</address></interfaceWhiteList>
        <maxInitialPeersRange>64</maxInitialPeersRange>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>convoy_shm</transport_id>
        <type>SHM</type>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>convoy_udp</transport_id>
        <type>UDPv4</type>
        <maxMessageSize>1400</maxMessageSize>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>convoy_udp_secure</transport_id>
        <type>UDPv4</type>
        <maxMessageSize>8192</maxMessageSize>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>convoy_local_narrow</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList><address>127.0.0.1</address></interfaceWhiteList>
        <maxInitialPeersRange>64</maxInitialPeersRange>
        <maxMessageSize>1400</maxMessageSize>
      </transport_descriptor>
    </transport_descriptors>

    <!-- Everything on one machine (the demo, the tests): UDP on the loopback interface. Shared
         memory was measured here too (convoy_participant_shm): the same latency, but 30 % more
         CPU for the five-vehicle run (each sample wakes a listener thread through a semaphore)
         and segments in /dev/shm that a killed process leaves behind. A participant announces
         itself every second and is declared gone after 4 s of silence (the default 20 s would
         leave a dead vehicle in the convoy for 200 sim seconds at warp 10). -->
    <participant profile_name="convoy_participant" is_default_profile="true">
      <rtps>
        <userTransports>
          <transport_id>convoy_local</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>4</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          </discovery_config>
          <initialPeersList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>

    <!-- The same with shared memory for the user data between local processes. -->
    <participant profile_name="convoy_participant_shm">
      <rtps>
        <userTransports>
          <transport_id>convoy_shm</transport_id>
          <transport_id>convoy_local</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>4</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          </discovery_config>
          <initialPeersList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>

    <!-- Between containers or hosts: UDPv4 only, discovery by multicast. -->
    <participant profile_name="convoy_participant_udp">
      <rtps>
        <userTransports>
          <transport_id>convoy_udp</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>4</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>

    <!-- convoy_participant_udp for secured runs: the DDS-Security handshake sends a certificate
         and a permissions document in one message that Fast DDS 2.9 cannot fragment (about
         4 kB), so its datagrams may be up to 8 kB (IP fragments them on the link). -->
    <participant profile_name="convoy_participant_udp_secure">
      <rtps>
        <userTransports>
          <transport_id>convoy_udp_secure</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>4</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>

    <!-- Discovery through a Fast DDS discovery server (fast-discovery-server -i 0 -l ADDRESS
         -p 11811) instead of multicast: for networks without multicast, and for N = 20+
         vehicles where simple discovery floods every participant with every other. The
         server's address can be changed here, or the whole profile replaced with
         -qos FILE. -->
    <participant profile_name="convoy_participant_discovery_client">
      <rtps>
        <userTransports>
          <transport_id>convoy_udp</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <discovery_config>
            <discoveryProtocol>CLIENT</discoveryProtocol>
            <discoveryServersList>
              <RemoteServer prefix="44.53.00.5f.45.50.52.4f.53.49.4d.41">
                <metatrafficUnicastLocatorList>
                  <locator>
                    <udpv4>
                      <address>127.0.0.1</address>
                      <port>11811</port>
                    </udpv4>
                  </locator>
                </metatrafficUnicastLocatorList>
              </RemoteServer>
            </discoveryServersList>
            <leaseDuration><sec>4</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>

    <!-- ==== fleet network ==== -->

    <!-- Trajectory points must not be lost: a missing point is a hole in the trail the
         follower steers along. Reliable, KEEP_ALL (a writer whose history fills up blocks for
         max_blocking_time and then write() fails; the agent keeps the point and retries), a
         200 ms heartbeat, and transient-local so a follower that matches late still gets the
         trail. A lost point is repaired within 0.2 s of wall time (2 sim s at warp 10), while
         the follower steers for points metres behind its target (the stress circuit's 7 m are
         about 6 sim s): the hole is filled before the follower gets there. Each heartbeat is answered by every
         reader; at 50 ms they were two thirds of the points' datagrams at warp 10, and cost
         7 % of the fleet's CPU (docs/performance.md). -->
    <data_writer profile_name="trajectory_point_writer">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <max_samples>5000</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>5000</max_samples_per_instance>
          <allocated_samples>200</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability>
          <kind>RELIABLE</kind>
          <max_blocking_time><sec>0</sec><nanosec>20000000</nanosec></max_blocking_time>
        </reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>200000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>
    <data_reader profile_name="trajectory_point_reader">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <max_samples>250000</max_samples>
          <max_instances>50</max_instances>
          <max_samples_per_instance>5000</max_samples_per_instance>
          <allocated_samples>200</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
    </data_reader>

    <!-- Neighbour errors feed the coupling terms of Eq. 3/4: only the newest matters, and an
         old one is worse than none. Best effort, the last sample per vehicle; the follower
         drops an error older than its neighbour timeout (sim s). -->
    <data_writer profile_name="neighbour_error_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>500</max_samples>
          <max_instances>500</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
          <allocated_samples>16</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_writer>
    <data_reader profile_name="neighbour_error_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>500</max_samples>
          <max_instances>500</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
          <allocated_samples>16</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_reader>

    <!-- Node reports (position, speed, mode) are the contacts for collision avoidance and the
         heartbeat of each vehicle: best effort (the next one comes soon, every 0.5 sim s).
         A vehicle whose reports stop is dropped by the agents after their peer timeouts (sim
         s); one whose participant dies also by the participant's lease. -->
    <data_writer profile_name="node_report_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>500</max_samples>
          <max_instances>500</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
          <allocated_samples>16</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_writer>
    <data_reader profile_name="node_report_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>500</max_samples>
          <max_instances>500</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
          <allocated_samples>16</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_reader>

    <!-- Tasks (waypoint and convoy auctions) must arrive, also at a vehicle that starts after
         they were posted: reliable, transient-local, the last sample of each task. -->
    <data_writer profile_name="task_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>2000</max_samples>
          <max_instances>2000</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
          <allocated_samples>16</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>
    <data_reader profile_name="task_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>2000</max_samples>
          <max_instances>2000</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
          <allocated_samples>16</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
    </data_reader>

    <!-- Bids: every vehicle must compute the same winner from the same bids, so bids are
         reliable; they only matter inside the bid window, so volatile. -->
    <data_writer profile_name="bid_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>10000</max_samples>
          <max_instances>10000</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
          <allocated_samples>16</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>
    <data_reader profile_name="bid_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>10000</max_samples>
          <max_instances>10000</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
          <allocated_samples>16</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_reader>

    <!-- Convoy status for the ground station's table and log: best effort, the newest per
         vehicle (a status replaces the previous one). -->
    <data_writer profile_name="convoy_status_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>500</max_samples>
          <max_instances>500</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
          <allocated_samples>16</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_writer>
    <data_reader profile_name="convoy_status_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>500</max_samples>
          <max_instances>500</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
          <allocated_samples>16</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_reader>

    <!-- Ground commands (halt, resume, return) must arrive: reliable, a short history.
         Volatile: a vehicle that starts later must not act on an old halt. So a copy written
         before a reader is matched never reaches it: convoy_gs waits for the vehicles'
         readers and re-sends the same command id until every vehicle acknowledges it. -->
    <data_writer profile_name="ground_command_writer">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>10</depth></historyQos></topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>
    <data_reader profile_name="ground_command_reader">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>10</depth></historyQos></topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_reader>

    <!-- ==== vehicle bus (agent <-> its own hull) ==== -->

    <!-- Navigation and thruster commands are a control loop: only the newest sample is worth
         anything and a late one must not queue up behind it. Best effort, keep-last 1 per
         vehicle. The sim server zeroes the thrust of a hull whose commands are older than 1
         sim second, the frontseat the thrust it sends on navigation gone stale. -->
    <data_writer profile_name="navigation_writer">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_writer>
    <data_reader profile_name="navigation_reader">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_reader>
    <data_writer profile_name="thruster_command_writer">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_writer>
    <data_reader profile_name="thruster_command_reader">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_reader>

    <!-- The sim clock: every process runs on it; only the newest tick matters. -->
    <data_writer profile_name="sim_clock_writer">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_writer>
    <data_reader profile_name="sim_clock_reader">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_reader>

    <!-- ==== the lossy_radio set: fleet roles over a radio that drops packets ==== -->

    <!-- Points over a lossy link: a 20 ms heartbeat and fast NACK responses repair gaps
         sooner; the deep history then rides out bursts of loss. -->
    <data_writer profile_name="lossy_radio.trajectory_point_writer">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <max_samples>5000</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>5000</max_samples_per_instance>
          <allocated_samples>200</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability>
          <kind>RELIABLE</kind>
          <max_blocking_time><sec>0</sec><nanosec>20000000</nanosec></max_blocking_time>
        </reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>20000000</nanosec></heartbeatPeriod>
        <nackResponseDelay><sec>0</sec><nanosec>1000000</nanosec></nackResponseDelay>
      </times>
    </data_writer>
    <!-- Tasks and bids over a lossy link: every vehicle must hear every bid before the bid
         window closes (2 sim s: 200 ms of wall time at warp 10), so lost samples are repaired
         on a 20 ms heartbeat with an immediate NACK response. -->
    <data_writer profile_name="lossy_radio.bid_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>10000</max_samples>
          <max_instances>10000</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
          <allocated_samples>16</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>20000000</nanosec></heartbeatPeriod>
        <nackResponseDelay><sec>0</sec><nanosec>1000000</nanosec></nackResponseDelay>
      </times>
    </data_writer>
    <data_writer profile_name="lossy_radio.task_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>2000</max_samples>
          <max_instances>2000</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
          <allocated_samples>16</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>20000000</nanosec></heartbeatPeriod>
        <nackResponseDelay><sec>0</sec><nanosec>1000000</nanosec></nackResponseDelay>
      </times>
    </data_writer>

    <!-- ==== the narrow_radio set: a telemetry radio of tens of kbit/s, for time warp 1 ====

         Measured on a 64 kbit/s link (docs/network.md): the default set sent 14.6 kB per second
         per vehicle at warp 1, twice what the radio carries, in 69 datagrams, each with 62 B of
         headers and Fast DDS's 60 B statistics submessage. A third of the datagrams were
         liveliness (2 a second to every peer, each acknowledged), and the 50-100 ms
         heartbeats with their acknowledgements another quarter; and discovery never
         completed: each vehicle's 13 endpoint descriptions, 30 kB to its peers at once,
         overflowed the radio's queue and their repairs then filled the link. This set:
         - static endpoint discovery (static_discovery.h): only participant announcements,
           every 2 s, with a 6 s lease;
         - no liveliness at all (no topic lease, no liveliness protocol, whose reliable
           endpoints alone sent 2 acknowledgements a second to every peer): a vehicle that
           dies is noticed by its participant's lease, and the agents drop a contact whose
           reports stop;
         - heartbeats of 0.25-0.5 s: a lost sample is repaired within a second. Positive
           acknowledgements stay on: with them off (disablePositiveAcks) a reader that had
           no data yet asked for a heartbeat ten times a second, for good;
         - every fleet writer asynchronous;
         - datagrams under 1400 B: a radio drops a large datagram whole;
         - no statistics submessage (convoy.trim_statistics, statistics_trim.h): 60 B of every
           datagram that only Fast DDS's statistics module reads.
         Heartbeats run on wall time: this set is sized for warp 1 (the field). -->
    <!-- A lease of 6 s with an announcement every 2 s rides out two lost announcements. -->
    <participant profile_name="narrow_radio.convoy_participant">
      <rtps>
        <userTransports>
          <transport_id>convoy_local_narrow</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <propertiesPolicy>
          <properties>
            <property><name>convoy.trim_statistics</name><value>true</value></property>
            <!-- The short form of static discovery's endpoint list in the announcement: the
                 long one made a ground station's announcement larger than a datagram, and
                 Fast DDS drops a fragmented announcement from a participant it does not
                 know yet. -->
            <property>
              <name>dds.discovery.static_edp.exchange_format</name>
              <value>v1_Reduced</value>
            </property>
          </properties>
        </propertiesPolicy>
        <builtin>
          <use_WriterLivelinessProtocol>false</use_WriterLivelinessProtocol>
          <discovery_config>
            <EDP>STATIC</EDP>
            <leaseDuration><sec>6</sec></leaseDuration>
            <leaseAnnouncement><sec>2</sec></leaseAnnouncement>
          </discovery_config>
          <initialPeersList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>
    <participant profile_name="narrow_radio.convoy_participant_udp">
      <rtps>
        <userTransports>
          <transport_id>convoy_udp</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <propertiesPolicy>
          <properties>
            <property><name>convoy.trim_statistics</name><value>true</value></property>
            <!-- The short form of static discovery's endpoint list in the announcement: the
                 long one made a ground station's announcement larger than a datagram, and
                 Fast DDS drops a fragmented announcement from a participant it does not
                 know yet. -->
            <property>
              <name>dds.discovery.static_edp.exchange_format</name>
              <value>v1_Reduced</value>
            </property>
          </properties>
        </propertiesPolicy>
        <builtin>
          <use_WriterLivelinessProtocol>false</use_WriterLivelinessProtocol>
          <discovery_config>
            <EDP>STATIC</EDP>
            <leaseDuration><sec>6</sec></leaseDuration>
            <leaseAnnouncement><sec>2</sec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>
    <!-- Points: a 0.5 s heartbeat (a point comes every 1-2 s of a hull at cruise). -->
    <data_writer profile_name="narrow_radio.trajectory_point_writer">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <max_samples>5000</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>5000</max_samples_per_instance>
          <allocated_samples>200</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <publishMode><kind>ASYNCHRONOUS</kind></publishMode>
        <reliability>
          <kind>RELIABLE</kind>
          <max_blocking_time><sec>0</sec><nanosec>20000000</nanosec></max_blocking_time>
        </reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>500000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>
    <data_writer profile_name="narrow_radio.neighbour_error_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>500</max_samples>
          <max_instances>500</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
          <allocated_samples>16</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <publishMode><kind>ASYNCHRONOUS</kind></publishMode>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_writer>
    <!-- Node reports: asynchronous, like every writer of this set. (No liveliness or
         deadline, as everywhere: with static discovery a reader sees a remote writer's
         default QoS, and would not match it if it asked for a lease or a deadline.) -->
    <data_writer profile_name="narrow_radio.node_report_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>500</max_samples>
          <max_instances>500</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
          <allocated_samples>16</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <publishMode><kind>ASYNCHRONOUS</kind></publishMode>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_writer>
    <data_writer profile_name="narrow_radio.task_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>2000</max_samples>
          <max_instances>2000</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
          <allocated_samples>16</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <publishMode><kind>ASYNCHRONOUS</kind></publishMode>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>500000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>
    <!-- Bids: repaired within the 2 s bid window. -->
    <data_writer profile_name="narrow_radio.bid_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>10000</max_samples>
          <max_instances>10000</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
          <allocated_samples>16</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <publishMode><kind>ASYNCHRONOUS</kind></publishMode>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>250000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>
    <data_writer profile_name="narrow_radio.convoy_status_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>500</max_samples>
          <max_instances>500</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
          <allocated_samples>16</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <publishMode><kind>ASYNCHRONOUS</kind></publishMode>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_writer>
    <data_writer profile_name="narrow_radio.ground_command_writer">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>10</depth></historyQos></topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <publishMode><kind>ASYNCHRONOUS</kind></publishMode>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>500000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>
  </profiles>
</dds>
