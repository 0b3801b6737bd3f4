"""`tools/fleet run empty --external 0` (and a scene with a box in the way) with the documented
Python agent (agent/examples/python_agent.py, on the fleet_agent SDK, velocity commands) started
alongside from the command the launcher prints: the robot reaches its goal and nothing outlives
the run. Uses this build
tree's executables and build/pyenv (FLEET_TEST_BUILD_DIR, set by ctest; else build/); exits 77
(skipped for ctest) while fleet-sim or fleet-agent are not built."""

import json
import os
import shlex
import shutil
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

from launcher_support import FLEET, ROOT, processes_mentioning

BUILD = Path(os.environ.get("FLEET_TEST_BUILD_DIR") or ROOT / "build")
PYTHON = BUILD / "pyenv" / "bin" / "python"
EXAMPLE = ROOT / "agent" / "examples" / "python_agent.py"
NEEDED = [BUILD / "sim" / "fleet-sim", BUILD / "agent" / "fleet-agent"]


class ExternalPythonAgent(unittest.TestCase):

    def setUp(self):
        self.tmp = Path(tempfile.mkdtemp(prefix="fleet-external-python-"))
        self.out = self.tmp / "out"
        self.env = dict(os.environ, FLEET_BUILD_DIR=str(BUILD),
                        PYTHONPATH=str(BUILD / "lcmtypes" / "python"))

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def test_the_velocity_example_reaches_the_goal_through_external(self):
        self.reaches_the_goal("empty", port_salt=11)

    def test_the_velocity_example_drives_around_a_box_in_the_way(self):
        scene = ROOT / "tests" / "integration" / "scenarios" / "box_in_the_way.yaml"
        self.reaches_the_goal(str(scene), port_salt=13)

    def test_on_a_signed_run_the_example_takes_the_key_the_launcher_prints(self):
        key = self.tmp / "fleet.key"
        keygen = subprocess.run([sys.executable, str(FLEET), "keygen", str(key)], env=self.env,
                                stdin=subprocess.DEVNULL, capture_output=True, text=True, check=False)
        self.assertEqual(keygen.returncode, 0, keygen.stderr)
        summary = self.reaches_the_goal("empty", port_salt=17, extra=["--auth-key", str(key)])
        self.assertEqual(summary["rejected_messages"]["bad_signature"], 0, "every command signed")

    def reaches_the_goal(self, scenario, port_salt, extra=()):
        self.assertTrue(PYTHON.exists(), f"{PYTHON} is missing: tools/fleet setup creates it")
        url = f"udpm://239.255.76.67:{10000 + (os.getpid() + port_salt) % 18000}?ttl=0"
        launcher = subprocess.Popen(
            [sys.executable, str(FLEET), "run", scenario, "--external", "0", "--out", str(self.out),
             "--lcm-url", url, *extra], env=self.env, stdin=subprocess.DEVNULL,
            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        agent = None
        try:
            printed = []
            for line in launcher.stdout:  # handshake: the launcher names the external agent's flags
                printed.append(line)
                if "robot 0 is external" in line:
                    break
            self.assertIn("start its agent with:", printed[-1] if printed else "", "".join(printed))
            command = shlex.split(printed[-1].split("start its agent with:", 1)[1])
            flags = command[1:]  # fleet-agent's flags, which the example takes too
            self.assertEqual(flags[:2], ["--id", "0"], printed[-1])
            agent = subprocess.Popen(
                [str(PYTHON), str(EXAMPLE), *flags], env=self.env, stdin=subprocess.DEVNULL,
                stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
            stdout, stderr = launcher.communicate(timeout=300)
            agent_out, _ = agent.communicate(timeout=30)
        finally:
            for process in (launcher, agent):
                if process is not None and process.poll() is None:
                    process.kill()
                    process.wait()
        self.assertEqual(launcher.returncode, 0, stdout + stderr)
        self.assertEqual(agent.returncode, 0, agent_out)
        self.assertIn("joined run", agent_out)
        summary = json.loads((self.out / "summary.json").read_text())
        self.assertEqual(summary["outcome"], "all_reached", json.dumps(summary, indent=2))
        self.assertTrue(summary["robots"][0]["reached_goal"])
        self.assertEqual(summary["rejected_messages"]["unknown_mode"], 0)
        self.assertEqual(summary["robots"][0]["collisions_at_fault"]["static"], 0,
                         "it drove into nothing")
        self.assertEqual(processes_mentioning(url), [], f"a process on {url} outlived the run")
        return summary


if __name__ == "__main__":
    missing = [str(p) for p in NEEDED if not p.exists()]
    if missing:
        print("skipped: not built yet: " + ", ".join(missing))
        sys.exit(77)
    unittest.main()
