"""`tools/fleet bench [--quick]`: the benchmarks (not written yet)."""

from .errors import EXIT_USAGE, FleetError


def bench_command(_paths, argv):
    if argv and argv[0] in ("-h", "--help"):
        print("usage: tools/fleet bench [--quick] [--out DIR]\n\nNot yet implemented.")
        return 0
    raise FleetError("bench: not yet implemented", EXIT_USAGE)
