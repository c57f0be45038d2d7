# Pure helpers shared by every layer: angle conventions and config validation.
add_library(convoy_common src/angles.cpp src/environment_params.cpp src/param_fields.cpp src/polygon.cpp src/seeded_rng.cpp src/validation.cpp src/shutdown.cpp src/data_files.cpp src/separation_watch.cpp
  src/process_cpu.cpp)
target_include_directories(convoy_common PUBLIC include)
convoy_warnings(convoy_common)


# Protobuf text-format files with file:line:column errors (missions, network scenarios).
add_library(convoy_text_proto text_proto/src/text_proto.cpp)
target_include_directories(convoy_text_proto PUBLIC text_proto/include)
target_link_libraries(convoy_text_proto PUBLIC protobuf::libprotobuf)
convoy_warnings(convoy_text_proto)
