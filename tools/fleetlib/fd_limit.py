"""File descriptors: how many a run's busiest process holds, the lane count that fits, and
RLIMIT_NOFILE raised (or refused in one line) before anything starts.

The world and the logger hold one URL per lane. A udpm URL is read without LCM's receive thread
(protocol/udpm_socket.h): two descriptors, polled, so up to MAX_LANES robots get a lane of their
own. With FLEET_LCM_PROVIDER=lcm every URL is LCM 1.3.1's own udpm provider, which waits in select()
(its receive thread, lcm_handle_timeout) and cannot watch a descriptor >= FD_SETSIZE (glibc aborts
"bit out of range 0 - FD_SETSIZE"): six descriptors a URL and at most MAX_LANES_LCM_PROVIDER lanes.
Above the cap robots share lanes. The numbers are protocol/lanes.h's (kFdsPerDirectUdpm,
kFdsPerUdpmInstance, kFdsReserved, kMaxLanes, kMaxLanesLcmProvider); fleet-sim and fleet-logger
refuse more lanes than the cap (tests/launcher/test_real_faults.py checks they agree).
"""

import os
import resource

from .errors import EXIT_USAGE, FleetError

FD_SETSIZE = 1024
FDS_PER_DIRECT_URL = 2  # receive socket, send socket
FDS_PER_UDPM_INSTANCE = 6  # LCM's: notify pipe (2), send socket, receive socket, receive thread's pipe (2)
FDS_RESERVED = 64  # stdio, the log, the ready file, what libraries open
MAX_LANES = 1024  # (1024 + 2) * 2 + 64 = 2116 descriptors in the world and the logger
MAX_LANES_LCM_PROVIDER = 128  # (128 + 2) * 6 + 64 = 844, under FD_SETSIZE
AUTO_LANES_ABOVE = 4  # robots: with more, robots get lanes of their own


def lcm_provider_forced(environ=os.environ):
    """Whether FLEET_LCM_PROVIDER=lcm hands every URL to LCM's own provider (protocol/bus.h)."""
    return environ.get("FLEET_LCM_PROVIDER") == "lcm"


def max_lanes():
    return MAX_LANES_LCM_PROVIDER if lcm_provider_forced() else MAX_LANES


def fds_per_url():
    return FDS_PER_UDPM_INSTANCE if lcm_provider_forced() else FDS_PER_DIRECT_URL


def busiest_process_fds(lanes):
    """Descriptors the world or the logger holds with `lanes` robot lanes (0: one URL)."""
    return FDS_RESERVED + fds_per_url() * (lanes + 2 if lanes > 0 else 1)


def most_lanes_within(fds):
    """The most robot lanes whose busiest process holds at most `fds` descriptors (0 if none)."""
    return max(0, min(max_lanes(), (fds - FDS_RESERVED) // fds_per_url() - 2))


def auto_lanes(robots):
    """--lanes auto: none up to AUTO_LANES_ABOVE robots, one per robot up to the cap, then the
    fewest robots per lane, spread evenly (2000 robots: 1000 lanes of 2)."""
    if robots <= AUTO_LANES_ABOVE:
        return 0
    per_lane = -(-robots // max_lanes())
    return -(-robots // per_lane)


def lanes_for(lanes, robots):
    """--lanes K or auto as a lane count; K above the cap is refused (exit 2)."""
    if lanes == "auto":
        return auto_lanes(robots)
    lanes = int(lanes)
    if lanes > max_lanes():
        why = (f"with FLEET_LCM_PROVIDER=lcm the world and the logger hold one LCM instance per lane and "
               f"LCM's select() stops at descriptor {FD_SETSIZE - 1}" if lcm_provider_forced()
               else "the world and the logger hold a socket pair per lane")
        raise FleetError(f"--lanes {lanes}: at most {max_lanes()} ({why}); robots share lanes, "
                         f"--lanes auto picks a count", EXIT_USAGE)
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
