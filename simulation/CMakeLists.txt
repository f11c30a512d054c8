# modopt::simulation: the closed loop of paper Fig. 4 (controller, allocation, plant, integrator)
# and the split scheme, its default integrator.
modopt_add_layer(simulation src/simulator.cpp src/scheme.cpp src/integration.cpp src/split_stepper.cpp
  src/tabulated_trajectory.cpp src/closed_loop_run.cpp src/batch_simulator.cpp src/kernels/node_sweep.cpp src/kernels/node_sweep_portable.cpp
  src/kernels/node_sweep_avx2.cpp src/kernels/node_sweep_avx512.cpp src/dock_load_recorder.cpp
  src/dock_meter.cpp src/control_grid.cpp src/kernels/rigid_body.cpp
  src/kernels/box_interior.cpp src/kernels/roll_set_points.cpp src/lane_allocation.cpp src/lane_commands.cpp
  src/kernels/controller.cpp src/kernels/roll_errors.cpp src/kernels/lanes_portable.cpp src/kernels/lanes_avx2.cpp
  src/kernels/lanes_avx512.cpp src/lane_controller.cpp)
target_link_libraries(modopt_simulation PUBLIC modopt::core modopt::allocation modopt::integrators)
# The wide kernels: their own -m flags, chosen at run time (src/kernels/node_sweep.hpp). Only
# x86-64 compilers know these flags; elsewhere the same units build as the portable level.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set_source_files_properties(src/kernels/node_sweep_avx2.cpp src/kernels/lanes_avx2.cpp PROPERTIES
    COMPILE_OPTIONS "-mavx2")
  set_source_files_properties(src/kernels/node_sweep_avx512.cpp src/kernels/lanes_avx512.cpp PROPERTIES
    COMPILE_OPTIONS "-mavx512f;-mavx512dq;-mprefer-vector-width=512")
endif()
