# The stored exhaustive ground truth (data/ground_truth/), read by the tests and by the studies,
# which also write it. zlib reads and writes the gzipped files. Not installed.
find_package(ZLIB QUIET)
modopt_require(ZLIB_FOUND "zlib for the stored ground truth" zlib1g-dev)
add_library(modopt_ground_truth STATIC ground_truth.cpp)
target_include_directories(modopt_ground_truth PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(modopt_ground_truth PUBLIC modopt::search PRIVATE ZLIB::ZLIB)
