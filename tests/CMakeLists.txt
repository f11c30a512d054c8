# The tests, one directory per kind, each with its own CMakeLists.txt so that tests of one kind
# are added without editing the others: unit/ (Boost.Test executables), cli/ (the modopt command
# run by scripts), studies/ (the benchmark studies and their figure scripts), mpi/ (distributed
# search), python/ (import modopt, the README and the notebooks), install/ (the installed package
# and the setup lists). support/ holds the scripts that several kinds share.

# Boost.Test suites: what every unit test links, and where it finds the data and the modopt binary.
set(MODOPT_TEST_ARGS --color_output=no --log_level=test_suite --report_level=short)
add_library(modopt_test_support INTERFACE)
target_link_libraries(modopt_test_support INTERFACE modopt::core Boost::unit_test_framework)
target_compile_definitions(modopt_test_support INTERFACE
  MODOPT_DATA_DIR="${PROJECT_SOURCE_DIR}/data" MODOPT_CLI="$<TARGET_FILE:modopt>"
  MODOPT_SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}/scratch")
target_include_directories(modopt_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/unit)

# The figure scripts, the animation and the XML checks run on the interpreter that the top-level
# CMakeLists.txt chose (Debian's, with numpy and matplotlib).
find_package(Python3 COMPONENTS Interpreter REQUIRED)
set(MODOPT_TEST_SUPPORT ${CMAKE_CURRENT_SOURCE_DIR}/support)

add_subdirectory(unit)
add_subdirectory(cli)
add_subdirectory(install)
if(MODOPT_BUILD_BENCHMARKS)
  add_subdirectory(studies)
endif()
if(MODOPT_MPI)
  add_subdirectory(mpi)
endif()
if(MODOPT_BUILD_PYTHON)
  add_subdirectory(python)
endif()
