# DDS adapters: QoS profiles and the fleet port between participants (own domains, loopback).
function(convoy_dds_test name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE convoy_dds GTest::gtest GTest::gtest_main)
  convoy_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS dds)
endfunction()
convoy_dds_test(test_dds_fleet_port test_dds_fleet_port.cpp)
convoy_dds_test(test_qos_profiles test_qos_profiles.cpp)
convoy_dds_test(test_network_emulation test_network_emulation.cpp)
convoy_dds_test(test_statistics_trim test_statistics_trim.cpp)
convoy_dds_test(test_static_discovery test_static_discovery.cpp)
target_link_libraries(test_network_emulation PRIVATE convoy_network_scenario)
set_tests_properties(${test_network_emulation_TESTS} PROPERTIES LABELS "dds;network")

add_executable(inject_faults inject_faults.cpp)
target_link_libraries(inject_faults PRIVATE convoy_dds CLI11::CLI11)
convoy_warnings(inject_faults)

# Whole-system runs: sim_server, agents and ground stations as separate processes over DDS
# (loopback, domains of their own, time warp 20), one at a time.
foreach(scenario nominal faults)
  add_test(NAME dds_convoy_${scenario}
           COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_convoy_dds.py ${scenario}
                   --out ${CMAKE_BINARY_DIR}/test-out/dds_${scenario})
  set_tests_properties(dds_convoy_${scenario} PROPERTIES LABELS "dds;integration" RUN_SERIAL TRUE
                       TIMEOUT 600 ENVIRONMENT
                       "CONVOY_BIN=${CMAKE_BINARY_DIR}/bin;CONVOY_TEST_WARP_SCALE=${CONVOY_TEST_WARP_SCALE}")
endforeach()

# The DDS executables' command lines and bad input, without a network.
add_test(NAME dds_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dds_cli.sh ${CMAKE_BINARY_DIR}/bin
                              ${CMAKE_SOURCE_DIR})
set_tests_properties(dds_cli PROPERTIES LABELS integration)
