"""`tools/fleet run` with the real fleet-sim and fleet-agent of the build tree
(FLEET_TEST_BUILD_DIR, set by ctest; else build/): a completed run, refused bad input, and
Ctrl-C leaving no process. Exits 77 (skipped for ctest) while those executables or the built-in
scenarios are missing."""

import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

from launcher_support import FLEET, ROOT, pid_alive, processes_mentioning

BUILD = Path(os.environ.get("FLEET_TEST_BUILD_DIR") or ROOT / "build")
NEEDED = [BUILD / "sim" / "fleet-sim", BUILD / "agent" / "fleet-agent",
          ROOT / "scenarios" / "empty.yaml", ROOT / "scenarios" / "circle_8.yaml"]


def missing_prerequisites():
    return [str(p) for p in NEEDED if not p.exists()]


class RealRun(unittest.TestCase):

    def setUp(self):
        self.tmp = Path(tempfile.mkdtemp(prefix="fleet-launcher-real-"))
        self.out = self.tmp / "out"
        self.env = dict(os.environ, FLEET_BUILD_DIR=str(BUILD))

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def fleet(self, *args, timeout=300):
        return subprocess.run([sys.executable, str(FLEET), *args], env=self.env,
                              stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, text=True, timeout=timeout, check=False)

    def assert_nothing_left(self, url):
        self.assertEqual(processes_mentioning(url), [], f"a process on {url} outlived the run")

    def test_empty_arena_run_completes_with_summary_and_log(self):
        url = f"udpm://239.255.76.67:{10000 + os.getpid() % 18000}?ttl=0"
        result = self.fleet("run", "empty", "--out", str(self.out), "--max-time", "60",
                            "--lcm-url", url)
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
        summary = json.loads((self.out / "summary.json").read_text())
        self.assertIn(summary["outcome"], ("all_reached", "timeout"))
        self.assertEqual(len(summary["robots"]), 1)
        self.assertGreater((self.out / "run.lcmlog").stat().st_size, 1000)
        self.assertIn("reached ", result.stdout)
        self.assert_nothing_left(url)

    def test_bad_scenario_is_refused_with_the_worlds_error(self):
        bad = self.tmp / "bad.yaml"
        bad.write_text("name: bad\nno_such_key: 1\n")
        result = self.fleet("run", str(bad), "--out", str(self.out))
        self.assertEqual(result.returncode, 2, result.stdout + result.stderr)
        self.assertIn("bad.yaml", result.stderr)
        self.assertFalse((self.out / "run.lcmlog").exists())

    def test_sigint_mid_run_leaves_no_process(self):
        url = f"udpm://239.255.76.67:{10000 + (os.getpid() + 7) % 18000}?ttl=0"
        launcher = subprocess.Popen(
            [sys.executable, str(FLEET), "run", "circle_8", "--out", str(self.out),
             "--lcm-url", url, "--mode", "realtime"],
            env=self.env, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
            stderr=subprocess.PIPE, text=True)
        sim_log = self.out / "logs" / "sim.log"
        try:
            # Handshake: the world prints status lines once it ticks.
            for line in launcher.stdout:
                if line.startswith("run: tick="):
                    break
            launcher.send_signal(signal.SIGINT)
            stdout, stderr = launcher.communicate(timeout=120)
        finally:
            if launcher.poll() is None:
                launcher.kill()
        self.assertEqual(launcher.returncode, 130, stdout + stderr + sim_log.read_text())
        self.assertTrue((self.out / "run.lcmlog").is_file())
        self.assert_nothing_left(url)
        self.assertFalse(pid_alive(launcher.pid))


if __name__ == "__main__":
    missing = missing_prerequisites()
    if missing:
        print("skipped: not built yet: " + ", ".join(missing))
        sys.exit(77)
    unittest.main()
