# End-to-end runs of the deterministic runner.
convoy_test(test_convoy_run test_convoy_run.cpp convoy_runner)

add_test(NAME convoy_bench_cli
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/convoy_bench_cli.sh $<TARGET_FILE:convoy_bench>
                 ${CMAKE_SOURCE_DIR})
set_tests_properties(convoy_bench_cli PROPERTIES LABELS integration)
