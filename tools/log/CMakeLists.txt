# Reading LCM event logs (lcm-logger files) through LCM's own C reader.
add_library(fleet_logreader STATIC log_reader.cc)
fleet_part_include(fleet_logreader tools)
target_link_libraries(fleet_logreader PUBLIC PkgConfig::LCM PRIVATE fleet_protocol_types)
fleet_warnings(fleet_logreader)
