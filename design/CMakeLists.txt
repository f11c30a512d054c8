# modopt::design: the structure's form and configuration searched together (the paper's future
# work): fixed polyominoes screened and searched form by form, ranked designs in a resumable file.
modopt_add_layer(design src/candidates.cpp src/screen.cpp src/local_search.cpp src/constrained_starts.cpp src/design.cpp src/design_file.cpp src/report.cpp)
target_link_libraries(modopt_design PUBLIC modopt::experiment PRIVATE Threads::Threads)
