# The ground station's library without the network: status board, fleet log, its report, and
# command tracking against agents on the in-memory bus.
convoy_test(test_status_board test_status_board.cpp convoy_gs_core)
convoy_test(test_fleet_log test_fleet_log.cpp convoy_gs_core)
convoy_test(test_log_report test_log_report.cpp convoy_gs_core)
convoy_test(test_command_tracker test_command_tracker.cpp convoy_gs_core convoy_agent)
convoy_test(test_map_frame test_map_frame.cpp convoy_gs_core)
# The map's HTTP server on loopback, with cpp-httplib's client.
convoy_test(test_map_server test_map_server.cpp convoy_gs_web PkgConfig::HTTPLIB)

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

# The browser map in headless Chromium against `convoy_gs serve`, live and replayed; skipped
# (77) where Chromium, ChromeDriver or Selenium cannot be had. Screenshots in its out directory.
add_test(NAME gs_map_browser
         COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_map_browser.py
                 --out ${CMAKE_BINARY_DIR}/test-out/gs_map_browser)
set_tests_properties(gs_map_browser PROPERTIES LABELS "browser;gs;dds;integration" RUN_SERIAL TRUE
                     SKIP_RETURN_CODE 77 TIMEOUT 600
                     ENVIRONMENT "CONVOY_BIN=${CMAKE_BINARY_DIR}/bin")
