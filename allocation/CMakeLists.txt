# modopt::allocation: eq. (6) behind one interface; Ipopt is linked here and only here.
modopt_add_layer(allocation src/allocator.cpp src/box_qp3.cpp src/box_qp3_interior.cpp src/active_set.cpp
  src/ipopt_backend.cpp src/dual_active_set.cpp)
target_link_libraries(modopt_allocation PUBLIC modopt::core PRIVATE PkgConfig::IPOPT)
