"""The launcher's guards for big fleets and bad outputs, as pure parts: the lane count of
--lanes auto, the file descriptors it costs, RLIMIT_NOFILE raised or refused, an output directory
checked writable, a summary stored in a fallback file, a child's output read when its log file
cannot be written."""

import json
import os
import resource
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

import launcher_support  # noqa: F401 (puts tools/ on sys.path)
from fleetlib import fd_limit, run_outputs
from fleetlib.child_output import ChildOutput, OutputPump
from fleetlib.errors import EXIT_USAGE, FleetError
from fleetlib.procs import Supervisor


class AutoLanes(unittest.TestCase):

    def test_few_robots_share_the_one_url(self):
        for robots in range(1, fd_limit.AUTO_LANES_ABOVE + 1):
            self.assertEqual(fd_limit.auto_lanes(robots), 0)

    def test_up_to_the_cap_every_robot_has_a_lane(self):
        for robots in (5, 50, 100, 200, 1000, fd_limit.MAX_LANES):
            self.assertEqual(fd_limit.auto_lanes(robots), robots)

    def test_above_the_cap_robots_share_lanes_evenly(self):
        self.assertEqual(fd_limit.auto_lanes(2000), 1000)  # 2 robots a lane
        self.assertEqual(fd_limit.auto_lanes(1025), 513)  # 512 lanes of 2, one of 1

    def test_for_any_fleet_no_lane_carries_more_than_its_share(self):
        for robots in list(range(1, 3000)) + [10_000, 100_000]:
            lanes = fd_limit.auto_lanes(robots)
            self.assertLessEqual(lanes, fd_limit.MAX_LANES, robots)
            if lanes:  # robot id mod lanes
                per_lane = -(-robots // lanes)
                self.assertLessEqual(per_lane, -(-robots // fd_limit.MAX_LANES) + 1, robots)

    def test_the_world_of_a_thousand_robots_holds_two_descriptors_a_lane(self):
        self.assertEqual(fd_limit.busiest_process_fds(fd_limit.auto_lanes(1000)), 64 + 2 * 1002)

    def test_an_explicit_count_above_the_cap_is_refused(self):
        self.assertEqual(fd_limit.lanes_for(fd_limit.MAX_LANES, 500), fd_limit.MAX_LANES)
        with self.assertRaises(FleetError) as caught:
            fd_limit.lanes_for(fd_limit.MAX_LANES + 1, 500)
        self.assertEqual(caught.exception.code, EXIT_USAGE)
        self.assertIn(f"at most {fd_limit.MAX_LANES}", str(caught.exception))


class AutoLanesWithLcmsProvider(unittest.TestCase):
    """FLEET_LCM_PROVIDER=lcm: LCM's select() caps the lanes at 128."""

    def setUp(self):
        os.environ["FLEET_LCM_PROVIDER"] = "lcm"

    def tearDown(self):
        del os.environ["FLEET_LCM_PROVIDER"]

    def test_above_the_cap_robots_share_lanes_evenly(self):
        self.assertEqual(fd_limit.auto_lanes(128), 128)
        self.assertEqual(fd_limit.auto_lanes(200), 100)  # 2 robots a lane
        self.assertEqual(fd_limit.auto_lanes(1000), 125)  # 8 robots a lane
        self.assertEqual(fd_limit.auto_lanes(129), 65)  # 64 lanes of 2, one of 1

    def test_for_any_fleet_the_busiest_process_stays_under_select_s_ceiling(self):
        for robots in list(range(1, 3000)) + [10_000, 100_000]:
            lanes = fd_limit.auto_lanes(robots)
            self.assertLessEqual(lanes, fd_limit.MAX_LANES_LCM_PROVIDER, robots)
            self.assertLess(fd_limit.busiest_process_fds(lanes), fd_limit.FD_SETSIZE, robots)

    def test_an_explicit_count_above_the_cap_is_refused_naming_select(self):
        with self.assertRaises(FleetError) as caught:
            fd_limit.lanes_for(129, 500)
        self.assertIn("at most 128", str(caught.exception))
        self.assertIn("select()", str(caught.exception))


class FakeRlimit:
    """resource's getrlimit/setrlimit over one (soft, hard) pair."""
    RLIMIT_NOFILE = resource.RLIMIT_NOFILE
    RLIM_INFINITY = resource.RLIM_INFINITY

    def __init__(self, soft, hard, settable=True):
        self.limits = (soft, hard)
        self.settable = settable

    def getrlimit(self, _which):
        return self.limits

    def setrlimit(self, _which, limits):
        if not self.settable:
            raise ValueError("not allowed")
        self.limits = limits


class FdLimit(unittest.TestCase):

    def test_the_soft_limit_is_raised_to_the_hard_one(self):
        rlimit = FakeRlimit(1024, 65536)
        self.assertEqual(fd_limit.ensure_fd_limit(844, 128, rlimit), 65536)
        self.assertEqual(rlimit.limits, (65536, 65536))

    def test_a_hard_limit_below_the_need_is_one_line_and_exit_2(self):
        rlimit = FakeRlimit(76, 76)
        with self.assertRaises(FleetError) as caught:
            fd_limit.ensure_fd_limit(fd_limit.busiest_process_fds(8), 8, rlimit)
        message = str(caught.exception)
        self.assertEqual(caught.exception.code, EXIT_USAGE)
        self.assertNotIn("\n", message)
        self.assertIn("RLIMIT_NOFILE) is 76 (hard 76)", message)
        self.assertIn("need 84 descriptors with 8 lane(s)", message)
        self.assertIn("--lanes 4", message)  # 64 + 2 * (4 + 2) = 76

    def test_no_lane_hint_when_not_even_one_url_fits(self):
        with self.assertRaises(FleetError) as caught:
            fd_limit.ensure_fd_limit(124, 8, FakeRlimit(40, 40))
        self.assertNotIn("--lanes", str(caught.exception))

    def test_an_unlimited_limit_binds_nothing(self):
        inf = resource.RLIM_INFINITY
        self.assertEqual(fd_limit.ensure_fd_limit(10**6, 128, FakeRlimit(inf, inf)), inf)


class Outputs(unittest.TestCase):

    def setUp(self):
        self.tmp = Path(tempfile.mkdtemp(prefix="fleet-outputs-test-"))

    def tearDown(self):
        subprocess.run(["rm", "-rf", str(self.tmp)], check=False)

    def test_a_directory_under_a_regular_file_is_not_writable(self):
        (self.tmp / "file").write_text("x")
        with self.assertRaises(FleetError) as caught:
            run_outputs.check_writable(self.tmp / "file")
        self.assertEqual(caught.exception.code, EXIT_USAGE)
        self.assertIn("is not writable: Not a directory", str(caught.exception))

    def test_a_writable_directory_keeps_no_probe(self):
        run_outputs.check_writable(self.tmp)
        self.assertEqual(list(self.tmp.iterdir()), [])

    def test_the_summary_goes_to_its_path_when_it_can(self):
        path = self.tmp / "summary.json"
        where, note = run_outputs.store_summary({"outcome": "timeout"}, path, self.tmp / "fb.json")
        self.assertEqual((where, note), (path, None))
        self.assertEqual(json.loads(path.read_text()), {"outcome": "timeout"})
        self.assertFalse((self.tmp / "summary.json.tmp").exists())

    def test_else_to_the_fallback_which_is_named(self):
        (self.tmp / "file").write_text("x")
        path = self.tmp / "file" / "summary.json"
        fallback = self.tmp / "fleet-summary-abc.json"
        where, note = run_outputs.store_summary({"outcome": "aborted"}, path, fallback)
        self.assertEqual(where, fallback)
        self.assertEqual(json.loads(fallback.read_text()), {"outcome": "aborted"})
        self.assertIn(f"cannot write {path}: Not a directory", note)
        self.assertIn(f"the summary is in {fallback}", note)

    def test_the_fallback_is_in_tmpdir_and_named_by_the_run_id(self):
        self.assertEqual(run_outputs.fallback_summary_path("0123abcd").name,
                         "fleet-summary-0123abcd.json")
        self.assertEqual(run_outputs.fallback_summary_path("x").parent,
                         Path(tempfile.gettempdir()))


class ChildOutputOnAFullDisk(unittest.TestCase):

    @unittest.skipUnless(os.path.exists("/dev/full"), "needs /dev/full")
    def test_lines_still_arrive_when_the_log_cannot_be_written(self):
        sup = Supervisor()
        child = sup.start("talker", [sys.executable, "-c",
                                     "import sys; print('one'); print('two', file=sys.stderr)"],
                          stdout_pipe=True)
        output = ChildOutput(child, Path("/dev/full"))
        pump = OutputPump()
        pump.add(output)
        pump.drain(10.0)
        sup.wait([child], 10.0)
        self.assertEqual(list(output.recent), ["one", "two"])
        self.assertIsNotNone(output.log_error)
        self.assertEqual(output.log_error.strerror, os.strerror(28))  # ENOSPC


if __name__ == "__main__":
    unittest.main()
