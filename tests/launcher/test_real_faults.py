"""`tools/fleet run` with the real fleet-sim, fleet-agent and fleet-logger when the outputs or the
file descriptors run out: a full disk stops the run at once, names the cause and keeps the summary;
an unwritable --out and a binding RLIMIT_NOFILE are refused in one line before anything starts;
the lane cap is the same in the launcher, the world and the logger. Mounting a small tmpfs needs
root (tests run as root in CI): those cases are skipped with the reason otherwise. Exits 77
(skipped for ctest) while the executables are not built."""

import json
import os
import resource
import shutil
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

from launcher_support import FLEET, ROOT, processes_mentioning
from fleetlib import fd_limit

BUILD = Path(os.environ.get("FLEET_TEST_BUILD_DIR") or ROOT / "build")
SIM = BUILD / "sim" / "fleet-sim"
LOGGER = BUILD / "tools" / "logger" / "fleet-logger"
NEEDED = [SIM, BUILD / "agent" / "fleet-agent", LOGGER,
          BUILD / "tools" / "logcheck" / "fleet-logcheck"]
FULL_RUN_TICKS = 3600  # thesis_arena_fleet --max-time 60 at 60 Hz


def missing_prerequisites():
    return [str(p) for p in NEEDED if not p.exists()]


def url_for(offset):
    return f"udpm://239.255.76.67:{10000 + (os.getpid() * 7 + offset) % 18000}?ttl=0"


