# Pure frontseat chain (no middleware): heading/speed PID and the Eq. 10 mixer.
add_library(convoy_frontseat
  frontseat/src/crab_estimator.cpp
  frontseat/src/scalar_pid.cpp
  frontseat/src/thrust_mixer.cpp
  frontseat/src/frontseat.cpp)
target_include_directories(convoy_frontseat PUBLIC frontseat/include)
target_link_libraries(convoy_frontseat PUBLIC convoy_common)
convoy_warnings(convoy_frontseat)

# The IvP helm: decision domain, behaviour interface, weighted argmax (paper Eq. 1).
add_library(convoy_helm helm/src/decision_domain.cpp helm/src/helm.cpp)
target_include_directories(convoy_helm PUBLIC helm/include)
target_link_libraries(convoy_helm PUBLIC convoy_common)
convoy_warnings(convoy_helm)

# Helm behaviours: waypoint, ConvoyPD (leader and follower), ConvoyBaseline, collision
# avoidance, operating region.
# Parameter structs of the behaviours (plain, validated): what a mission sets.
add_library(convoy_behaviour_params behaviours/src/params.cpp)
target_include_directories(convoy_behaviour_params PUBLIC behaviours/include)
target_link_libraries(convoy_behaviour_params PUBLIC convoy_common)
convoy_warnings(convoy_behaviour_params)

add_library(convoy_behaviours
  behaviours/src/waypoint.cpp
  behaviours/src/convoy_pd_law.cpp
  behaviours/src/point_queue.cpp
  behaviours/src/convoy_pd.cpp
  behaviours/src/convoy_baseline.cpp
  behaviours/src/collision_avoidance.cpp
  behaviours/src/op_region.cpp
  behaviours/src/safety_guard.cpp)
target_include_directories(convoy_behaviours PUBLIC behaviours/include)
target_link_libraries(convoy_behaviours PUBLIC convoy_behaviour_params convoy_helm convoy_fleet
                                                convoy_common)
convoy_warnings(convoy_behaviours)

# Fleet messages, ports and the in-memory fleet bus with its comms model.
add_library(convoy_fleet fleet/src/comms_params.cpp fleet/src/messages.cpp fleet/src/memory_bus.cpp
  fleet/src/sanitize.cpp)
target_include_directories(convoy_fleet PUBLIC fleet/include)
target_link_libraries(convoy_fleet PUBLIC convoy_common)
convoy_warnings(convoy_fleet)

# Convoy formation by recursive auctions with the Dubins-turn bid.
add_library(convoy_auction_params auction/src/auction_params.cpp)
target_include_directories(convoy_auction_params PUBLIC auction/include)
target_link_libraries(convoy_auction_params PUBLIC convoy_common)
convoy_warnings(convoy_auction_params)

add_library(convoy_auction auction/src/dubins_bid.cpp auction/src/auction_engine.cpp)
target_include_directories(convoy_auction PUBLIC auction/include)
target_link_libraries(convoy_auction PUBLIC convoy_auction_params convoy_fleet convoy_common)
convoy_warnings(convoy_auction)

add_subdirectory(metrics)
add_subdirectory(mission)
add_subdirectory(network)

# The parameters of one vehicle's autonomy (plain, validated): what a mission gives a vehicle.
add_library(convoy_agent_params agent/src/agent_params.cpp)
target_include_directories(convoy_agent_params PUBLIC agent/include)
target_link_libraries(convoy_agent_params PUBLIC convoy_behaviour_params convoy_auction_params
                                                 convoy_frontseat convoy_fleet convoy_common)
convoy_warnings(convoy_agent_params)

# One vehicle's autonomy behind ports: helm + behaviours + auctions + frontseat.
add_library(convoy_agent agent/src/agent.cpp)
target_include_directories(convoy_agent PUBLIC agent/include)
target_link_libraries(convoy_agent PUBLIC convoy_agent_params convoy_behaviours convoy_auction
                                          convoy_fleet convoy_frontseat convoy_helm convoy_common)
convoy_warnings(convoy_agent)

add_executable(helm_tick_bench bench/helm_tick_bench.cpp)
target_link_libraries(helm_tick_bench PRIVATE convoy_behaviours benchmark::benchmark)
convoy_warnings(helm_tick_bench)

# DDS adapters (Fast DDS at the edge): QoS profiles, participants, the fleet port and the
# vehicle bus on DDS, wire conversions. Shared by convoy_agent, sim_server and convoy_gs.
add_library(convoy_dds dds/src/dds_options.cpp dds/src/qos_library.cpp dds/src/participant.cpp
  dds/src/discovery_tracker.cpp dds/src/wire.cpp dds/src/dds_fleet_port.cpp dds/src/vehicle_bus.cpp
  dds/src/network_emulation.cpp dds/src/statistics_trim.cpp
  dds/src/static_discovery.cpp dds/src/discovery_range.cpp dds/src/security.cpp dds/src/writer_identity.cpp dds/src/name_guard.cpp)
target_include_directories(convoy_dds PUBLIC dds/include)
target_link_libraries(convoy_dds PUBLIC convoy_idl convoy_fleet convoy_frontseat convoy_network
                                        convoy_network_scenario convoy_common fastrtps fastcdr
                                 PRIVATE CLI11::CLI11 OpenSSL::Crypto)

convoy_warnings(convoy_dds)

add_executable(convoy_agent_main tools/convoy_agent.cpp)
set_target_properties(convoy_agent_main PROPERTIES OUTPUT_NAME convoy_agent)
target_link_libraries(convoy_agent_main PRIVATE convoy_agent convoy_dds convoy_mission
                                                CLI11::CLI11)
convoy_warnings(convoy_agent_main)

add_executable(point_latency_bench dds/bench/point_latency_bench.cpp)
target_link_libraries(point_latency_bench PRIVATE convoy_dds CLI11::CLI11)
convoy_warnings(point_latency_bench)
