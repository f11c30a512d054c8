# Benchmark and study executables: each reads a suite from data/suites/ and writes long-format
# CSV (see docs/benchmarks.md). They share the study library; none is installed.
add_library(modopt_study STATIC study/suite.cpp study/csv.cpp study/app.cpp study/instances.cpp
  study/child_process.cpp)
target_include_directories(modopt_study PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(modopt_study PUBLIC modopt::search nlohmann_json::nlohmann_json CLI11::CLI11)
target_compile_definitions(modopt_study PRIVATE
  MODOPT_DATA_DIR="${PROJECT_SOURCE_DIR}/data" MODOPT_VERSION="${PROJECT_VERSION}")

set(MODOPT_STUDIES bench_allocation bench_simulation bench_search bench_guided study_fig3 study_fig8 study_fig9 study_flight
  study_docks)
foreach(study IN LISTS MODOPT_STUDIES)
  add_executable(${study} ${study}.cpp)
  target_link_libraries(${study} PRIVATE modopt_study)
endforeach()

# bench_guided reads and writes the stored ground truth (ground_truth/).
target_link_libraries(bench_guided PRIVATE modopt_ground_truth)

# bench_design drives the design layer.
add_executable(bench_design bench_design.cpp)
target_link_libraries(bench_design PRIVATE modopt_study modopt::design)

# bench_scaling measures whole modopt processes, alone or under mpiexec.
add_executable(bench_scaling bench_scaling.cpp)
target_link_libraries(bench_scaling PRIVATE modopt_study)
target_compile_definitions(bench_scaling PRIVATE MODOPT_CLI="$<TARGET_FILE:modopt>"
  MODOPT_MPIEXEC="$<$<BOOL:${MODOPT_MPI}>:${MPIEXEC_EXECUTABLE}>")
add_dependencies(bench_scaling modopt)
