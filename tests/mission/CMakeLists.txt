# Tests of mission: the MissionConfig cross-field rules, the text-format mission loader
# (which also loads the shipped missions/ files) and the options a run applies.
convoy_test(test_mission_config test_mission_config.cpp convoy_mission)
convoy_test(test_mission_loader test_mission_loader.cpp convoy_mission GTest::gmock)
target_compile_definitions(test_mission_loader PRIVATE CONVOY_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
convoy_test(test_mission_options test_mission_options.cpp convoy_mission)
target_compile_definitions(test_mission_options PRIVATE CONVOY_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
