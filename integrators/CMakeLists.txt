# modopt::integrators: CVODE (dense or KLU) and a fixed-step RK4 behind one interface; their
# outcomes are modopt::core's. SUNDIALS and KLU are linked here and only here.
modopt_add_layer(integrators src/integrator.cpp src/rk4_integrator.cpp src/cvode_integrator.cpp)
target_link_libraries(modopt_integrators PUBLIC modopt::core
  PRIVATE SUNDIALS::cvodes SUNDIALS::nvecserial SUNDIALS::sunmatrixdense
  SUNDIALS::sunlinsoldense SUNDIALS::sunmatrixsparse SUNDIALS::sunlinsolklu SUNDIALS::sunnonlinsolfixedpoint
  modopt_suitesparse)
