include(GoogleTest)

# fleet_add_test(<name> SOURCES ... LIBS ...): one GoogleTest executable, its
# cases registered with ctest.
function(fleet_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;PROPERTIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gmock GTest::gtest_main)
  # Tests are no layer (cmake/FleetLayering.cmake): they see the whole tree.
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    FLEET_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FLEET_BINARY_DIR="${PROJECT_BINARY_DIR}")
  fleet_warnings(${name})
  gtest_discover_tests(${name} TEST_PREFIX "${name}." WORKING_DIRECTORY ${PROJECT_BINARY_DIR} DISCOVERY_TIMEOUT 30
                       PROPERTIES ${ARG_PROPERTIES})
endfunction()

add_subdirectory(agent)
add_subdirectory(scenario)
add_subdirectory(world)
add_subdirectory(render)
add_subdirectory(integration)
add_subdirectory(launcher)
add_subdirectory(python_sdk)
add_subdirectory(layering)
add_subdirectory(protocol)
add_subdirectory(logger)
