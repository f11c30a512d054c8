# The `modopt` command line. Only this layer prints.
add_executable(modopt main.cpp common.cpp cmd_form.cpp cmd_rank.cpp cmd_subgroups.cpp cmd_draw.cpp cmd_allocate.cpp
  cmd_simulate.cpp cmd_search.cpp cmd_loads.cpp cmd_design.cpp progress_meter.cpp search_estimate.cpp outcome_text.cpp
  search_top.cpp margins_text.cpp)
if(MODOPT_MPI)
  # MPI first on the link line: Ipopt's MUMPS (its sequential build) exports do-nothing MPI_Init,
  # MPI_Comm_rank and MPI_Finalize, and whichever library comes first provides them.
  target_sources(modopt PRIVATE search_world_mpi.cpp)
  target_link_libraries(modopt PRIVATE MPI::MPI_CXX modopt::distributed)
else()
  target_sources(modopt PRIVATE search_world_local.cpp)
endif()
target_link_libraries(modopt PRIVATE modopt::experiment modopt::design CLI11::CLI11 nlohmann_json::nlohmann_json)
install(TARGETS modopt)