class RealFaults(unittest.TestCase):

    def setUp(self):
        self.tmp = Path(tempfile.mkdtemp(prefix="fleet-launcher-faults-"))
        self.mounts = []
        self.env = dict(os.environ, FLEET_BUILD_DIR=str(BUILD), TMPDIR=str(self.tmp))

    def tearDown(self):
        for mount in reversed(self.mounts):
            subprocess.run(["umount", str(mount)], check=False)
        shutil.rmtree(self.tmp, ignore_errors=True)

    def mount_tmpfs(self, name, options):
        """A tmpfs at tmp/name, or skips the test saying why it cannot be made."""
        if os.geteuid() != 0:
            self.skipTest("mounting a tmpfs needs root")
        point = self.tmp / name
        point.mkdir()
        result = subprocess.run(["mount", "-t", "tmpfs", "-o", options, "tmpfs", str(point)],
                                stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                                check=False)
        if result.returncode != 0:
            self.skipTest(f"cannot mount a tmpfs here: {result.stdout.strip()}")
        self.mounts.append(point)
        return point

    def fleet(self, *args, nofile=None, timeout=300):
        """The launcher; nofile=(soft, hard) sets its RLIMIT_NOFILE first."""
        preexec = (lambda: resource.setrlimit(resource.RLIMIT_NOFILE, nofile)) if nofile else None
        return subprocess.run([sys.executable, str(FLEET), *args], env=self.env,
                              stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, text=True, timeout=timeout, check=False,
                              preexec_fn=preexec)

    def assert_nothing_left(self, url):
        self.assertEqual(processes_mentioning(url), [], f"a process on {url} outlived the run")

    def assert_refused_before_start(self, result, out, words):
        text = result.stdout + result.stderr
        self.assertEqual(result.returncode, 2, text)
        lines = [line for line in text.splitlines() if line.strip()]
        self.assertEqual(len(lines), 1, text)
        self.assertIn(words, lines[0])
        self.assertFalse((out / "logs" / "logger.ready").exists(), "the logger was started")

    # A full disk ------------------------------------------------------------------------------

    def test_a_full_disk_stops_the_run_names_the_cause_and_keeps_the_summary(self):
        disk = self.mount_tmpfs("disk", "size=3m")
        out = disk / "out"
        url = url_for(1)
        result = self.fleet("run", "thesis_arena_fleet", "--agents", "8", "--max-time", "60",
                            "--out", str(out), "--lcm-url", url, "--run-id", "d15cf0110000")
        text = result.stdout + result.stderr
        self.assertEqual(result.returncode, 1, text)
        self.assertIn(f"logger died early (exit 1): fleet-logger: {out}/run.lcmlog: "
                      "No space left on device", text)
        self.assertIn(f"fleet-sim: cannot write the summary: {out}/summary.json.tmp: "
                      "No space left on device", text)
        fallback = self.tmp / "fleet-summary-d15cf0110000.json"
        self.assertIn(f"cannot write {out}/summary.json: No space left on device; "
                      f"the summary is in {fallback}", text)
        summary = json.loads(fallback.read_text())
        self.assertEqual(summary["outcome"], "aborted")
        self.assertEqual(len(summary["robots"]), 8)
        self.assertLess(summary["ticks"], FULL_RUN_TICKS / 2,
                        "the run went on after the logger died")
        self.assertIn("log_check", summary)
        self.assertIn("outcome aborted", result.stdout, "the result table is printed")
        self.assertFalse((out / "summary.json.tmp").exists(), "an empty temporary summary is left")
        self.assert_nothing_left(url)

    # An unwritable --out ----------------------------------------------------------------------

    def test_an_out_on_a_read_only_file_system_is_refused_before_anything_starts(self):
        read_only = self.mount_tmpfs("ro", "ro,size=1m")
        result = self.fleet("run", "empty", "--out", str(read_only / "out"))
        self.assert_refused_before_start(result, read_only / "out", "Read-only file system")

    def test_an_existing_read_only_out_is_refused_before_anything_starts(self):
        point = self.mount_tmpfs("was_rw", "size=1m")
        (point / "logs").mkdir()
        subprocess.run(["mount", "-o", "remount,ro", str(point)], check=True)
        result = self.fleet("run", "empty", "--out", str(point))
        self.assert_refused_before_start(
            result, point, f"output directory {point} is not writable: Read-only file system")

    def test_an_out_under_a_regular_file_is_refused_before_anything_starts(self):
        (self.tmp / "plain").write_text("a file, not a directory")
        out = self.tmp / "plain" / "out"
        result = self.fleet("run", "empty", "--out", str(out))
        self.assert_refused_before_start(result, out, "Not a directory")

    # File descriptors -------------------------------------------------------------------------

    def test_a_binding_open_file_limit_is_one_line_before_anything_starts(self):
        out = self.tmp / "out"
        result = self.fleet("run", "circle_8", "--out", str(out), nofile=(76, 76))
        self.assert_refused_before_start(result, out, "open-file limit (RLIMIT_NOFILE) is 76")
        self.assertIn("need 84 descriptors with 8 lane(s)", result.stderr + result.stdout)
        self.assertFalse(out.exists(), "nothing is created before the check")

    def test_a_low_soft_limit_is_raised_to_the_hard_one(self):
        hard = resource.getrlimit(resource.RLIMIT_NOFILE)[1]
        if hard != resource.RLIM_INFINITY and hard < 1024:
            self.skipTest(f"the hard RLIMIT_NOFILE here is {hard}")
        url = url_for(2)
        result = self.fleet("run", "circle_8", "--out", str(self.tmp / "out"), "--max-time", "1",
                            "--lcm-url", url, nofile=(60, hard))
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
        self.assert_nothing_left(url)

    def test_the_lane_cap_is_the_same_in_the_launcher_the_world_and_the_logger(self):
        scenario = ROOT / "scenarios" / "empty.yaml"
        cap = str(fd_limit.MAX_LANES)
        above = str(fd_limit.MAX_LANES + 1)
        def run(*argv):
            return subprocess.run([str(a) for a in argv], stdin=subprocess.DEVNULL,
                                  stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                                  timeout=60, check=False)
        self.assertEqual(run(SIM, "--scenario", scenario, "--lanes", cap, "--check").returncode, 0)
        refused = run(SIM, "--scenario", scenario, "--lanes", above, "--check")
        self.assertEqual(refused.returncode, 2, refused.stderr)
        self.assertIn("--lanes", refused.stderr)
        logger = run(LOGGER, "--lcm-url", url_for(3), "--lanes", above, self.tmp / "x.lcmlog")
        self.assertEqual(logger.returncode, 2, logger.stderr)
        self.assertIn("--lanes", logger.stderr)


if __name__ == "__main__":
    missing = missing_prerequisites()
    if missing:
        print("skipped: not built yet: " + ", ".join(missing))
        sys.exit(77)
    unittest.main()
