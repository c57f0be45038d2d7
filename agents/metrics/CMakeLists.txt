# Convoy metrics (paper Eq. 5, Eq. 6, PTIC): owned by the metrics work.
# Pure: range is measured along the leader's recorded trail (trail_projection.h).
add_library(convoy_metrics src/trail_projection.cpp src/convoy_metrics.cpp)
target_include_directories(convoy_metrics PUBLIC include)
target_link_libraries(convoy_metrics PUBLIC convoy_behaviour_params convoy_fleet convoy_common)
convoy_warnings(convoy_metrics)

# Table I, JSON, CSV and plots of a run: shared by convoy_bench and the ground station's report.
add_library(convoy_run_report src/run_report.cpp)
target_include_directories(convoy_run_report PUBLIC include)
target_link_libraries(convoy_run_report PUBLIC convoy_metrics convoy_behaviour_params convoy_fleet
                                               convoy_common nlohmann_json::nlohmann_json
                                        PRIVATE fmt::fmt)
convoy_warnings(convoy_run_report)
