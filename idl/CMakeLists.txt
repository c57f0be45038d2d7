# Wire and log types, generated at build time (never committed).
#   *.idl   -> fastddsgen -> convoy_idl   (Fast DDS types)
#   *.proto -> protoc     -> convoy_proto (mission files, logs)

find_program(FASTDDSGEN fastddsgen REQUIRED)

set(CONVOY_IDL_FILES ${CMAKE_CURRENT_SOURCE_DIR}/convoy_types.idl)
set(IDL_OUT ${CMAKE_BINARY_DIR}/generated/idl)
set(IDL_SOURCES)
foreach(idl ${CONVOY_IDL_FILES})
  get_filename_component(stem ${idl} NAME_WE)
  list(APPEND IDL_SOURCES ${IDL_OUT}/${stem}.cxx ${IDL_OUT}/${stem}PubSubTypes.cxx)
  list(APPEND IDL_HEADERS ${IDL_OUT}/${stem}.h ${IDL_OUT}/${stem}PubSubTypes.h)
endforeach()

# One fastddsgen run for every IDL file: each run pays a ~2 s JVM start.
add_custom_command(
  OUTPUT ${IDL_SOURCES} ${IDL_HEADERS}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${IDL_OUT}
  COMMAND ${FASTDDSGEN} -replace -d ${IDL_OUT} ${CONVOY_IDL_FILES}
  DEPENDS ${CONVOY_IDL_FILES}
  COMMENT "fastddsgen: generating DDS types"
  VERBATIM)

add_library(convoy_idl ${IDL_SOURCES})
target_include_directories(convoy_idl SYSTEM PUBLIC ${IDL_OUT})
target_link_libraries(convoy_idl PUBLIC fastrtps fastcdr)

set(CONVOY_PROTO_FILES ${CMAKE_CURRENT_SOURCE_DIR}/convoy_log.proto
                       ${CMAKE_CURRENT_SOURCE_DIR}/mission.proto
                       ${CMAKE_CURRENT_SOURCE_DIR}/network_scenario.proto
                       ${CMAKE_CURRENT_SOURCE_DIR}/sweep.proto)
add_library(convoy_proto)
target_include_directories(convoy_proto SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(convoy_proto PUBLIC protobuf::libprotobuf)
protobuf_generate(TARGET convoy_proto LANGUAGE cpp PROTOS ${CONVOY_PROTO_FILES}
                  PROTOC_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
