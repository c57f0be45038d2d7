# Dependency arrows go one way (allowed_deps.txt), and the checker catches one that does not.
add_test(NAME architecture
         COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_architecture.py ${CMAKE_BINARY_DIR}
                 ${CMAKE_SOURCE_DIR})
add_test(NAME architecture_catches_a_wrong_arrow
         COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_architecture.py ${CMAKE_BINARY_DIR}
                 ${CMAKE_SOURCE_DIR} --drop convoy_agent:convoy_behaviours)
set_tests_properties(architecture architecture_catches_a_wrong_arrow PROPERTIES
                     LABELS architecture ENVIRONMENT "CMAKE=${CMAKE_COMMAND}")
