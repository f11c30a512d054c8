# Checks of the source tree itself (no build output needed).

# The tests stand on the libraries and ground_truth/, never on benchmarks/.
add_test(NAME tests_link_no_benchmarks
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests_link_no_benchmarks.py ${PROJECT_SOURCE_DIR})
set_tests_properties(tests_link_no_benchmarks PROPERTIES PASS_REGULAR_EXPRESSION "tests link no benchmarks: ok")

# Each header's functions are defined in the source file of the same name (or a part of it).
add_test(NAME header_placement
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/header_placement.py ${PROJECT_SOURCE_DIR})
set_tests_properties(header_placement PROPERTIES PASS_REGULAR_EXPRESSION "header placement: ok")

# Every C++ file is as clang-format 14 writes it (.clang-format); scripts/check_format.sh --fix
# rewrites the ones that are not.
add_test(NAME source_format COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check_format.sh)
set_tests_properties(source_format PROPERTIES PASS_REGULAR_EXPRESSION "check_format: [0-9]+ C\\+\\+ files formatted")

# scripts/test.sh, fuzz.sh and random_polyominoes.py: --help and an unknown argument do no work.
add_test(NAME script_usage COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/script_usage.sh ${Python3_EXECUTABLE}
         ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/script_usage)
set_tests_properties(script_usage PROPERTIES PASS_REGULAR_EXPRESSION "script usage: 4 scripts")
