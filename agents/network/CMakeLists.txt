# Network degradation (pure): scenarios, per-link loss, delay, duplication, partitions and
# token-bucket caps, seeded. The DDS transport decorator (convoy_dds) applies it to packets.
add_library(convoy_network src/scenario.cpp src/loss_process.cpp src/token_bucket.cpp
  src/link_clock.cpp src/impairment.cpp)
target_include_directories(convoy_network PUBLIC include)
target_link_libraries(convoy_network PUBLIC convoy_common)
convoy_warnings(convoy_network)

# The scenario file loader (protobuf text format).
add_library(convoy_network_scenario src/scenario_loader.cpp)
target_link_libraries(convoy_network_scenario PUBLIC convoy_network
                                              PRIVATE convoy_proto convoy_text_proto convoy_fleet)
convoy_warnings(convoy_network_scenario)

# The scenario checker and JSON printer (the kernel back-end reads scenarios through it).
add_executable(network_scenario tools/network_scenario.cpp)
target_link_libraries(network_scenario PRIVATE convoy_network_scenario CLI11::CLI11
                                               nlohmann_json::nlohmann_json)
convoy_warnings(network_scenario)
