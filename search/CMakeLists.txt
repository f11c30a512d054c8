# modopt::search: evaluators (simulate, wrench-set), strategies, results files.
add_library(modopt_search src/evaluators.cpp src/search.cpp src/results_file.cpp)
add_library(modopt::search ALIAS modopt_search)
set_target_properties(modopt_search PROPERTIES EXPORT_NAME search)
target_include_directories(modopt_search PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(modopt_search PUBLIC modopt::simulation PRIVATE Threads::Threads)
install(TARGETS modopt_search EXPORT modoptTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
