# Fleet messages: the in-memory bus and its comms model, sanitising of received samples.
convoy_test(test_memory_bus test_memory_bus.cpp convoy_fleet)
convoy_test(test_sanitize test_sanitize.cpp convoy_fleet)
