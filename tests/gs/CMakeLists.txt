# The ground station's library without the network: status board, fleet log, its report, and
# command tracking against agents on the in-memory bus.
convoy_test(test_status_board test_status_board.cpp convoy_gs_core)
convoy_test(test_fleet_log test_fleet_log.cpp convoy_gs_core)
convoy_test(test_log_report test_log_report.cpp convoy_gs_core)
convoy_test(test_command_tracker test_command_tracker.cpp convoy_gs_core convoy_agent)
