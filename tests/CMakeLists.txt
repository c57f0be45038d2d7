# One googletest executable per unit; each asserts values, not just that code runs.
convoy_test(test_angles common/test_angles.cpp convoy_common)
convoy_test(test_data_files common/test_data_files.cpp convoy_common)
convoy_test(test_validation common/test_validation.cpp convoy_common)
convoy_test(test_seeded_rng common/test_seeded_rng.cpp convoy_common)
convoy_test(test_hash common/test_hash.cpp convoy_common)
convoy_test(test_separation_watch common/test_separation_watch.cpp convoy_common)

convoy_test(test_thrust_model hull/test_thrust_model.cpp convoy_hull)
convoy_test(test_heron_params hull/test_heron_params.cpp convoy_hull)
convoy_test(test_environment hull/test_environment.cpp convoy_hull)
convoy_test(test_heron_hull hull/test_heron_hull.cpp convoy_hull)
convoy_test(test_hull_fleet hull/test_hull_fleet.cpp convoy_hull)
convoy_test(test_hull_checkpoint hull/test_hull_checkpoint.cpp convoy_hull)
convoy_test(test_maneuvers hull/test_maneuvers.cpp convoy_maneuvers)

convoy_test(test_scalar_pid frontseat/test_scalar_pid.cpp convoy_frontseat)
convoy_test(test_thrust_mixer frontseat/test_thrust_mixer.cpp convoy_frontseat)
convoy_test(test_frontseat frontseat/test_frontseat.cpp convoy_frontseat)
convoy_test(test_crab_estimator frontseat/test_crab_estimator.cpp convoy_frontseat)

convoy_test(test_idl_roundtrip idl/test_idl_roundtrip.cpp convoy_idl)
convoy_test(test_proto_roundtrip idl/test_proto_roundtrip.cpp convoy_proto)

# The demo's executable must run from a fresh build and report a top speed in [1.7, 2.0] m/s.
add_test(NAME hull_report_runs
         COMMAND hull_report --out ${CMAKE_BINARY_DIR}/test-out/hull_report --check)
set_tests_properties(hull_report_runs PROPERTIES LABELS integration)

# The code follows .clang-format (skipped when clang-format is not installed).
find_program(CLANG_FORMAT clang-format)
if(CLANG_FORMAT)
  add_test(NAME clang_format_check
           COMMAND ${CMAKE_SOURCE_DIR}/scripts/check-format ${CLANG_FORMAT}
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(clang_format_check PROPERTIES LABELS lint)
endif()

# The whole-system DDS tests are Python scripts; sanitized processes run 2-3x slower, so they
# halve their warp.
find_program(PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
if(CONVOY_SANITIZE)
  set(CONVOY_TEST_WARP_SCALE 0.5)
else()
  set(CONVOY_TEST_WARP_SCALE 1)
endif()

add_subdirectory(metrics)
add_subdirectory(mission)
add_subdirectory(behaviours)
add_subdirectory(fleet)
add_subdirectory(helm)
add_subdirectory(runner)
add_subdirectory(sweep)
add_subdirectory(auction)
add_subdirectory(agent)
add_subdirectory(dds)
add_subdirectory(network)
add_subdirectory(gs)
add_subdirectory(architecture)
add_subdirectory(interop)
add_subdirectory(install)
add_subdirectory(fuzz)

# The docker-compose five-agent run on podman (slow: builds an image; label "containers").
add_test(NAME containers_compose COMMAND ${CMAKE_SOURCE_DIR}/tests/containers/test_compose.sh)
set_tests_properties(containers_compose PROPERTIES LABELS containers RUN_SERIAL TRUE TIMEOUT 2400)
