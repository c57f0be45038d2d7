# The helm behaviours: ConvoyPD and its law, ConvoyBaseline, the point queue, waypoint, collision avoidance, the
# operating region and the safety guard.
convoy_test(test_convoy_pd_law test_convoy_pd_law.cpp convoy_behaviours)
convoy_test(test_point_queue test_point_queue.cpp convoy_behaviours)
convoy_test(test_waypoint test_waypoint.cpp convoy_behaviours)
convoy_test(test_convoy_pd test_convoy_pd.cpp convoy_behaviours)
convoy_test(test_convoy_baseline test_convoy_baseline.cpp convoy_behaviours)
convoy_test(test_collision_avoidance test_collision_avoidance.cpp convoy_behaviours)
convoy_test(test_op_region test_op_region.cpp convoy_behaviours)
convoy_test(test_safety_guard test_safety_guard.cpp convoy_behaviours)
