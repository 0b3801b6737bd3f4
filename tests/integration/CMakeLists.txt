# Integration tests: real processes, real LCM on private udpm ports, real logs.
add_library(fleet_test_harness STATIC process_harness.cc fleet_run.cc)
target_include_directories(fleet_test_harness PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(fleet_test_harness PUBLIC
  FLEET_SOURCE_DIR="${PROJECT_SOURCE_DIR}" FLEET_BINARY_DIR="${PROJECT_BINARY_DIR}")
target_link_libraries(fleet_test_harness PUBLIC nlohmann_json::nlohmann_json fleet_logreader fleet_lcmtypes)
fleet_warnings(fleet_test_harness)

add_executable(fleet-scripted-agent scripted_agent.cc)
target_link_libraries(fleet-scripted-agent PRIVATE fleet_agent_process)
fleet_warnings(fleet-scripted-agent)

# fleet_add_integration_test(<name> <source>): the executables under test are
# built first; each case is a ctest test of its own, labelled integration.
function(fleet_add_integration_test name source)
  fleet_add_test(${name} SOURCES ${source}
                 LIBS fleet_test_harness fleet_logreader fleet_lcmtypes fleet_protocol
                 PROPERTIES LABELS integration TIMEOUT 300)
  add_dependencies(${name} fleet-sim fleet-agent fleet-logger fleet-scripted-agent)
endfunction()

fleet_add_integration_test(integration_foundation_test foundation_test.cc)
fleet_add_integration_test(integration_world_test world_test.cc)
fleet_add_integration_test(integration_reliability_test reliability_test.cc)
fleet_add_integration_test(integration_faults_test faults_test.cc)
fleet_add_integration_test(integration_python_agent_test python_agent_test.cc)
fleet_add_integration_test(integration_netns_test netns_test.cc)
fleet_add_integration_test(integration_controller_test controller_test.cc)
fleet_add_integration_test(integration_orca_test orca_test.cc)
fleet_add_integration_test(integration_pedestrians_test pedestrians_test.cc)
add_dependencies(integration_pedestrians_test fleet-render)
fleet_add_integration_test(integration_inproc_test inproc_test.cc)
fleet_add_integration_test(integration_limits_test limits_test.cc)
fleet_add_integration_test(integration_large_arena_test large_arena_test.cc)
fleet_add_integration_test(integration_auth_test auth_test.cc)
target_link_libraries(integration_auth_test PRIVATE fleet_message_auth)
