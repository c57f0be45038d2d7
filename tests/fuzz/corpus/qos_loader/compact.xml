<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>convoy_udp</transport_id>
        <type>UDPv4</type>
        <maxMessageSize>8192</maxMessageSize>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="convoy_participant">
      <rtps>
        <userTransports><transport_id>convoy_udp</transport_id></userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>4</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>
    <data_writer profile_name="trajectory_point_writer">
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>10</depth></historyQos></topic>
    </data_writer>
    <data_reader profile_name="trajectory_point_reader">
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <deadline><period><sec>2</sec></period></deadline>
      </qos>
    </data_reader>
    <data_writer profile_name="lossy_radio.trajectory_point_writer">
      <qos><reliability><kind>BEST_EFFORT</kind></reliability></qos>
    </data_writer>
  </profiles>
</dds>
