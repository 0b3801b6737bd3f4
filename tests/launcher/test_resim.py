"""`tools/fleet resim` with the real fleet-sim, fleet-agent and fleet-logger of the build tree: a
run with moving obstacles, ray noise and 8 agents re-simulates identically; a tampered log is
reported at the tampered tick; a counterfactual from tick K leaves ticks < K identical and differs
after; logs that cannot be re-simulated (no scene, an --inproc run's) and bad flags get one line
and exit 2.
Needs lcm (build/pyenv, pyenv_support); exits 77 (skipped) while the executables are missing."""

import os
import shutil
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

import pyenv_support

pyenv_support.require_modules("lcm")

import lcm  # noqa: E402

from launcher_support import FLEET, processes_mentioning  # noqa: E402

BUILD = pyenv_support.BUILD
NEEDED = [BUILD / "sim" / "fleet-sim", BUILD / "agent" / "fleet-agent",
          BUILD / "tools" / "logger" / "fleet-logger",
          BUILD / "lcmtypes" / "python" / "fleet" / "scene_t.py"]
sys.path.insert(0, str(BUILD / "lcmtypes" / "python"))

NOISY = """\
name: noisy_crowd
description: 8 robots crossing among 10 random walkers, with ray noise
seed: 3
arena: {size_m: [60, 60]}
robots:
  - {start_m: [20, 0], goal_m: [-20, 0]}
  - {start_m: [14.1, 14.1], goal_m: [-14.1, -14.1]}
  - {start_m: [0, 20], goal_m: [0, -20]}
  - {start_m: [-14.1, 14.1], goal_m: [14.1, -14.1]}
  - {start_m: [-20, 0], goal_m: [20, 0]}
  - {start_m: [-14.1, -14.1], goal_m: [14.1, 14.1]}
  - {start_m: [0, -20], goal_m: [0, 20]}
  - {start_m: [14.1, -14.1], goal_m: [-14.1, 14.1]}
moving:
  - {pattern: crowd, count: 10, region: {min_m: [-12, -12], max_m: [12, 12]}, motion: random_walk,
     speed_mps: [0.5, 1.0], half_extent_m: [0.4, 0.6], half_height_m: 1, keep_out_m: 3}
stepping: {max_time_s: 15}
sensors: {noise_sigma_m: 0.02, dropout_prob: 0.02}
"""


class Resim(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        missing = [str(p) for p in NEEDED if not p.exists()]
        if missing:
            raise unittest.SkipTest(f"not built: {missing}")
        cls.tmp = Path(tempfile.mkdtemp(prefix="fleet-resim-"))
        cls.env = dict(os.environ, FLEET_BUILD_DIR=str(BUILD))
        scenario = cls.tmp / "noisy_crowd.yaml"
        scenario.write_text(NOISY)
        cls.recorded = cls.tmp / "recorded"
        result = cls.fleet("run", str(scenario), "--out", str(cls.recorded), "--moving", "10")
        assert result.returncode == 0, result.stdout + result.stderr
        cls.log = cls.recorded / "run.lcmlog"

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    @classmethod
    def fleet(cls, *args):
        return subprocess.run([sys.executable, str(FLEET), *args], env=cls.env,
                              stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, text=True, timeout=300, check=False)

    def out(self, name):
        return str(self.tmp / name)

    def test_a_recorded_run_re_simulates_identically(self):
        result = self.fleet("resim", str(self.log), "--out", self.out("same"))
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
        self.assertIn("resim: identical: 900 FLEET_WORLD frames equal the log's", result.stdout)
        self.assertEqual(processes_mentioning(str(self.tmp / "same")), [])

    def test_a_tampered_command_is_reported_at_its_tick(self):
        from fleet import robot_command_t
        tampered = self.tmp / "tampered.lcmlog"
        source = lcm.EventLog(str(self.log), "r")
        sink = lcm.EventLog(str(tampered), "w", overwrite=True)
        changed = False
        for event in source:
            data = event.data
            if not changed and event.channel == "FLEET_COMMAND_5":
                command = robot_command_t.decode(data)
                if command.tick == 400:
                    command.forward_force_n += 50.0
                    data = command.encode()
                    changed = True
            sink.write_event(event.timestamp, event.channel, data)
        source.close()
        sink.close()
        self.assertTrue(changed)
        result = self.fleet("resim", str(tampered), "--out", self.out("tampered"))
        self.assertEqual(result.returncode, 1, result.stdout + result.stderr)
        self.assertIn("resim: differs at tick 400: ", result.stdout)
        self.assertIn("5", result.stdout.split("differs at tick 400:")[1])

    def test_a_counterfactual_keeps_the_ticks_before_and_differs_after(self):
        result = self.fleet("resim", str(self.log), "--out", self.out("what_if"), "--from-tick",
                            "300", "--robot", "2", "--controller", "dwa")
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
        self.assertRegex(result.stdout, r"ticks 0\.\.(\d+) identical; the runs part at tick \d+")
        parted = int(result.stdout.split("the runs part at tick ")[1].split(":")[0].split(" ")[0])
        self.assertGreaterEqual(parted, 300)
        self.assertTrue((self.tmp / "what_if" / "summary.json").is_file())

    def test_bad_ticks_and_robots_are_one_line_and_exit_2(self):
        for args, message in (
                (["--from-tick", "-3", "--robot", "0"], "--from-tick -3: expected a tick >= 0"),
                (["--from-tick", "99999", "--robot", "0"], "the log has ticks 0..899"),
                (["--from-tick", "10", "--robot", "8"], "--robot 8: the run has robots 0..7"),
                (["--from-tick", "10"], "--from-tick needs --robot I"),
                (["--robot", "1"], "need --from-tick K")):
            result = self.fleet("resim", str(self.log), "--out", self.out("bad"), *args)
            self.assertEqual(result.returncode, 2, args)
            self.assertIn(message, result.stderr, args)
            self.assertEqual(len(result.stderr.strip().splitlines()), 1, result.stderr)

    def test_a_log_without_its_scene_cannot_be_re_simulated(self):
        bare = self.tmp / "no_scene.lcmlog"
        source = lcm.EventLog(str(self.log), "r")
        sink = lcm.EventLog(str(bare), "w", overwrite=True)
        for event in source:
            if event.channel != "FLEET_SCENE":
                sink.write_event(event.timestamp, event.channel, event.data)
        source.close()
        sink.close()
        result = self.fleet("resim", str(bare), "--out", self.out("bare"))
        self.assertEqual(result.returncode, 2)
        self.assertIn("no FLEET_SCENE message: the log's scenario cannot be reconstructed",
                      result.stderr)

    def test_an_inproc_run_cannot_be_re_simulated(self):
        # Its controllers ran inside the world: no command of it is on the bus, so none is in the log.
        scenario = self.tmp / "noisy_crowd.yaml"
        inproc = self.tmp / "inproc"
        result = self.fleet("run", str(scenario), "--out", str(inproc), "--moving", "10", "--inproc",
                            "--max-time", "2")
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
        result = self.fleet("resim", str(inproc / "run.lcmlog"), "--out", self.out("inproc_resim"))
        self.assertEqual(result.returncode, 2, result.stdout + result.stderr)
        self.assertIn("no FLEET_COMMAND message to replay (a run with --inproc", result.stderr)
        self.assertEqual(len(result.stderr.strip().splitlines()), 1, result.stderr)


if __name__ == "__main__":
    unittest.main()
