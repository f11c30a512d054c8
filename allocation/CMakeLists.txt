# modopt::allocation: eq. (6) behind one interface; Ipopt is linked here and only here.
modopt_add_layer(allocation src/allocator.cpp src/box_qp3.cpp src/box_qp3_interior.cpp src/box_qp3_unreachable.cpp src/box_qp3_face.cpp
  src/active_set.cpp src/ipopt_backend.cpp src/dual_active_set.cpp src/dock_constraints.cpp src/dock_active_set.cpp
  src/cone_certificate.cpp)
target_link_libraries(modopt_allocation PUBLIC modopt::core PRIVATE PkgConfig::IPOPT)
# Every executable of this build that links the allocation (the modopt binary, the tests, the
# benchmarks) keeps the BLAS under MUMPS to one thread from before its libraries load.
target_sources(modopt_allocation INTERFACE
  $<BUILD_INTERFACE:$<$<STREQUAL:$<TARGET_PROPERTY:TYPE>,EXECUTABLE>:${CMAKE_CURRENT_SOURCE_DIR}/src/one_blas_thread.cpp>>)
