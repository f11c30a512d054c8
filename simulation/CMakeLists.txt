# modopt::simulation: the closed loop of paper Fig. 4 (controller, allocation, plant, integrator).
add_library(modopt_simulation src/simulator.cpp)
add_library(modopt::simulation ALIAS modopt_simulation)
set_target_properties(modopt_simulation PROPERTIES EXPORT_NAME simulation)
target_include_directories(modopt_simulation PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(modopt_simulation PUBLIC modopt::core modopt::allocation modopt::integrators)
install(TARGETS modopt_simulation EXPORT modoptTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
