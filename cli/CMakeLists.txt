# The `modopt` command line. Only this layer prints.
add_executable(modopt main.cpp common.cpp cmd_form.cpp cmd_rank.cpp cmd_subgroups.cpp cmd_draw.cpp cmd_allocate.cpp cmd_simulate.cpp cmd_search.cpp)
target_link_libraries(modopt PRIVATE modopt::search CLI11::CLI11 nlohmann_json::nlohmann_json)
install(TARGETS modopt)
