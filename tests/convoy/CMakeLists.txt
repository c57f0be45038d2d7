# Unit tests of the convoy core.
convoy_test(test_convoy_pd_law test_convoy_pd_law.cpp convoy_behaviours)
convoy_test(test_point_queue test_point_queue.cpp convoy_behaviours)
convoy_test(test_waypoint test_waypoint.cpp convoy_behaviours)
convoy_test(test_dubins_bid test_dubins_bid.cpp convoy_auction)
convoy_test(test_memory_bus test_memory_bus.cpp convoy_fleet)
convoy_test(test_helm test_helm.cpp convoy_helm)
convoy_test(test_convoy_pd test_convoy_pd.cpp convoy_behaviours)
