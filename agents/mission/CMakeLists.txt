# Mission config (validated structs) and the protobuf text-format mission loader. The protobuf
# types stay private: users see only MissionConfig and the loader functions.
add_library(convoy_mission src/mission_config.cpp src/mission_loader.cpp src/mission_options.cpp)
target_include_directories(convoy_mission PUBLIC include)
target_link_libraries(convoy_mission
  PUBLIC convoy_agent_params convoy_behaviour_params convoy_auction_params convoy_frontseat
         convoy_fleet convoy_common
  PRIVATE convoy_proto convoy_text_proto)
convoy_warnings(convoy_mission)
