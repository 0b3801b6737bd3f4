fleet_add_test(world_geometry_test SOURCES planar_geometry_test.cc body_grid_test.cc upright_ray_test.cc LIBS fleet_world)
fleet_add_test(world_rays_test SOURCES world_rays_test.cc LIBS fleet_world)
fleet_add_test(world_physics_test SOURCES world_physics_test.cc LIBS fleet_world)
fleet_add_test(world_parts_test SOURCES moving_path_test.cc contact_fault_test.cc contact_tracker_test.cc
               sensor_noise_test.cc robot_metrics_test.cc random_streams_test.cc static_aware_motion_test.cc
               LIBS fleet_world)
fleet_add_test(world_runner_test SOURCES command_check_test.cc run_summary_test.cc run_coordinator_test.cc summary_file_test.cc
               fault_bus_test.cc
               LIBS fleet_runner nlohmann_json::nlohmann_json)
fleet_add_test(world_neighbour_sensor_test SOURCES neighbour_sensor_test.cc LIBS fleet_world)
fleet_add_test(world_social_force_test SOURCES social_force_test.cc pedestrian_groups_test.cc LIBS fleet_world)
fleet_add_test(world_threads_test SOURCES world_threads_test.cc LIBS fleet_world fleet_bench fleet_scenario)
fleet_add_test(world_velocity_motor_test SOURCES velocity_motor_test.cc LIBS fleet_world)
fleet_add_test(world_rays_ode_test SOURCES world_rays_ode_test.cc LIBS fleet_world fleet_scenario)
