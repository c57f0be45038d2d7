# Fuzz targets (libFuzzer), one per untrusted input: mission files, network scenarios, fleet
# logs, QoS profile files, and every IDL type from the wire. Seed corpora are in corpus/<target>/; every input
# that once crashed a target is kept in regressions/<target>/.
#
# With CONVOY_FUZZ (clang, scripts/build --fuzz into build-fuzz/) each target is a libFuzzer
# executable under ASan + UBSan, and ctest (label "fuzz") runs it for CONVOY_FUZZ_SECONDS
# from its corpus; new inputs go to the build tree, never the source. In the ordinary builds
# each is a replay executable (replay_main.cpp) that runs the corpus and the regressions
# once (label "unit"), so the crashes stay fixed under GCC and the sanitizer build.
set(CONVOY_FUZZ_SECONDS 30 CACHE STRING "wall seconds each fuzz target runs under ctest")
# A fixed seed, so that a run on a clean clone (CI's) mutates the same way as the one before
# it: what it finds can be found again. 0 lets libFuzzer seed itself from the clock (for a
# longer campaign that looks further than the last one did).
set(CONVOY_FUZZ_SEED 1 CACHE STRING "libFuzzer -seed for the ctest fuzz runs; 0 = from the clock")

set(fuzz_mission_loader_libs convoy_mission)
set(fuzz_scenario_loader_libs convoy_network_scenario convoy_common)
set(fuzz_fleet_log_libs convoy_gs_core)
set(fuzz_wire_libs convoy_dds convoy_fleet)
set(fuzz_qos_loader_libs convoy_dds)

set(fuzz_all)
foreach(target mission_loader scenario_loader fleet_log wire qos_loader)
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
  set(regressions ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
  if(CONVOY_FUZZ)
    set(name fuzz_${target})
    add_executable(${name} fuzz_${target}.cpp)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    set(work ${CMAKE_BINARY_DIR}/fuzz-out/${target})
    file(MAKE_DIRECTORY ${work}/corpus ${work}/crashes)
    set(seeds ${corpus})
    set(max_len 8192)
    if(target STREQUAL "qos_loader")
      set(max_len 65536)  # the shipped profile file, 40 kB, is a seed
    endif()
    if(EXISTS ${regressions})
      list(APPEND seeds ${regressions})
    endif()
    add_test(NAME ${name}
             COMMAND ${name} -max_total_time=${CONVOY_FUZZ_SECONDS} -seed=${CONVOY_FUZZ_SEED} -timeout=10
                     -rss_limit_mb=2048 -max_len=${max_len} -print_final_stats=1
                     -artifact_prefix=${work}/crashes/ ${work}/corpus ${seeds})
    set_tests_properties(${name} PROPERTIES LABELS fuzz TIMEOUT 300)
  else()
    set(name fuzz_replay_${target})
    add_executable(${name} fuzz_${target}.cpp replay_main.cpp)
    set(inputs ${corpus})
    if(EXISTS ${regressions})
      list(APPEND inputs ${regressions})
    endif()
    add_test(NAME ${name} COMMAND ${name} ${inputs})
    set_tests_properties(${name} PROPERTIES LABELS unit)
  endif()
  target_link_libraries(${name} PRIVATE ${fuzz_${target}_libs})
  convoy_warnings(${name})
  list(APPEND fuzz_all ${name})
endforeach()
# What scripts/build --fuzz builds: the fuzz targets and nothing else.
add_custom_target(fuzz_targets DEPENDS ${fuzz_all})
