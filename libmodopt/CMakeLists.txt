# modopt::core: forms, parameters, structure matrix, rank, subgroups, trajectories, controller
# law and plant right-hand side. Public interface: Eigen only (JSON parsing is private).
add_library(modopt_core
  src/params.cpp src/form.cpp src/config.cpp src/structure.cpp src/rank.cpp src/subgroups.cpp
  src/module_control.cpp src/trajectory.cpp src/controller.cpp src/plant.cpp)
add_library(modopt::core ALIAS modopt_core)
set_target_properties(modopt_core PROPERTIES EXPORT_NAME core)
target_include_directories(modopt_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(modopt_core PUBLIC Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json)
install(TARGETS modopt_core EXPORT modoptTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
