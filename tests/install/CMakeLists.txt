# cmake --install gives a tree that runs convoy_bench, the demo and convoy_gs report with no
# source checkout (a DDS fleet on domains of its own, loopback).
set(CONVOY_INSTALL_TEST_WARP 20)
if(CONVOY_SANITIZE)
  set(CONVOY_INSTALL_TEST_WARP 10)
endif()
add_test(NAME install_tree
         COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_install_tree.py
                 --build ${CMAKE_BINARY_DIR} --cmake ${CMAKE_COMMAND}
                 --out ${CMAKE_BINARY_DIR}/test-out/install_tree --warp ${CONVOY_INSTALL_TEST_WARP})
set_tests_properties(install_tree PROPERTIES LABELS "install;dds;integration" RUN_SERIAL TRUE
                     TIMEOUT 900)
