"""File descriptors: how many a run's busiest process holds, the lane count that keeps it under
LCM's select() ceiling, and RLIMIT_NOFILE raised (or refused in one line) before anything starts.

LCM 1.3.1's udpm provider waits in select() (its receive thread, lcm_handle_timeout), which cannot
watch a descriptor >= FD_SETSIZE: glibc aborts "bit out of range 0 - FD_SETSIZE". The world and the
logger hold one LCM instance per lane, so lanes are capped and, above the cap, robots share lanes.
The numbers are protocol/lanes.h's (kFdsPerUdpmInstance, kFdsReserved, kMaxLanes); fleet-sim and
fleet-logger refuse more lanes than MAX_LANES (tests/launcher/test_real_run.py checks they agree).
"""

import resource

from .errors import EXIT_USAGE, FleetError

FD_SETSIZE = 1024
FDS_PER_UDPM_INSTANCE = 6  # notify pipe (2), send socket, receive socket, receive thread's pipe (2)
FDS_RESERVED = 64  # stdio, the log, the ready file, what libraries open
MAX_LANES = 128  # (128 + 2) * 6 + 64 = 844 descriptors in the world and the logger
AUTO_LANES_ABOVE = 4  # robots: with more, robots get lanes of their own


def busiest_process_fds(lanes):
    """Descriptors the world or the logger holds with `lanes` robot lanes (0: one URL)."""
    return FDS_RESERVED + FDS_PER_UDPM_INSTANCE * (lanes + 2 if lanes > 0 else 1)


def most_lanes_within(fds):
    """The most robot lanes whose busiest process holds at most `fds` descriptors (0 if none)."""
    return max(0, min(MAX_LANES, (fds - FDS_RESERVED) // FDS_PER_UDPM_INSTANCE - 2))


def auto_lanes(robots):
    """--lanes auto: none up to AUTO_LANES_ABOVE robots, one per robot up to MAX_LANES robots, then
    the fewest robots per lane, spread evenly (200 robots: 100 lanes of 2)."""
    if robots <= AUTO_LANES_ABOVE:
        return 0
    per_lane = -(-robots // MAX_LANES)
    return -(-robots // per_lane)


def lanes_for(lanes, robots):
    """--lanes K or auto as a lane count; K above MAX_LANES is refused (exit 2)."""
    if lanes == "auto":
        return auto_lanes(robots)
    lanes = int(lanes)
    if lanes > MAX_LANES:
        raise FleetError(f"--lanes {lanes}: at most {MAX_LANES} (the world and the logger hold one "
                         f"LCM instance per lane and LCM's select() stops at descriptor "
                         f"{FD_SETSIZE - 1}); robots share lanes, --lanes auto picks a count",
                         EXIT_USAGE)
    return lanes


def ensure_fd_limit(needed, lanes, rlimit=resource):
    """Raises the soft RLIMIT_NOFILE to the hard limit (children inherit it); when even that is
    below `needed`, raises FleetError with one line (exit 2). Returns the soft limit now."""
    soft, hard = rlimit.getrlimit(rlimit.RLIMIT_NOFILE)
    if soft != rlimit.RLIM_INFINITY and (hard == rlimit.RLIM_INFINITY or soft < hard):
        try:
            rlimit.setrlimit(rlimit.RLIMIT_NOFILE, (hard, hard))
            soft = hard
        except (ValueError, OSError):
            pass
    if soft != rlimit.RLIM_INFINITY and soft < needed:
        fitting = [k for k in (most_lanes_within(soft), 0) if busiest_process_fds(k) <= soft]
        hint = f" or use --lanes {fitting[0]}" if fitting and fitting[0] < lanes else ""
        raise FleetError(f"the open-file limit (RLIMIT_NOFILE) is {soft} (hard {hard}) but the "
                         f"world and the logger need {needed} descriptors with {lanes} lane(s): "
                         f"raise it (ulimit -n {needed}){hint}", EXIT_USAGE)
    return soft
