convoy_test(test_agent test_agent.cpp convoy_agent)
