# The installed package and the setup lists.

# The installed package works for another CMake project (consumer/; not under sanitizers: the
# consumer is built without them).
if(NOT MODOPT_SANITIZE)
  add_test(NAME install_consumer
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.sh ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/consumer)
  set_tests_properties(install_consumer PROPERTIES PASS_REGULAR_EXPRESSION "subgroups 3")
endif()

# scripts/setup.sh --minimal: a subset of the default list that holds what the build requires.
add_test(NAME setup_minimal_list COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_setup_lists.py ${PROJECT_SOURCE_DIR})
set_tests_properties(setup_minimal_list PROPERTIES PASS_REGULAR_EXPRESSION "setup lists: ok")
