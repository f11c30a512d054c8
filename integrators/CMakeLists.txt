# modopt::integrators: CVODE (dense or KLU) and a fixed-step RK4 behind one interface.
# SUNDIALS and KLU are linked here and only here.
add_library(modopt_integrators src/integrator.cpp src/rk4_integrator.cpp src/cvode_integrator.cpp)
add_library(modopt::integrators ALIAS modopt_integrators)
set_target_properties(modopt_integrators PROPERTIES EXPORT_NAME integrators)
target_include_directories(modopt_integrators PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(modopt_integrators PRIVATE SUNDIALS::cvodes SUNDIALS::nvecserial SUNDIALS::sunmatrixdense
  SUNDIALS::sunlinsoldense SUNDIALS::sunmatrixsparse SUNDIALS::sunlinsolklu SUNDIALS::sunnonlinsolfixedpoint
  modopt_suitesparse)
install(TARGETS modopt_integrators EXPORT modoptTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
