# What the processes share at their edges: LCM connection, flags, stop flag, clock.
add_library(fleet_transport STATIC cli_flags.cc lanes.cc lcm_connection.cc process_stats.cc stop_flag.cc wall_clock.cc)
target_include_directories(fleet_transport PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fleet_transport PUBLIC fleet_lcmtypes PkgConfig::LCM)
fleet_warnings(fleet_transport)
