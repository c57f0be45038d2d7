# The ground station: fleet log, its report, the live status board (pure), the DDS node, and
# the convoy_gs console.
add_library(convoy_gs_core src/fleet_log.cpp src/log_report.cpp src/status_board.cpp
                           src/command_tracker.cpp)
target_include_directories(convoy_gs_core PUBLIC include)
target_link_libraries(convoy_gs_core PUBLIC convoy_proto convoy_metrics convoy_behaviour_params
                                            convoy_fleet convoy_common
                                     PRIVATE fmt::fmt)
convoy_warnings(convoy_gs_core)

add_library(convoy_gs_node src/ground_station.cpp)
target_link_libraries(convoy_gs_node PUBLIC convoy_gs_core convoy_dds)
convoy_warnings(convoy_gs_node)

find_library(EDIT_LIBRARY edit REQUIRED)
add_executable(convoy_gs tools/convoy_gs.cpp)
target_link_libraries(convoy_gs PRIVATE convoy_gs_node convoy_run_report convoy_mission
                                        CLI11::CLI11 nlohmann_json::nlohmann_json ${EDIT_LIBRARY})
convoy_warnings(convoy_gs)
