"""`tools/fleet render`: execs build/tools/render/fleet-render with the same arguments."""

import os
import sys

from .errors import EXIT_USAGE, FleetError

USAGE = """usage: tools/fleet render LOG [--out FILE.mp4] [--paths FILE.png] [--fps F] [--size WxH]
                          [--view chase|top|orbit] [...]

Replays an LCM log (e.g. runs/demo/run.lcmlog) offscreen into an H.264 video and/or a top-view
picture of every robot's path. A thin wrapper: every argument goes to
build/tools/render/fleet-render unchanged (no setup, no build); its own --help lists every flag."""


def render_command(paths, argv):
    exe = paths.render_exe
    wants_help = any(a in ("-h", "--help") for a in argv)
    if wants_help:
        print(USAGE)
        if not os.access(exe, os.X_OK):
            return 0
        print(f"\n{exe.name} --help:", flush=True)
    if not argv:
        print(USAGE, file=sys.stderr)
        raise FleetError("render: missing LOG", EXIT_USAGE)
    program = paths.require(exe)
    sys.stdout.flush()
    os.execv(program, [program, *argv])
    return 0  # not reached
