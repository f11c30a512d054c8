# libFuzzer targets, one per parser, on the core library built with ASan + UBSan (scripts/fuzz.sh).
# A project of its own over the main one, so that the g++ build never sees it:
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
set(MODOPT_BUILD_TESTS OFF CACHE BOOL "" FORCE)
set(MODOPT_BUILD_BENCHMARKS OFF CACHE BOOL "" FORCE)
add_subdirectory(.. modopt EXCLUDE_FROM_ALL)

set(MODOPT_FUZZ_TARGETS form_json form_picture form_spec trajectory_json parameter_file wrench_csv bit_string
    wrench_string)
foreach(target ${MODOPT_FUZZ_TARGETS})
  add_executable(fuzz_${target} ${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE modopt::core)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
