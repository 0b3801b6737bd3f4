# Message types: lcm-gen runs on every .lcm file listed here (listed, not
# globbed, so a new file is seen) and writes C++ and Python into the build tree.
set(FLEET_LCM_TYPES
  body_t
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
