"""`tools/fleet run --fault` with the real fleet-sim and fleet-agent of the build tree
(FLEET_TEST_BUILD_DIR, set by ctest; else build/): a bad spec or bad ticks are one line and exit
2 with nothing started; a killed agent is restarted by the launcher and rejoins. Exits 77
(skipped for ctest) while those executables are missing."""

import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

from launcher_support import FLEET, ROOT, processes_mentioning

BUILD = Path(os.environ.get("FLEET_TEST_BUILD_DIR") or ROOT / "build")
NEEDED = [BUILD / "sim" / "fleet-sim", BUILD / "agent" / "fleet-agent"]
TWO_LANES = ROOT / "tests" / "integration" / "scenarios" / "two_lanes.yaml"


class InjectedFaults(unittest.TestCase):

    def setUp(self):
        self.tmp = Path(tempfile.mkdtemp(prefix="fleet-launcher-faults-"))
        self.out = self.tmp / "out"
        self.env = dict(os.environ, FLEET_BUILD_DIR=str(BUILD))

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def fleet(self, *args, timeout=300):
        return subprocess.run([sys.executable, str(FLEET), *args], env=self.env,
                              stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, text=True, timeout=timeout, check=False)

    def test_bad_specs_and_ticks_are_one_line_and_exit_2_with_nothing_started(self):
        cases = {
            "drop:FLEET_WORLD:5%": "only FLEET_SENSORS_<id> and FLEET_COMMAND_<id>",
            "drop:FLEET_COMMAND_1:5": "a percentage like 5%",
            "drop:FLEET_COMMAND_1:101%": "in (0, 100]",
            "drop:FLEET_COMMAND_9:5%": "no channel of this run matches FLEET_COMMAND_9",
            "delay:FLEET_SENSORS_0:-1:5%": "whole number of ticks",
            "teleport:0:5": "unknown kind 'teleport'",
            "kill:0:abc": "A must be a tick number",
            "kill:2:10": "no robot 2 in this run",
            "freeze:0:50-40": "B must come after A",
            "kill:1:40:restart=44": "the restart tick must be at least 48",
        }
        for spec, says in cases.items():
            with self.subTest(spec=spec):
                result = self.fleet("run", str(TWO_LANES), "--fault", spec, "--out", str(self.out))
                self.assertEqual(result.returncode, 2, result.stdout + result.stderr)
                lines = [line for line in result.stderr.splitlines() if line.strip()]
                self.assertEqual(len(lines), 1, result.stderr)
                self.assertIn(f"fault '{spec}'", lines[0])
                self.assertIn(says, lines[0])
                self.assertFalse((self.out / "run.lcmlog").exists())

    def test_freeze_and_kill_need_agent_processes(self):
        result = self.fleet("run", str(TWO_LANES), "--inproc", "--fault", "freeze:0:5-9",
                            "--out", str(self.out))
        self.assertEqual(result.returncode, 2, result.stdout + result.stderr)
        self.assertIn("--inproc has no agent processes", result.stderr)

    def test_a_killed_agent_is_restarted_by_the_launcher_and_rejoins(self):
        url = f"udpm://239.255.76.67:{10000 + (os.getpid() + 11) % 18000}?ttl=0"
        result = self.fleet("run", str(TWO_LANES), "--out", str(self.out), "--lcm-url", url,
                            "--fault", "kill:1:40:restart=60", "--fault",
                            "drop:FLEET_COMMAND_*:5%")
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
        summary = json.loads((self.out / "summary.json").read_text())
        self.assertEqual(summary["outcome"], "all_reached", summary)
        self.assertEqual(summary["faults"]["kill"], 1)
        self.assertEqual(summary["faults"]["restart"], 1)
        self.assertGreater(summary["faults"]["drop"], 0)
        self.assertEqual(summary["robots"][1]["status"], "reached")
        self.assertIn("restarted robot 1's agent at tick 60", result.stdout)
        self.assertIn("agent-1 killed by SIGKILL", result.stdout)
        self.assertTrue((self.out / "logs" / "agent-1-r1.log").is_file())
        self.assertEqual(processes_mentioning(url), [], "a process outlived the run")


if __name__ == "__main__":
    missing = [str(p) for p in NEEDED if not p.exists()]
    if missing:
        print("skipped: not built yet: " + ", ".join(missing))
        sys.exit(77)
    unittest.main()
