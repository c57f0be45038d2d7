# Network degradation, pure: scenarios and their loader, loss draws, token bucket, link clock
# and one host's impairment. Label "network" as well as "unit".
function(convoy_network_test name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  convoy_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit_network)  # -L unit and -L network
endfunction()
convoy_network_test(test_scenario test_scenario.cpp convoy_network)
convoy_network_test(test_loss_process test_loss_process.cpp convoy_network)
convoy_network_test(test_token_bucket test_token_bucket.cpp convoy_network)
convoy_network_test(test_link_clock test_link_clock.cpp convoy_network)
convoy_network_test(test_impairment test_impairment.cpp convoy_network)
convoy_network_test(test_scenario_loader test_scenario_loader.cpp convoy_network_scenario)
target_compile_definitions(test_scenario_loader PRIVATE CONVOY_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# Whole-system cells of the sweep with floors (scripts/network_sweep runs the whole matrix).
# Release suite only: under the sanitizers the decorator is covered by test_network_emulation,
# and four more one-lap runs at half warp would not fit CI's time.
foreach(cell loss30 bursts partition_follower partition_leader radio_64k kernel_loss20)
  add_test(NAME network_${cell}
           COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_network_cells.py ${cell}
                   --out ${CMAKE_BINARY_DIR}/test-out/network_${cell})
  set_tests_properties(network_${cell} PROPERTIES LABELS "network;integration;system"
                       RUN_SERIAL TRUE TIMEOUT 900 ENVIRONMENT "CONVOY_BIN=${CMAKE_BINARY_DIR}/bin")
endforeach()
