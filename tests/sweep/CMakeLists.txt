# The sweep: its matrix, loader, summary and report (pure), a few runner cells on threads, and
# sweep_smoke, which runs convoy_sweep on missions/sweep/smoke.pbtxt (the full matrices are
# benchmarks: scripts/sweep).
convoy_test(test_sweep_matrix test_sweep_matrix.cpp convoy_sweep)
convoy_test(test_sweep_summary test_sweep_summary.cpp convoy_sweep)
convoy_test(test_sweep_loader test_sweep_loader.cpp convoy_sweep)
target_compile_definitions(test_sweep_loader PRIVATE CONVOY_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
convoy_test(test_sweep_run test_sweep_run.cpp convoy_sweep)
target_compile_definitions(test_sweep_run PRIVATE CONVOY_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_test(NAME sweep_smoke
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sweep_smoke.py $<TARGET_FILE:convoy_sweep_main>
                 ${CMAKE_SOURCE_DIR})
set_tests_properties(sweep_smoke PROPERTIES LABELS integration)
