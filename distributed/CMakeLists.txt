# modopt::distributed: `modopt search` on the ranks of an MPI job. Rank 0 runs the search and
# hands chunks of each batch to the other ranks (search::RemoteWorkers). Only the modopt binary
# links it, and it is not installed: the installed libraries never need MPI.
add_library(modopt_distributed STATIC src/session.cpp src/wire.cpp src/polling.cpp src/coordinator.cpp
  src/worker_rank.cpp src/join_watchdog.cpp src/search_world.cpp)
add_library(modopt::distributed ALIAS modopt_distributed)
target_include_directories(modopt_distributed PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(modopt_distributed PUBLIC MPI::MPI_CXX modopt::search PRIVATE Threads::Threads)
