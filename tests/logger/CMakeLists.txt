# The logger's pure part: the order it writes what it reads from several sockets.
fleet_add_test(logger_test SOURCES arrival_order_test.cc LIBS fleet_arrival_order)
