# Tests of guardrails.
convoy_test(test_collision_avoidance test_collision_avoidance.cpp convoy_behaviours)
convoy_test(test_op_region test_op_region.cpp convoy_behaviours)
