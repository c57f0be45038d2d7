# The ground station: fleet log, its report, the live status board (pure), the DDS node, and
# the convoy_gs console.
add_library(convoy_gs_core src/fleet_log.cpp src/log_report.cpp src/status_board.cpp
                           src/command_tracker.cpp src/map_frame.cpp)
target_include_directories(convoy_gs_core PUBLIC include)
target_link_libraries(convoy_gs_core PUBLIC convoy_proto convoy_metrics convoy_behaviour_params
                                            convoy_fleet convoy_common nlohmann_json::nlohmann_json
                                     PRIVATE fmt::fmt)
convoy_warnings(convoy_gs_core)

add_library(convoy_gs_node src/ground_station.cpp)
target_link_libraries(convoy_gs_node PUBLIC convoy_gs_core convoy_dds)
convoy_warnings(convoy_gs_node)

# The browser map's server (convoy_gs serve): cpp-httplib, and the page's files compiled in.
set(web_files index.html map.js map.css)
list(TRANSFORM web_files PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/web/ OUTPUT_VARIABLE web_paths)
string(REPLACE ";" "," web_list "${web_files}")
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/map_assets.cpp
  COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/map_assets.cpp
          -DDIR=${CMAKE_CURRENT_SOURCE_DIR}/web -DFILES=${web_list}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_web_assets.cmake
  DEPENDS ${web_paths} ${CMAKE_CURRENT_SOURCE_DIR}/embed_web_assets.cmake
  COMMENT "Embedding the map page" VERBATIM)
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib)
add_library(convoy_gs_web src/map_server.cpp ${CMAKE_CURRENT_BINARY_DIR}/map_assets.cpp)
target_include_directories(convoy_gs_web PUBLIC include)
target_link_libraries(convoy_gs_web PUBLIC convoy_gs_core PRIVATE PkgConfig::HTTPLIB)
convoy_warnings(convoy_gs_web)

find_library(EDIT_LIBRARY edit REQUIRED)
add_executable(convoy_gs tools/convoy_gs.cpp)
target_link_libraries(convoy_gs PRIVATE convoy_gs_node convoy_gs_web convoy_run_report convoy_mission
                                        CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt
                                        ${EDIT_LIBRARY})
convoy_warnings(convoy_gs)
