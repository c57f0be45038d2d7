# Pure hull physics (no middleware): the Heron M300 model, environment, many-hull stepping.
add_library(convoy_hull
  hull/src/thrust_model.cpp
  hull/src/heron_params.cpp
  hull/src/environment.cpp
  hull/src/heron_hull.cpp
  hull/src/hull_fleet.cpp
  hull/src/hull_checkpoint.cpp)
target_include_directories(convoy_hull PUBLIC hull/include)
target_link_libraries(convoy_hull PUBLIC convoy_common Eigen3::Eigen)
convoy_warnings(convoy_hull)

add_executable(hull_step_bench bench/hull_step_bench.cpp)
target_link_libraries(hull_step_bench PRIVATE convoy_hull benchmark::benchmark)
convoy_warnings(hull_step_bench)

add_executable(hull_report tools/hull_report.cpp)
target_link_libraries(hull_report PRIVATE convoy_maneuvers CLI11::CLI11 fmt::fmt)
convoy_warnings(hull_report)

# Standard manoeuvres (surge step, turning circle, heading step) for the hull report.
add_library(convoy_maneuvers report/src/maneuvers.cpp)
target_include_directories(convoy_maneuvers PUBLIC report/include)
target_link_libraries(convoy_maneuvers PUBLIC convoy_hull convoy_frontseat)
convoy_warnings(convoy_maneuvers)

# The deterministic single-process convoy run (agents + hulls + in-memory bus on a virtual clock).
add_library(convoy_runner runner/src/convoy_run.cpp runner/src/decisions_csv.cpp)
target_include_directories(convoy_runner PUBLIC runner/include)
target_link_libraries(convoy_runner PUBLIC convoy_agent convoy_mission convoy_metrics convoy_hull
                                           convoy_fleet convoy_network PRIVATE fmt::fmt)
convoy_warnings(convoy_runner)

add_executable(convoy_bench tools/convoy_bench.cpp)
target_link_libraries(convoy_bench PRIVATE convoy_runner convoy_run_report convoy_mission
                                           convoy_network_scenario CLI11::CLI11
                                           nlohmann_json::nlohmann_json)
convoy_warnings(convoy_bench)

# Sweeps: a matrix of runner cells on several threads, summarised per policy.
add_library(convoy_sweep sweep/src/sweep_matrix.cpp sweep/src/sweep_loader.cpp
                         sweep/src/sweep_summary.cpp sweep/src/sweep_report.cpp
                         sweep/src/sweep_run.cpp)
target_include_directories(convoy_sweep PUBLIC sweep/include)
target_link_libraries(convoy_sweep PUBLIC convoy_runner convoy_mission nlohmann_json::nlohmann_json
                                   PRIVATE convoy_run_report convoy_proto convoy_text_proto fmt::fmt Threads::Threads)
convoy_warnings(convoy_sweep)

add_executable(convoy_sweep_main tools/convoy_sweep.cpp)
set_target_properties(convoy_sweep_main PROPERTIES OUTPUT_NAME convoy_sweep)
target_link_libraries(convoy_sweep_main PRIVATE convoy_sweep CLI11::CLI11 fmt::fmt)
convoy_warnings(convoy_sweep_main)

add_executable(sim_server tools/sim_server.cpp)
target_link_libraries(sim_server PRIVATE convoy_dds convoy_hull convoy_mission CLI11::CLI11)
convoy_warnings(sim_server)
