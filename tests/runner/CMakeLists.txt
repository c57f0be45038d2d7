# End-to-end runs of the deterministic runner.
convoy_test(test_convoy_run test_convoy_run.cpp convoy_runner)
