# libFuzzer targets, one per parser, under ASan + UBSan (scripts/fuzz.sh). A project of its own,
# so that the g++ build never sees it:
#   cmake -S fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++
cmake_minimum_required(VERSION 3.18)
project(modopt_fuzz LANGUAGES CXX)

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "fuzz/ needs clang for libFuzzer: configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
# Debug keeps Eigen's assertions; -O1 keeps the fuzzers fast. The library gets the coverage
# instrumentation (fuzzer-no-link); only the targets link libFuzzer itself.
set(CMAKE_BUILD_TYPE Debug CACHE STRING "Build type" FORCE)
add_compile_options(-O1 -fno-omit-frame-pointer -fsanitize=fuzzer-no-link,address,undefined
                    -fno-sanitize-recover=undefined)
add_link_options(-fsanitize=address,undefined)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json REQUIRED)

# libmodopt's own target (modopt::core), so that a source added there is built here too.
include(GNUInstallDirs)
include(${CMAKE_CURRENT_SOURCE_DIR}/../cmake/ModoptLayer.cmake)
add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../libmodopt libmodopt)
set(core ${CMAKE_CURRENT_SOURCE_DIR}/../libmodopt)

# The results rows (search/src/results_row.cpp) need only the core and the search headers.
add_library(modopt_results_row STATIC ${core}/../search/src/results_row.cpp)
target_include_directories(modopt_results_row PUBLIC ${core}/../search/include ${core}/../simulation/include
                           ${core}/../allocation/include ${core}/../integrators/include)
target_link_libraries(modopt_results_row PUBLIC modopt::core)

set(MODOPT_FUZZ_TARGETS form_json form_picture form_spec trajectory_json parameter_file wrench_csv bit_string
    wrench_string results_row)
foreach(target ${MODOPT_FUZZ_TARGETS})
  add_executable(fuzz_${target} ${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE modopt::core modopt_results_row)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
