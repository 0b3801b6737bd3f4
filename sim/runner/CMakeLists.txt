# fleet-sim's process side: command checks, summary, and the LCM wiring.
add_library(fleet_runner STATIC command_check.cc run_summary.cc summary_file.cc world_process.cc)
fleet_part_include(fleet_runner sim)
target_link_libraries(fleet_runner PUBLIC fleet_world fleet_protocol fleet_common fleet_lcmtypes
                      PRIVATE nlohmann_json::nlohmann_json)
fleet_warnings(fleet_runner)
