# The wire contract: lane layout, the enum conversions and message signing of protocol/.
fleet_add_test(protocol_test SOURCES lanes_test.cc wire_codes_test.cc message_auth_test.cc udpm_wire_test.cc
               udpm_socket_test.cc LIBS fleet_protocol)
# The world's enums as the protocol's (sim/world/protocol_kinds.h).
fleet_add_test(protocol_sim_kinds_test SOURCES protocol_kinds_test.cc LIBS fleet_world)
