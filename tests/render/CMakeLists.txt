# Tests of the log reader (log_*) and of fleet-render (render_*).
add_library(fleet_render_testlog STATIC test_log.cc)
target_include_directories(fleet_render_testlog PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fleet_render_testlog PUBLIC fleet_lcmtypes PkgConfig::LCM)
fleet_warnings(fleet_render_testlog)

fleet_add_test(log_reader_test SOURCES log_reader_test.cc
               LIBS fleet_logreader fleet_render_testlog fleet_lcmtypes)

set(render_libs fleet_render fleet_render_testlog fleet_lcmtypes)
fleet_add_test(render_camera_test SOURCES render_camera_test.cc LIBS ${render_libs})
fleet_add_test(render_frames_test SOURCES render_frames_test.cc LIBS ${render_libs})
fleet_add_test(render_raster_test SOURCES render_raster_test.cc LIBS ${render_libs})
fleet_add_test(render_encoder_test SOURCES render_encoder_test.cc LIBS ${render_libs})
fleet_add_test(render_options_test SOURCES render_options_test.cc LIBS ${render_libs})
fleet_add_test(render_tool_test SOURCES render_tool_test.cc
               LIBS ${render_libs} nlohmann_json::nlohmann_json)
target_compile_definitions(render_tool_test PRIVATE FLEET_RENDER_EXE="$<TARGET_FILE:fleet-render>")
add_dependencies(render_tool_test fleet-render)
