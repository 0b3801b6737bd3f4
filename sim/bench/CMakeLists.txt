# fleet-sim --bench: the world alone with in-process controllers, and a bare ODE baseline.
add_library(fleet_bench STATIC world_alone.cc)
target_include_directories(fleet_bench PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fleet_bench PUBLIC fleet_world fleet_controller PkgConfig::ODE)
fleet_warnings(fleet_bench)
