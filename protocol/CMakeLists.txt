# The wire contract between the processes.
# fleet_protocol_types: plain values with no LCM (sensor layout, message enums),
# for the controllers and the world. fleet_protocol: channel names, lanes,
# opening LCM, and the conversions to and from the message constants.
# fleet_message_auth: signing and verifying messages (HMAC-SHA256, pure).
add_library(fleet_protocol_types INTERFACE)
fleet_part_include(fleet_protocol_types protocol)

add_library(fleet_message_auth STATIC message_auth.cc)
fleet_part_include(fleet_message_auth protocol)
target_link_libraries(fleet_message_auth PUBLIC fleet_protocol_types PRIVATE OpenSSL::Crypto)
fleet_warnings(fleet_message_auth)

add_library(fleet_protocol STATIC bus.cc lanes.cc lcm_connection.cc key_file.cc udpm_socket.cc udpm_wire.cc)
fleet_part_include(fleet_protocol protocol)
target_link_libraries(fleet_protocol PUBLIC fleet_protocol_types fleet_message_auth fleet_lcmtypes PkgConfig::LCM)
fleet_warnings(fleet_protocol)
