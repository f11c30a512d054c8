# modopt::simulation: the closed loop of paper Fig. 4 (controller, allocation, plant, integrator)
# and the split scheme, its default integrator.
modopt_add_layer(simulation src/simulator.cpp src/scheme.cpp src/integration.cpp src/split_stepper.cpp
  src/dock_load_recorder.cpp)
target_link_libraries(modopt_simulation PUBLIC modopt::core modopt::allocation modopt::integrators)
