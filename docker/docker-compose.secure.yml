# The five-vehicle convoy secured with DDS-Security (SECURITY.md): an override of
# docker-compose.yml that mounts a keystore into every container and turns --secure on
# (CONVOY_SECURE); each process takes the enclave of its own name. Make the keystore first:
#
#   scripts/make-keystore out/compose-keystore
#   docker compose -f docker/docker-compose.yml -f docker/docker-compose.secure.yml up --build
#
# A real deployment copies to each boat only its own enclave (keystore/enclaves/NAME), never
# the CAs' private keys in keystore/private.

x-secure: &secure
  environment:
    CONVOY_SECURE: /keystore
    # The handshake's message is about 4 kB: convoy_participant_udp's 1400 B datagrams refuse it.
    CONVOY_PARTICIPANT_PROFILE: convoy_participant_udp_secure
  volumes:
    - ../out/compose-keystore:/keystore:ro

services:
  sim_server: *secure
  abe: *secure
  ben: *secure
  cal: *secure
  deb: *secure
  eve: *secure
  ground_station: *secure
