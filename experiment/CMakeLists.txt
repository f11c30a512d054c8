# modopt::experiment: one experiment (form, parameters, task, options, method) described by the
# field lists, read from and written to experiment files, and run: what the command line, Python
# and the studies translate to and from.
modopt_add_layer(experiment src/experiment.cpp src/run.cpp src/report.cpp src/failure_report.cpp src/dock_flight.cpp src/top_rows.cpp
                  src/effort_accuracy.cpp)
target_link_libraries(modopt_experiment PUBLIC modopt::search nlohmann_json::nlohmann_json)
