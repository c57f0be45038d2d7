# DDS adapters: QoS profiles and the fleet port between participants (own domains, loopback).
# An extra argument names a second label. gtest_discover_tests cannot give a test two labels
# (the list splits into two property arguments), so it is one label "dds_<extra>", which
# ctest -L dds and ctest -L <extra> both select (-L takes a regular expression).
function(convoy_dds_test name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE convoy_dds GTest::gtest GTest::gtest_main)
  convoy_warnings(${name})
  set(label dds)
  if(ARGN)
    set(label dds_${ARGN})
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${label})
endfunction()
convoy_dds_test(test_dds_fleet_port test_dds_fleet_port.cpp)
convoy_dds_test(test_qos_profiles test_qos_profiles.cpp)
convoy_dds_test(test_network_emulation test_network_emulation.cpp network)
convoy_dds_test(test_statistics_trim test_statistics_trim.cpp)
convoy_dds_test(test_static_discovery test_static_discovery.cpp)
convoy_dds_test(test_discovery_range test_discovery_range.cpp)
convoy_dds_test(test_writer_identity test_writer_identity.cpp security)
convoy_dds_test(test_name_guard test_name_guard.cpp)
convoy_dds_test(test_vehicle_bus test_vehicle_bus.cpp)
convoy_dds_test(test_security test_security.cpp security)
target_compile_definitions(test_security PRIVATE CONVOY_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(test_network_emulation PRIVATE convoy_network_scenario)

add_executable(inject_faults inject_faults.cpp)
target_link_libraries(inject_faults PRIVATE convoy_dds CLI11::CLI11)
convoy_warnings(inject_faults)

# Whole-system runs: sim_server, agents and ground stations as separate processes over DDS
# (loopback, domains of their own, time warp 20), one at a time.
foreach(scenario nominal faults restarts)
  add_test(NAME dds_convoy_${scenario}
           COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_convoy_dds.py ${scenario}
                   --out ${CMAKE_BINARY_DIR}/test-out/dds_${scenario})
  set(labels "dds;integration")
  if(NOT scenario STREQUAL "nominal")
    set(labels "dds;integration;faults")
  endif()
  set_tests_properties(dds_convoy_${scenario} PROPERTIES LABELS "${labels}" RUN_SERIAL TRUE
                       TIMEOUT 600 ENVIRONMENT
                       "CONVOY_BIN=${CMAKE_BINARY_DIR}/bin;CONVOY_TEST_WARP_SCALE=${CONVOY_TEST_WARP_SCALE}")
endforeach()

# DDS-Security end to end: a secured convoy attacked while it runs (tests/dds/test_security.py).
# A whole-system run with a dozen processes started and refused: like the network cells it is
# left out of the sanitizer build (label "system"); the enclave and writer checks it rests on
# run there as unit tests (test_security, test_writer_identity).
add_test(NAME dds_security
         COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_security.py
                 --out ${CMAKE_BINARY_DIR}/test-out/dds_security)
set_tests_properties(dds_security PROPERTIES LABELS "dds;security;integration;system" RUN_SERIAL TRUE
                     TIMEOUT 600 ENVIRONMENT
                     "CONVOY_BIN=${CMAKE_BINARY_DIR}/bin;CONVOY_TEST_WARP_SCALE=${CONVOY_TEST_WARP_SCALE}")

# The DDS executables' command lines and bad input, without a network.
add_test(NAME dds_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dds_cli.sh ${CMAKE_BINARY_DIR}/bin
                              ${CMAKE_SOURCE_DIR})
set_tests_properties(dds_cli PROPERTIES LABELS integration)
