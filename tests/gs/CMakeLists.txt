# The ground station's library without the network: status board, fleet log, its report, and
# command tracking against agents on the in-memory bus.
convoy_test(test_status_board test_status_board.cpp convoy_gs_core)
convoy_test(test_fleet_log test_fleet_log.cpp convoy_gs_core)
convoy_test(test_log_report test_log_report.cpp convoy_gs_core)
convoy_test(test_command_tracker test_command_tracker.cpp convoy_gs_core convoy_agent)

# Whole-system: the ground station's commands on a live five-vehicle DDS fleet (loopback,
# domains of their own), one at a time.
foreach(scenario commands convoy)
  add_test(NAME gs_${scenario}
           COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_gs_commands.py ${scenario}
                   --out ${CMAKE_BINARY_DIR}/test-out/gs_${scenario})
  set_tests_properties(gs_${scenario} PROPERTIES LABELS "gs;dds;integration" RUN_SERIAL TRUE
                       TIMEOUT 900 ENVIRONMENT
                       "CONVOY_BIN=${CMAKE_BINARY_DIR}/bin;CONVOY_TEST_WARP_SCALE=${CONVOY_TEST_WARP_SCALE}")
endforeach()
