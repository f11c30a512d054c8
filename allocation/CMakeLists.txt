# modopt::allocation: eq. (6) behind one interface; Ipopt is linked here and only here.
add_library(modopt_allocation src/allocator.cpp src/box_qp3.cpp src/active_set.cpp src/ipopt_backend.cpp)
add_library(modopt::allocation ALIAS modopt_allocation)
set_target_properties(modopt_allocation PROPERTIES EXPORT_NAME allocation)
target_include_directories(modopt_allocation PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(modopt_allocation PUBLIC modopt::core PRIVATE PkgConfig::IPOPT)
install(TARGETS modopt_allocation EXPORT modoptTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
