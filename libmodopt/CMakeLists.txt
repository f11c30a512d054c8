# modopt::core: forms, parameters, structure matrix, rank, subgroups, trajectories, controller
# law and plant right-hand side. Public interface: Eigen only (JSON parsing is private).
modopt_add_layer(core
  src/outcome.cpp src/fields.cpp src/params.cpp src/form.cpp src/config.cpp src/structure.cpp src/rank.cpp src/subgroups.cpp
  src/draw.cpp src/threads.cpp src/output_file.cpp src/polyomino.cpp src/piecewise_polynomial.cpp src/polynomial_trajectory.cpp
  src/waypoint_trajectory.cpp src/sampled_trajectory.cpp src/dock_loads.cpp
  src/module_control.cpp src/trajectory.cpp src/controller.cpp src/static_feasibility.cpp src/plant.cpp
  src/text_input.cpp src/json_input.cpp src/json_fields.cpp src/parameter_file.cpp src/wrench_text.cpp)
target_link_libraries(modopt_core PUBLIC Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json)
