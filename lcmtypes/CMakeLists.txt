# Message types: lcm-gen runs on every .lcm file listed here (listed, not
# globbed, so a new file is seen) and writes C++ and Python into the build tree.
set(FLEET_LCM_TYPES
  body_t
  commands_batch_t
  fleet_event_t
  hello_t
  neighbour_t
  ray_reading_t
  robot_command_t
  robot_physics_t
  robot_sensors_t
  robot_state_t
  run_control_t
  scene_t
  sensors_batch_t
  world_state_t
)

set(cpp_dir ${CMAKE_CURRENT_BINARY_DIR}/cpp)
set(py_dir ${CMAKE_CURRENT_BINARY_DIR}/python)
set(lcm_files)
set(cpp_headers)
set(py_modules ${py_dir}/fleet/__init__.py)
foreach(type IN LISTS FLEET_LCM_TYPES)
  list(APPEND lcm_files ${CMAKE_CURRENT_SOURCE_DIR}/${type}.lcm)
  list(APPEND cpp_headers ${cpp_dir}/fleet/${type}.hpp)
  list(APPEND py_modules ${py_dir}/fleet/${type}.py)
endforeach()

add_custom_command(
  OUTPUT ${cpp_headers} ${py_modules}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${cpp_dir} ${py_dir}
  COMMAND ${LCM_GEN} --cpp --cpp-hpath ${cpp_dir} --python --ppath ${py_dir} ${lcm_files}
  DEPENDS ${lcm_files}
  COMMENT "lcm-gen: fleet message types"
  VERBATIM)
add_custom_target(fleet_lcmtypes_gen DEPENDS ${cpp_headers} ${py_modules})

add_library(fleet_lcmtypes INTERFACE)
add_dependencies(fleet_lcmtypes fleet_lcmtypes_gen)
# SYSTEM: lcm-gen output is not ours to keep -Wpedantic clean.
target_include_directories(fleet_lcmtypes SYSTEM INTERFACE ${cpp_dir})
target_link_libraries(fleet_lcmtypes INTERFACE PkgConfig::LCM)
set(FLEET_LCMTYPES_PYTHON_DIR ${py_dir} CACHE INTERNAL "generated Python message types")

# Java types for lcm-spy and lcm-logplayer-gui (tools/fleet spy), when a JDK and LCM's jar (Debian:
# liblcm-java, installed by `tools/fleet setup --java`) are there: lcm-gen --java into the build
# tree, compiled into fleet_types.jar. spy_classpath.txt lists what lcm-spy needs, one jar a line.
find_package(Java 1.8 COMPONENTS Development QUIET)
if(Java_FOUND)
  include(UseJava)
  find_jar(LCM_JAR lcm)
  find_jar(JCHART2D_JAR jchart2d)  # lcm-spy's charts
endif()
if(Java_FOUND AND LCM_JAR)
  set(java_dir ${CMAKE_CURRENT_BINARY_DIR}/java)
  set(java_sources)
  foreach(type IN LISTS FLEET_LCM_TYPES)
    list(APPEND java_sources ${java_dir}/fleet/${type}.java)
  endforeach()
  add_custom_command(
    OUTPUT ${java_sources}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${java_dir}
    COMMAND ${LCM_GEN} --java --jpath ${java_dir} ${lcm_files}
    DEPENDS ${lcm_files}
    COMMENT "lcm-gen: fleet message types (Java)"
    VERBATIM)
  add_jar(fleet_types_jar
    SOURCES ${java_sources}
    INCLUDE_JARS ${LCM_JAR}
    OUTPUT_NAME fleet_types
    OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
  set(spy_jars ${LCM_JAR} ${CMAKE_CURRENT_BINARY_DIR}/fleet_types.jar)
  if(JCHART2D_JAR)
    list(APPEND spy_jars ${JCHART2D_JAR})
  endif()
  list(JOIN spy_jars "\n" spy_lines)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/spy_classpath.txt "${spy_lines}\n")
  message(STATUS "Java message types: build/lcmtypes/fleet_types.jar (lcm.jar: ${LCM_JAR})")
else()
  file(REMOVE ${CMAKE_CURRENT_BINARY_DIR}/spy_classpath.txt)
  message(STATUS "Java message types: skipped (no JDK or no lcm.jar; tools/fleet setup --java)")
endif()
