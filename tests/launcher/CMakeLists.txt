# Python tests of tools/fleet (standard library unittest) against fake fleet-sim / fleet-agent /
# fleet-render / fleet-logger / fleet-logcheck (fakes/); one ctest per module. The real-process test
# (test_real_run) uses this build tree's executables and skips while they are not built.
find_package(Python3 REQUIRED COMPONENTS Interpreter)

foreach(module test_cli test_units test_setup test_run test_stress test_real_run test_bench test_limits
               test_compare test_export test_spy test_real_faults test_resim test_hosts
               test_external_python test_injected_faults test_auth)
  add_test(NAME launcher_${module}
           COMMAND ${Python3_EXECUTABLE} ${module}.py -v
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(launcher_${module} PROPERTIES
    TIMEOUT 600
    LABELS launcher
    SKIP_RETURN_CODE 77
    ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;FLEET_TEST_BUILD_DIR=${PROJECT_BINARY_DIR}")
endforeach()
