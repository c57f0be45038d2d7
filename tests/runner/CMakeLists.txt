# End-to-end runs of the deterministic runner.
convoy_test(test_convoy_run test_convoy_run.cpp convoy_runner convoy_mission
            convoy_network_scenario)

add_test(NAME convoy_bench_cli
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/convoy_bench_cli.sh $<TARGET_FILE:convoy_bench>
                 ${CMAKE_SOURCE_DIR})
set_tests_properties(convoy_bench_cli PROPERTIES LABELS integration)

# Issue 3's Table I floors on the shipped stress circuit (deterministic: a regression check).
add_test(NAME stress_circuit_floors
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/stress_circuit_floors.py $<TARGET_FILE:convoy_bench>
                 ${CMAKE_SOURCE_DIR})
set_tests_properties(stress_circuit_floors PROPERTIES LABELS integration)
