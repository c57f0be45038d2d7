# DDS adapters: QoS profiles and the fleet port between participants (own domains, loopback).
function(convoy_dds_test name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE convoy_dds GTest::gtest GTest::gtest_main)
  convoy_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS dds)
endfunction()
convoy_dds_test(test_dds_fleet_port test_dds_fleet_port.cpp)
convoy_dds_test(test_qos_profiles test_qos_profiles.cpp)
