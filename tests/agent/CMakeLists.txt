# Controller tests: synthetic sensor readings, and the real world's closed loop.
add_library(agent_test_support STATIC world_harness.cc)
target_include_directories(agent_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(agent_test_support PUBLIC fleet_controller fleet_run_core fleet_scenario PkgConfig::EIGEN PRIVATE fleet_direct_observation)
fleet_warnings(agent_test_support)

fleet_add_test(agent_params_test SOURCES params_test.cc LIBS fleet_controller)
fleet_add_test(agent_hello_backoff_test SOURCES hello_backoff_test.cc LIBS fleet_agent_process)
fleet_add_test(agent_thresholds_test SOURCES thresholds_test.cc LIBS agent_test_support)
fleet_add_test(agent_rule_table_test SOURCES rule_table_test.cc LIBS fleet_controller)
fleet_add_test(agent_thesis_controller_test SOURCES thesis_controller_test.cc
               LIBS agent_test_support)
fleet_add_test(agent_fleet_controller_test SOURCES fleet_controller_test.cc
               LIBS agent_test_support)
fleet_add_test(agent_navigation_test SOURCES navigation_test.cc LIBS agent_test_support)
fleet_add_test(agent_goal_geometry_test SOURCES goal_geometry_test.cc LIBS agent_test_support)
fleet_add_test(agent_moving_test SOURCES moving_test.cc LIBS agent_test_support)
fleet_add_test(agent_orca_test SOURCES orca_test.cc LIBS agent_test_support)
fleet_add_test(agent_speed_profile_test SOURCES speed_profile_test.cc LIBS fleet_controller)
fleet_add_test(agent_bug2_test SOURCES bug2_test.cc LIBS agent_test_support)
fleet_add_test(agent_dwa_test SOURCES dwa_test.cc LIBS agent_test_support)
fleet_add_test(agent_way_test SOURCES way_test.cc LIBS agent_test_support)
fleet_add_test(agent_knot_test SOURCES knot_test.cc LIBS agent_test_support)
fleet_add_test(agent_robot_agent_test SOURCES robot_agent_test.cc LIBS fleet_robot_agent)
