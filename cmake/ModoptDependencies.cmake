# Finds the dependencies of modopt's libraries; a missing one stops configuration naming its
# Debian package. Also used by the installed modoptConfig.cmake (static libraries need their
# private deps), so it finds nothing that only the command line or the tests use.
include_guard(GLOBAL)
find_package(PkgConfig QUIET)

macro(modopt_require found what package)
  if(NOT ${found})
    message(FATAL_ERROR "modopt needs ${what}: install the Debian package '${package}' "
                        "(or run scripts/setup.sh as root)")
  endif()
endmacro()

find_package(Eigen3 3.3 QUIET NO_MODULE)
modopt_require(Eigen3_FOUND "Eigen 3" libeigen3-dev)

if(PkgConfig_FOUND)
  pkg_check_modules(IPOPT QUIET IMPORTED_TARGET GLOBAL ipopt)
endif()
modopt_require(IPOPT_FOUND "Ipopt (pkg-config module ipopt)" coinor-libipopt-dev)

find_package(SUNDIALS 6...<7 QUIET CONFIG)
modopt_require(SUNDIALS_FOUND "SUNDIALS 6 (CVODE)" libsundials-dev)
if(NOT TARGET SUNDIALS::sunlinsolklu)
  message(FATAL_ERROR "modopt needs SUNDIALS' KLU linear solver: install 'libsundials-dev' and 'libsuitesparse-dev'")
endif()

find_path(MODOPT_SUITESPARSE_INCLUDE klu.h PATH_SUFFIXES suitesparse)
find_library(MODOPT_KLU_LIBRARY klu)
find_library(MODOPT_CHOLMOD_LIBRARY cholmod)
find_library(MODOPT_SSCONFIG_LIBRARY suitesparseconfig)
if(NOT MODOPT_SUITESPARSE_INCLUDE OR NOT MODOPT_KLU_LIBRARY OR NOT MODOPT_CHOLMOD_LIBRARY OR NOT MODOPT_SSCONFIG_LIBRARY)
  modopt_require(FALSE "SuiteSparse (KLU, CHOLMOD)" libsuitesparse-dev)
endif()
if(NOT TARGET modopt_suitesparse)
  add_library(modopt_suitesparse INTERFACE IMPORTED GLOBAL)
  target_include_directories(modopt_suitesparse INTERFACE ${MODOPT_SUITESPARSE_INCLUDE})
  target_link_libraries(modopt_suitesparse INTERFACE ${MODOPT_KLU_LIBRARY} ${MODOPT_CHOLMOD_LIBRARY} ${MODOPT_SSCONFIG_LIBRARY})
endif()

find_package(nlohmann_json 3 QUIET CONFIG)
modopt_require(nlohmann_json_FOUND "nlohmann_json" nlohmann-json3-dev)

find_package(Threads REQUIRED)
