# The five-vehicle convoy in containers: the sim server, one container per vehicle (each its
# own network namespace) and the ground station, on one bridge network. Fleet and vehicle bus
# run over UDP (shared memory does not cross containers), discovery by multicast on the
# bridge; QoS profiles come from the mounted qos/. The ground station writes its log, report
# and plots to out/compose/ and exits 0 when the convoy formed (3 when it did not); the sim
# server stops 5 sim s after the route is complete and the agents follow it.
#
#   docker compose -f docker/docker-compose.yml up --build --exit-code-from ground_station
#   podman-compose -f docker/docker-compose.yml up --build     (see README: Containers)
#
# More vehicles: copy a vehicle service with a new name and add --agents N to every command
# (the extra vehicles get the names v06, v07, ... and start near the others, as in
# convoy_bench). Across hosts: docker-compose.discovery.yml adds a Fast DDS discovery server.

x-convoy: &convoy
  image: localhost/convoy-dds:latest
  environment:
    CONVOY_PARTICIPANT_PROFILE: convoy_participant_udp
    FASTDDS_DEFAULT_PROFILES_FILE: /usr/local/share/convoy-dds/qos/convoy_qos.xml
    CONVOY_DOMAIN: "0"
  volumes:
    - ../qos:/usr/local/share/convoy-dds/qos:ro
  networks:
    - fleet

# A vehicle or the sim server that crashes is restarted (a malformed packet can crash Fast DDS
# 2.9 before any check of ours, SECURITY.md); one that ends its run exits 0 and stays down.
# Not the ground station: its exit status is the run's result.
x-vehicle: &vehicle
  <<: *convoy
  restart: on-failure
  depends_on:
    - sim_server

services:
  sim_server:
    <<: *convoy
    restart: on-failure
    build:
      context: ..
      dockerfile: docker/Dockerfile
    # The checkpoint lives in the container: restarted after a crash, the server resumes where
    # it stopped; a new container (compose down, then up) is a new run.
    command: [sim_server, --mission, /usr/local/share/convoy-dds/missions/stress_circuit.pbtxt, --warp, "10",
              --stop-when-complete, --wait-agents-s, "120", --state-file, /tmp/sim_state.bin]

  abe:
    <<: *vehicle
    command: [convoy_agent, --name, abe, --mission, /usr/local/share/convoy-dds/missions/stress_circuit.pbtxt,
              --exit-after-idle-s, "10", --verbose]
  ben:
    <<: *vehicle
    command: [convoy_agent, --name, ben, --mission, /usr/local/share/convoy-dds/missions/stress_circuit.pbtxt,
              --exit-after-idle-s, "10", --verbose]
  cal:
    <<: *vehicle
    command: [convoy_agent, --name, cal, --mission, /usr/local/share/convoy-dds/missions/stress_circuit.pbtxt,
              --exit-after-idle-s, "10", --verbose]
  deb:
    <<: *vehicle
    command: [convoy_agent, --name, deb, --mission, /usr/local/share/convoy-dds/missions/stress_circuit.pbtxt,
              --exit-after-idle-s, "10", --verbose]
  eve:
    <<: *vehicle
    command: [convoy_agent, --name, eve, --mission, /usr/local/share/convoy-dds/missions/stress_circuit.pbtxt,
              --exit-after-idle-s, "10", --verbose]

  ground_station:
    <<: *convoy
    depends_on:
      - sim_server
    environment:
      CONVOY_PARTICIPANT_PROFILE: convoy_participant_udp
      FASTDDS_DEFAULT_PROFILES_FILE: /usr/local/share/convoy-dds/qos/convoy_qos.xml
      CONVOY_DOMAIN: "0"
      CONVOY_MISSION: /usr/local/share/convoy-dds/missions/stress_circuit.pbtxt
      CONVOY_OUT: /out
    volumes:
      - ../qos:/usr/local/share/convoy-dds/qos:ro
      - ../out/compose:/out
    command: [/usr/local/share/convoy-dds/docker/ground_station.sh]

networks:
  fleet:
    driver: bridge
