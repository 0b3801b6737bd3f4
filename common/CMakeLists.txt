# Process utilities of the mains: monotonic clock, stop flag, process stats, flags.
add_library(fleet_common STATIC cli.cc open_files.cc process_stats.cc stop_flag.cc wall_clock.cc)
fleet_part_include(fleet_common common)
fleet_warnings(fleet_common)
target_link_libraries(fleet_common PUBLIC CLI11::CLI11)

# A small worker pool for per-index work (the world's per-robot queries); no I/O.
find_package(Threads REQUIRED)
add_library(fleet_thread_pool STATIC thread_pool.cc)
fleet_part_include(fleet_thread_pool common)
fleet_warnings(fleet_thread_pool)
target_link_libraries(fleet_thread_pool PUBLIC Threads::Threads)
