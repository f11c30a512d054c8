# Boost.Test suites, one executable per layer area, all run by ctest.
set(MODOPT_TEST_ARGS --color_output=no --log_level=test_suite --report_level=short)

function(modopt_test name)
  add_executable(${name} ${name}.cpp ${ARGN})
  target_link_libraries(${name} PRIVATE modopt_test_support)
  add_test(NAME ${name} COMMAND ${name} ${MODOPT_TEST_ARGS})
endfunction()

add_library(modopt_test_support INTERFACE)
target_link_libraries(modopt_test_support INTERFACE modopt::core Boost::unit_test_framework)
target_compile_definitions(modopt_test_support INTERFACE
  MODOPT_DATA_DIR="${PROJECT_SOURCE_DIR}/data" MODOPT_CLI="$<TARGET_FILE:modopt>")
target_include_directories(modopt_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})

modopt_test(test_forms)
modopt_test(test_structure)
modopt_test(test_subgroups)
modopt_test(test_cli)
add_dependencies(test_cli modopt)
modopt_test(test_allocation)
target_link_libraries(test_allocation PRIVATE modopt::allocation)
modopt_test(test_simulation)
target_link_libraries(test_simulation PRIVATE modopt::simulation)
modopt_test(test_search)
target_link_libraries(test_search PRIVATE modopt::search)
add_dependencies(test_search modopt)

# The installed package works for another CMake project (not under sanitizers: the consumer
# is built without them).
if(NOT MODOPT_SANITIZE)
  add_test(NAME install_consumer
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer/run.sh ${PROJECT_BINARY_DIR}
            ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer)
  set_tests_properties(install_consumer PROPERTIES PASS_REGULAR_EXPRESSION "subgroups 3")
endif()
