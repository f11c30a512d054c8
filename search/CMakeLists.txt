# modopt::search: evaluators (simulate, wrench-set), strategies, results files.
modopt_add_layer(search src/evaluator.cpp src/static_cost.cpp src/engine.cpp src/pipeline.cpp src/evaluate_row.cpp src/strategies.cpp
  src/guided.cpp src/search.cpp src/results_file.cpp src/results_row.cpp src/failure_summary.cpp)
target_link_libraries(modopt_search PUBLIC modopt::simulation PRIVATE Threads::Threads)
