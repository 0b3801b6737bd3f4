# fleet-sim --bench: the world alone with in-process controllers, and a bare ODE baseline.
add_library(fleet_bench STATIC world_alone.cc)
fleet_part_include(fleet_bench bench)
target_link_libraries(fleet_bench PUBLIC fleet_world PRIVATE fleet_run_core fleet_controller fleet_direct_observation PkgConfig::ODE)
fleet_warnings(fleet_bench)
