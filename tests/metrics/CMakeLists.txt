# Tests of metrics.
convoy_test(test_trail_projection test_trail_projection.cpp convoy_metrics)
convoy_test(test_convoy_metrics test_convoy_metrics.cpp convoy_metrics)
