# Override: discovery through a Fast DDS discovery server instead of multicast, for networks
# without multicast or fleets spread over hosts. Every participant becomes a client of the
# `discovery` service (ROS_DISCOVERY_SERVER, resolved by name on the bridge); on other hosts
# point ROS_DISCOVERY_SERVER at that host's address and publish port 11811/udp.
#
#   docker compose -f docker/docker-compose.yml -f docker/docker-compose.discovery.yml up

x-client: &client
  ROS_DISCOVERY_SERVER: "discovery:11811"

services:
  discovery:
    image: localhost/convoy-dds:latest
    command: [fast-discovery-server, -i, "0", -l, "0.0.0.0", -p, "11811"]
    networks:
      - fleet
  sim_server:
    environment: *client
    depends_on: [discovery]
  abe:
    environment: *client
  ben:
    environment: *client
  cal:
    environment: *client
  deb:
    environment: *client
  eve:
    environment: *client
  ground_station:
    environment: *client
