cmake_minimum_required(VERSION 3.25)
project(convoy_dds VERSION 0.1.0 LANGUAGES CXX)

# Decentralised linear convoying of autonomous surface vessels over DDS.
# Layers: common/ and the pure libraries under sim_server/ and agents/ never include a
# middleware header; DDS adapters and executables sit on top of them.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(CONVOY_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CONVOY_WERROR "Treat warnings in project code as errors" ON)
option(CONVOY_FUZZ "Build the libFuzzer targets (clang) with ASan + UBSan (tests/fuzz/)" OFF)

if(CONVOY_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(CONVOY_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "CONVOY_FUZZ needs clang (libFuzzer): configure with CXX=clang++")
  endif()
  # Coverage for libFuzzer in all project code; the fuzz targets link its main.
  add_compile_options(-fsanitize=address,undefined,fuzzer-no-link -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Project code builds clean with these; generated code (fastddsgen, protoc) is exempt.
function(convoy_warnings target)
  # GCC 12 at -O3 reports false maybe-uninitialized warnings inside std::string copies
  # (GCC bug 105562), so that one warning stays a warning.
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                           -Wno-sign-conversion -Wno-error=maybe-uninitialized)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")  # the fuzz build: that GCC warning is unknown
    target_compile_options(${target} PRIVATE -Wno-unknown-warning-option)
  endif()
  if(CONVOY_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fastcdr REQUIRED)
find_package(fastrtps 2.9 REQUIRED)
find_package(Protobuf 3.21 REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(CLI11 2.1 REQUIRED CONFIG)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenSSL 3 REQUIRED)

# Ask CMake for its code model (targets, sources, link dependencies) at generate time: the
# architecture test reads it to check that dependency arrows go one way.
file(WRITE "${CMAKE_BINARY_DIR}/.cmake/api/v1/query/codemodel-v2" "")

enable_testing()
include(GoogleTest)

# Registers a googletest executable built from one source file.
function(convoy_test name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  convoy_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endfunction()

add_subdirectory(common)
add_subdirectory(idl)
add_subdirectory(sim_server)
add_subdirectory(agents)
add_subdirectory(ground_station)
add_subdirectory(tests)

# cmake --install build --prefix P: the executables in P/bin, and what they look up at run time
# (missions, QoS profiles, the plot and demo scripts) in P/share/convoy-dds, found relative to
# the executable (convoy/common/data_files.h), so the tree runs with no source checkout.
include(GNUInstallDirs)
set(CONVOY_INSTALLED_PROGRAMS convoy_bench convoy_sweep_main convoy_agent_main sim_server convoy_gs
                              hull_report point_latency_bench network_scenario)
install(TARGETS ${CONVOY_INSTALLED_PROGRAMS} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# What the install needs built, for a build that makes only that (the container image).
add_custom_target(installed_programs DEPENDS ${CONVOY_INSTALLED_PROGRAMS})
set(CONVOY_SHARE_DIR ${CMAKE_INSTALL_DATADIR}/convoy-dds)
install(DIRECTORY missions qos DESTINATION ${CONVOY_SHARE_DIR})
install(PROGRAMS scripts/plot_convoy.py scripts/demo_dds.py scripts/bench_dds.py
                 scripts/network_sweep.py DESTINATION ${CONVOY_SHARE_DIR}/scripts)
install(FILES scripts/convoy_fleet.py scripts/network_kernel.py scripts/rtps_wire.py
        DESTINATION ${CONVOY_SHARE_DIR}/scripts)
install(PROGRAMS docker/ground_station.sh DESTINATION ${CONVOY_SHARE_DIR}/docker)
