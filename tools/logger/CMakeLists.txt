# fleet-logger: a lossless recorder into LCM's event log format.
# fleet_arrival_order: the order it writes what it reads from several sockets (pure).
add_library(fleet_arrival_order STATIC arrival_order.cc)
fleet_part_include(fleet_arrival_order tools)
fleet_warnings(fleet_arrival_order)

add_executable(fleet-logger main.cc)
target_link_libraries(fleet-logger PRIVATE fleet_arrival_order fleet_protocol fleet_common fleet_lcmtypes PkgConfig::LCM)
fleet_warnings(fleet-logger)
