cmake_minimum_required(VERSION 3.18)
project(modopt VERSION 0.1.0 LANGUAGES CXX)

# modopt: finding structure configurations for flying modular robots (Gabrich et al., IROS 2021).
set(CMAKE_CXX_EXTENSIONS OFF)  # the standard itself is a PUBLIC compile feature of each layer
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MODOPT_BUILD_TESTS "Build the Boost.Test unit tests" ON)
option(MODOPT_BUILD_BENCHMARKS "Build the benchmark executables" ON)
option(MODOPT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# Debian's interpreter (with numpy and pybind11), not whichever python3 comes first on PATH.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()

if(MODOPT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
add_compile_options(-Wall -Wextra)
# One floating-point contraction policy for every unit: no a·b + c fused into an FMA where the
# target has one, so the split scheme's SIMD kernels (built with AVX flags) and the scalar code
# give the same bits (docs/performance.md). Plain x86-64 has no FMA, so nothing changes there.
add_compile_options(-ffp-contract=off)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(ModoptDependencies)
include(ModoptLayer)
# What only the command line and the tests use (not needed by an installed package's consumers).
find_package(CLI11 2 QUIET CONFIG)
modopt_require(CLI11_FOUND "CLI11" libcli11-dev)
if(MODOPT_BUILD_TESTS)
  find_package(Boost 1.74 QUIET COMPONENTS unit_test_framework)
  modopt_require(Boost_FOUND "Boost.Test" libboost-test-dev)
endif()
# MPI: `mpiexec -n R modopt search` (distributed/). Only the modopt binary links it; the
# libraries and the installed package never need it.
set(MPI_CXX_SKIP_MPICXX ON)
find_package(MPI QUIET COMPONENTS CXX)
# Off by default under the sanitizers: Open MPI's own allocations at MPI_Init read as leaks.
set(modopt_mpi_default ${MPI_CXX_FOUND})
if(MODOPT_SANITIZE)
  set(modopt_mpi_default OFF)
endif()
option(MODOPT_MPI "Distributed search over MPI ranks (modopt search under mpiexec or srun)" ${modopt_mpi_default})
if(MODOPT_MPI)
  modopt_require(MPI_CXX_FOUND "MPI for MODOPT_MPI (Open MPI)" "libopenmpi-dev and openmpi-bin")
  message(STATUS "modopt: MPI ON (${MPIEXEC_EXECUTABLE}, MPI ${MPI_CXX_VERSION})")
elseif(MODOPT_SANITIZE AND MPI_CXX_FOUND)
  message(STATUS "modopt: MPI off under MODOPT_SANITIZE (-DMODOPT_MPI=ON to build it anyway)")
else()
  message(STATUS "modopt: MPI off (modopt search runs in one process; install libopenmpi-dev for mpiexec)")
endif()

include(GNUInstallDirs)
add_subdirectory(libmodopt)
add_subdirectory(allocation)
add_subdirectory(integrators)
add_subdirectory(simulation)
add_subdirectory(search)
add_subdirectory(experiment)
add_subdirectory(design)
if(MODOPT_MPI)
  add_subdirectory(distributed)
endif()
add_subdirectory(cli)
add_subdirectory(python)
if(MODOPT_BUILD_TESTS OR MODOPT_BUILD_BENCHMARKS)
  add_subdirectory(ground_truth)
endif()
if(MODOPT_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(MODOPT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Installable package: find_package(modopt) then link modopt::core, modopt::search, ...
include(CMakePackageConfigHelpers)
install(EXPORT modoptTargets NAMESPACE modopt:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/modopt)
configure_package_config_file(cmake/modoptConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/modoptConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/modopt)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/modoptConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/modoptConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/modoptConfigVersion.cmake
  cmake/ModoptDependencies.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/modopt)
install(DIRECTORY data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/modopt)
