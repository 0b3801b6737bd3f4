"""`tools/fleet stress`: the pure sweep parts (plan, rows, cells, table, CSV, progress), the
matplotlib plot, whole sweeps against the fake world and agents, and one small sweep with the real
fleet-sim and fleet-agent of the build tree (FLEET_TEST_BUILD_DIR, set by ctest; else build/),
skipped while they are not built. Needs matplotlib: run by build/pyenv's python (pyenv_support)."""

import csv
import io
import math
import os
import pty
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

import pyenv_support

pyenv_support.require_modules("matplotlib")

from launcher_support import FLEET, ROOT, LauncherTestCase, processes_mentioning  # noqa: E402
from fleetlib import compare, stress, stress_plot  # noqa: E402

REAL_BUILD = Path(os.environ.get("FLEET_TEST_BUILD_DIR") or ROOT / "build")
REAL_NEEDED = [REAL_BUILD / "sim" / "fleet-sim", REAL_BUILD / "agent" / "fleet-agent",
               REAL_BUILD / "tools" / "logger" / "fleet-logger",
               REAL_BUILD / "tools" / "logcheck" / "fleet-logcheck",
               ROOT / "scenarios" / "crowd.yaml"]


ROBOT = {"status": "reached", "reached_goal": True, "time_to_goal_s": 10.0,
         "path_length_m": 30.0, "straight_line_m": 20.0, "min_clearance_m": 0.5,
         "collisions": {"static": 1, "moving": 2, "robot": 0},
         "collisions_at_fault": {"static": 1, "moving": 0, "robot": 0},
         "collisions_struck": {"static": 0, "moving": 2, "robot": 0}, "missed_deadlines": 1}


def summary_of(outcome, robots, sim_time_s=60.0, rtf=20.0):
    return {"scenario": "crowd", "mode": "lockstep", "controller": "fleet", "outcome": outcome,
            "ticks": int(sim_time_s * 60), "sim_time_s": sim_time_s, "wall_time_s": 3.0,
            "real_time_factor": rtf, "robots": robots}


class SweepParts(unittest.TestCase):

    def test_count_lists(self):
        self.assertEqual(stress.parse_count_list("8, 2,4,2", "--agents", 1), [2, 4, 8])
        with self.assertRaisesRegex(ValueError, "--agents '0,2': every value must be >= 1"):
            stress.parse_count_list("0,2", "--agents", 1)
        with self.assertRaisesRegex(ValueError, "--moving 'a': expected a comma-separated"):
            stress.parse_count_list("a", "--moving", 0)

    def test_speed_lists(self):
        self.assertEqual(stress.parse_speed_list("1.5, 0.5,1.5"), [0.5, 1.5])
        for bad, message in (("x", "expected a comma-separated list of speeds"),
                             ("-1", "finite number >= 0"), ("inf", "finite number >= 0"),
                             ("1,,2", "expected a comma-separated")):
            with self.subTest(bad=bad), self.assertRaisesRegex(ValueError, message):
                stress.parse_speed_list(bad)

    def test_plan_covers_every_combination_once(self):
        plan = stress.plan_runs([1, 2], [0, 5, 10], [None], 3)
        self.assertEqual(len(plan), 18)
        self.assertEqual(len(set(plan)), 18)
        self.assertEqual(plan[0], stress.RunSpec(1, 0, None, 1))
        with_speeds = stress.plan_runs([1], [0, 5], [0.5, 1.0], 2)
        self.assertEqual(len(set(with_speeds)), 8)
        self.assertEqual(stress.run_name(stress.RunSpec(2, 10, None, 3)), "a2_m10_s3")
        self.assertEqual(stress.run_name(stress.RunSpec(2, 10, 1.5, 3)), "a2_m10_v1.5_s3")
        names = {stress.run_name(s) for s in with_speeds}
        self.assertEqual(len(names), 8)

    def test_result_row_from_a_summary(self):
        summary = summary_of("timeout", [
            dict(ROBOT, id=0),
            dict(ROBOT, id=1, reached_goal=False, status="stuck", time_to_goal_s=None,
                 min_clearance_m=0.1)])
        row = stress.result_row(stress.RunSpec(2, 5, 1.5, 1), 0, summary, "d", "file_stem")
        self.assertEqual((row["scenario"], row["mode"], row["controller"]),
                         ("crowd", "lockstep", "fleet"))
        self.assertEqual((row["agents"], row["moving"], row["speed_mps"], row["seed"]),
                         (2, 5, 1.5, 1))
        self.assertEqual((row["robots"], row["reached"], row["outcome"]), (2, 1, "timeout"))
        self.assertEqual(row["mean_time_to_goal_s"], 10.0)
        self.assertEqual(row["min_clearance_m"], 0.1)
        self.assertEqual((row["collisions_static"], row["collisions_moving"],
                          row["collisions_robot"]), (2, 4, 0))
        self.assertEqual([row[f"collisions_at_fault_{k}"] for k in ("static", "moving", "robot")],
                         [2, 0, 0])
        self.assertEqual([row[f"collisions_struck_{k}"] for k in ("static", "moving", "robot")],
                         [0, 4, 0])
        self.assertEqual((row["missed_deadlines"], row["stuck"]), (2, 1))
        self.assertEqual((row["ticks"], row["sim_time_s"], row["real_time_factor"]),
                         (3600, 60.0, 20.0))
        empty = stress.result_row(stress.RunSpec(2, 5, None, 2), 1, None, "d", "file_stem")
        self.assertEqual((empty["scenario"], empty["outcome"], empty["robots"],
                          empty["sim_time_s"], empty["exit_code"]),
                         ("file_stem", "none", 0, None, 1))

    def test_result_row_ignores_malformed_fields(self):
        summary = {"outcome": "timeout", "sim_time_s": "soon", "robots": [
            "junk", {"reached_goal": "yes", "collisions": [1], "collisions_at_fault": None,
                     "collisions_struck": {"moving": "two"}, "missed_deadlines": True}]}
        row = stress.result_row(stress.RunSpec(1, 0, None, 1), 0, summary, "d", "s")
        self.assertEqual((row["robots"], row["reached"], row["collisions_moving"],
                          row["missed_deadlines"], row["sim_time_s"]), (1, 0, 0, 0, None))
        self.assertEqual((row["collisions_at_fault_moving"], row["collisions_struck_moving"]),
                         (0, 0))

    def test_csv_has_a_row_per_run_with_the_summary_fields(self):
        rows = [stress.result_row(stress.RunSpec(1, 0, None, 1), 0,
                                  summary_of("all_reached", [dict(ROBOT, id=0)]), "a", "s"),
                stress.result_row(stress.RunSpec(1, 0, 0.5, 2), 1, None, "b", "s")]
        parsed = list(csv.DictReader(io.StringIO(stress.csv_text(rows))))
        self.assertEqual(len(parsed), 2)
        self.assertEqual(list(parsed[0]), stress.CSV_FIELDS)
        for field in ("scenario", "seed", "mode", "controller", "agents", "moving", "speed_mps",
                      "outcome", "ticks", "sim_time_s", "wall_time_s", "real_time_factor",
                      "reached", "collisions_static", "collisions_moving", "collisions_robot",
                      "collisions_at_fault_static", "collisions_at_fault_moving",
                      "collisions_at_fault_robot", "collisions_struck_static",
                      "collisions_struck_moving", "collisions_struck_robot",
                      "missed_deadlines", "mean_time_to_goal_s", "exit_code", "run_dir"):
            self.assertIn(field, stress.CSV_FIELDS)
        self.assertEqual((parsed[0]["outcome"], parsed[0]["speed_mps"], parsed[0]["sim_time_s"]),
                         ("all_reached", "", "60"))
        self.assertEqual((parsed[1]["outcome"], parsed[1]["speed_mps"], parsed[1]["exit_code"],
                          parsed[1]["ticks"]), ("none", "0.5", "1", ""))

    def test_cells_and_table(self):
        two = [dict(ROBOT, id=0), dict(ROBOT, id=1, time_to_goal_s=20.0)]
        missed = [dict(ROBOT, id=0), dict(ROBOT, id=1, reached_goal=False, time_to_goal_s=None)]
        rows = [
            # 2 robots x 1 min and 2 robots x 2 min: 12 hits over 6 robot-minutes.
            stress.result_row(stress.RunSpec(2, 5, None, 1), 0,
                              summary_of("all_reached", two, 60.0, 10.0), "a", "s"),
            stress.result_row(stress.RunSpec(2, 5, None, 2), 0,
                              summary_of("timeout", missed, 120.0, 30.0), "b", "s"),
            stress.result_row(stress.RunSpec(2, 5, 1.0, 1), 1, None, "c", "s"),
        ]
        cells = stress.aggregate(rows)
        self.assertEqual(list(cells), [(2, 5, None, None), (2, 5, 1.0, None)])
        cell = cells[(2, 5, None, None)]
        self.assertEqual((cell["runs"], cell["failed_runs"]), (2, 0))
        self.assertEqual(cell["success_rate"], 0.5)
        self.assertEqual(cell["reached_fraction"], 0.75)
        self.assertAlmostEqual(cell["collisions_per_robot_min"], 2.0)
        self.assertAlmostEqual(cell["at_fault_per_robot_min"], 4.0 / 6)  # 1 of each robot's 3
        self.assertAlmostEqual(cell["mean_time_to_goal_s"], 40.0 / 3)  # 10, 20 and 10 s
        self.assertEqual(cell["real_time_factor"], 20.0)
        failed = cells[(2, 5, 1.0, None)]
        self.assertEqual((failed["failed_runs"], failed["success_rate"],
                          failed["collisions_per_robot_min"], failed["at_fault_per_robot_min"],
                          failed["mean_time_to_goal_s"]),
                         (1, 0.0, None, None, None))
        table = stress.format_table(cells)
        self.assertEqual(table[0].split(), stress.TABLE_HEADER)
        self.assertEqual(table[1].split(), ["2", "5", "-", "2", "0", "50%", "75%", "2.00",
                                            "0.67", "13.3", "20.0"])
        self.assertEqual(table[2].split(), ["2", "5", "1", "1", "1", "0%", "0%", "-", "-", "-",
                                            "-"])

    def test_progress_text(self):
        self.assertEqual(stress.progress_text(0, 4, 0, 2, 5.0, width=8),
                         "[........] 0/4 runs, 0 failed, 2 running, elapsed 0:05, eta ?")
        self.assertEqual(stress.progress_text(1, 4, 1, 2, 30.0, width=8),
                         "[##......] 1/4 runs, 1 failed, 2 running, elapsed 0:30, eta 1:30")
        self.assertEqual(stress.progress_text(4, 4, 0, 0, 3725.0, width=0),
                         "4/4 runs, 0 failed, 0 running, elapsed 1:02:05, eta 0:00")

    def test_plot_series_have_error_bars_over_the_seeds(self):
        rows = []
        for spec in stress.plan_runs([1, 4], [0, 10], [None], 2):
            outcome = "timeout" if spec.agents == 4 and spec.seed == 2 else "all_reached"
            robot = dict(ROBOT, collisions={"static": spec.seed, "moving": 0, "robot": 0})
            rows.append(stress.result_row(spec, 0, summary_of(outcome, [robot] * spec.agents),
                                          "d", "s"))
        lines = stress_plot.series(rows)
        self.assertEqual(list(lines), [(1, None, None), (4, None, None)])
        four = lines[(4, None, None)]
        self.assertEqual([p["moving"] for p in four], [0, 10])
        self.assertEqual([p["runs"] for p in four], [2, 2])
        self.assertEqual(four[0]["success"], 0.5)
        self.assertEqual((four[0]["success_low"], four[0]["success_high"]),
                         compare.wilson_interval(1, 2))
        # 60 simulated s: seed s gives s collisions per robot-minute; 1.5 +- sd of (1, 2).
        self.assertAlmostEqual(four[0]["collisions"], 1.5)
        self.assertAlmostEqual(four[0]["collisions_sd"], math.sqrt(0.5))
        self.assertEqual(lines[(1, None, None)][1]["success"], 1.0)
        with tempfile.TemporaryDirectory() as tmp:
            path = Path(tmp) / "stress.png"
            stress_plot.write_plot(rows, path, "stress: s, 2 seeds")
            pyenv_support.assert_png(self, path, min_width=800)
            stress_plot.write_plot([], path, "stress: nothing ran")  # still a figure
            pyenv_support.assert_png(self, path)

    def test_plot_labels_speeds_and_kinds_when_several(self):
        self.assertEqual(stress_plot.series_label(4, 1.5, None, True), "4 robots, 1.5 m/s")
        self.assertEqual(stress_plot.series_label(1, None, None, False), "1 robot")
        self.assertEqual(stress_plot.series_label(2, None, "social_force", False, True),
                         "2 robots, social force")
        rows = [stress.result_row(spec, 0, summary_of("all_reached", [ROBOT]), "d", "s")
                for spec in [stress.RunSpec(1, 0, 0.5, 1), stress.RunSpec(1, 5, 0.5, 1),
                             stress.RunSpec(1, 0, None, 1)]]
        lines = stress_plot.series(rows)
        self.assertEqual(list(lines), [(1, None, None), (1, 0.5, None)])
        self.assertEqual([p["moving"] for p in lines[(1, 0.5, None)]], [0, 5])

    def test_moving_kind_is_one_more_axis(self):
        self.assertEqual(stress.parse_kind_list("social_force,blind"), ["blind", "social_force"])
        with self.assertRaises(ValueError):
            stress.parse_kind_list("blind,walk")
        plan = stress.plan_runs([1], [0, 5], [None], 2, ["blind", "social_force"])
        self.assertEqual(len(plan), 8)
        self.assertEqual(stress.run_name(plan[2]), "a1_m0_social_force_s1")
        rows = [stress.result_row(spec, 0, None, "d", "s") for spec in plan]
        self.assertEqual(rows[2]["moving_kind"], "social_force")
        cells = stress.aggregate(rows)
        self.assertEqual(list(cells)[:2], [(1, 0, None, "blind"), (1, 0, None, "social_force")])
        self.assertIn("social_force", "\n".join(stress.format_table(cells)))


def read_rows(path):
    with open(path, encoding="utf-8") as stream:
        return list(csv.DictReader(stream))


def table_lines(stdout):
    return [line.split() for line in stdout.splitlines()]


def lcm_urls(out):
    """The LCM URL each run's launcher announced, by run directory name."""
    urls = {}
    for log in out.glob("runs/*/launcher.log"):
        match = re.search(r"run: lcm (\S+)", log.read_text())
        urls[log.parent.name] = match.group(1) if match else None
    return urls


class SweepsWithFakes(LauncherTestCase):

    def test_2x2x1_sweep_writes_results_table_and_plot(self):
        out = self.tmp / "stress"
        result = self.fleet("stress", "--scenario", str(self.scenario), "--agents", "1,3",
                            "--moving", "0,5", "--seeds", "1", "--jobs", "2", "--out", str(out),
                            timeout=300)
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
        rows = read_rows(out / "results.csv")
        self.assertEqual(len(rows), 4)
        self.assertEqual({(r["agents"], r["moving"], r["seed"]) for r in rows},
                         {(a, m, "1") for a in "13" for m in "05"})
        self.assertTrue(all(r["outcome"] == "all_reached" and r["exit_code"] == "0"
                            for r in rows))
        self.assertEqual({r["robots"] for r in rows if r["agents"] == "3"}, {"3"})
        self.assertEqual({r["scenario"] for r in rows}, {"fake"})
        # The fake: 10 simulated s, 3 hits per robot (1 at fault), goals at 8.5, 9.5, 10.5 s,
        # rtf 20.
        three = next(r for r in rows if r["agents"] == "3" and r["moving"] == "5")
        self.assertEqual((three["collisions_robot"], three["collisions_at_fault_robot"],
                          three["collisions_struck_robot"], three["collisions_struck_moving"]),
                         ("6", "3", "3", "3"))
        table = table_lines(result.stdout)
        self.assertIn(stress.TABLE_HEADER, table)
        self.assertIn(["3", "5", "-", "1", "0", "100%", "100%", "18.00", "6.00", "9.5", "20.0"],
                      table)
        self.assertIn(["1", "0", "-", "1", "0", "100%", "100%", "18.00", "6.00", "8.5", "20.0"],
                      table)
        pyenv_support.assert_png(self, out / "stress.png", min_width=800)
        # Not a terminal: one progress line per finished run.
        self.assertEqual(len(re.findall(r"\d/4 runs, 0 failed", result.stdout)), 4)
        urls = lcm_urls(out)
        self.assertEqual(len(urls), 4)
        # An LCM port per run at once (--jobs 2): a later run reuses a finished run's port.
        self.assertEqual(len(set(urls.values())), 2, urls)

    def test_runs_get_the_moving_count_speed_and_seed(self):
        out = self.tmp / "stress"
        result = self.fleet("stress", "--scenario", str(self.scenario), "--agents", "2",
                            "--moving", "4", "--speed", "1.5,0.5", "--seeds", "2", "--jobs", "1",
                            "--max-time", "30", "--controller", "thesis", "--param", "k=3",
                            "--out", str(out), timeout=300)
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
        rows = read_rows(out / "results.csv")
        self.assertEqual([(r["speed_mps"], r["seed"]) for r in rows],
                         [("0.5", "1"), ("0.5", "2"), ("1.5", "1"), ("1.5", "2")])
        self.assertTrue((out / "runs" / "a2_m4_v1.5_s2" / "summary.json").is_file())
        sim = self.recorded("sim")  # the last run's world (one run at a time)
        for flag, value in (("--agents", "2"), ("--moving", "4"), ("--obstacle-speed", "1.5"),
                            ("--seed", "2"), ("--max-time", "30"), ("--controller", "thesis")):
            self.assertEqual(sim[sim.index(flag) + 1], value, sim)
        agent = self.recorded("agent-0")
        self.assertEqual(agent[agent.index("--param") + 1], "k=3", agent)
        table = table_lines(result.stdout)
        self.assertIn(["2", "4", "0.5", "2", "0", "100%", "100%", "18.00", "6.00", "9.0", "20.0"],
                      table)
        self.assertIn(["2", "4", "1.5", "2", "0", "100%", "100%", "18.00", "6.00", "9.0", "20.0"],
                      table)

    def test_progress_bar_on_a_terminal(self):
        out = self.tmp / "stress"
        master, slave = pty.openpty()
        launcher = subprocess.Popen(
            [sys.executable, str(FLEET), "stress", "--scenario", str(self.scenario), "--agents",
             "1", "--moving", "0", "--seeds", "2", "--out", str(out)],
            env=self.env(), stdin=subprocess.DEVNULL, stdout=slave, stderr=slave)
        self.launchers.append(launcher)
        os.close(slave)
        output = b""
        while True:
            try:
                chunk = os.read(master, 65536)
            except OSError:  # EIO: every writer closed the terminal
                break
            if not chunk:
                break
            output += chunk
        os.close(master)
        self.assertEqual(launcher.wait(timeout=120), 0, output)
        text = output.decode(errors="replace")
        self.assertIn("\rstress: [####################] 2/2 runs, 0 failed, 0 running", text)
        self.assertNotIn("a1_m0_s1 all_reached", text)  # no line per run on a terminal

    def test_failed_runs_fail_the_sweep(self):
        out = self.tmp / "stress"
        result = self.fleet("stress", "--scenario", str(self.scenario), "--agents", "1",
                            "--moving", "0", "--seeds", "2", "--out", str(out), FAKE_SIM="abort")
        self.assertEqual(result.returncode, 1)
        self.assertIn("2 of 2 runs did not complete", result.stderr)
        rows = read_rows(out / "results.csv")
        self.assertEqual([(r["outcome"], r["exit_code"]) for r in rows], [("aborted", "1")] * 2)
        self.assertIn(["1", "0", "-", "2", "2", "0%", "0%", "18.00", "6.00", "-", "20.0"],
                      table_lines(result.stdout))

    def test_bad_input_starts_nothing(self):
        for args, message in ((["--agents", "0"], "every value must be >= 1"),
                              (["--moving", "x"], "expected a comma-separated list"),
                              (["--speed", "-2"], "finite number >= 0"),
                              (["--seeds", "0"], "--seeds '0': expected an integer >= 1"),
                              (["--jobs", "two"], "--jobs 'two': expected an integer >= 1"),
                              (["--max-time", "0"], "--max-time '0': expected a positive"),
                              (["--param", "k"], "--param 'k': expected NAME=VALUE"),
                              (["--scenario", "no_such"], "scenario 'no_such' not found")):
            with self.subTest(args=args):
                result = self.fleet("stress", *args, "--out", str(self.tmp / "s"))
                self.assertEqual(result.returncode, 2, result.stdout + result.stderr)
                self.assertIn(message, result.stderr)
                self.assertFalse((self.tmp / "s").exists())
        result = self.fleet("stress", "--scenario", str(self.scenario), "--out",
                            str(self.tmp / "s"), FAKE_SIM_CHECK="bad")
        self.assertEqual(result.returncode, 2)
        self.assertIn("stress: a1_m0_s1: fake.yaml:3: robots[0].goal", result.stderr)
        self.assertEqual(self.recorded_pids(), [])
        self.assertFalse((self.tmp / "s").exists())

    def test_sigint_stops_every_run(self):
        out = self.tmp / "stress"
        launcher = self.start_fleet("stress", "--scenario", str(self.scenario), "--agents", "1",
                                    "--moving", "0", "--seeds", "4", "--jobs", "2", "--out",
                                    str(out), FAKE_SIM="hang")
        self.wait_for(lambda: len(list(out.glob("runs/*/logs/sim.log"))) == 2, "2 runs")
        self.wait_for(lambda: len(self.recorded_pids()) >= 2, "their processes")
        launcher.send_signal(signal.SIGINT)
        stdout, stderr = launcher.communicate(timeout=120)
        self.assertEqual(launcher.returncode, 130, stdout + stderr)
        self.assertIn("SIGINT received: stopping 2 run(s)", stdout)
        self.assertIn("interrupted by SIGINT: 2 of 4 runs recorded", stderr)
        self.assertEqual(len(read_rows(out / "results.csv")), 2)
        self.assertTrue((out / "stress.png").is_file())
        self.assertEqual(processes_mentioning(str(self.tmp)), [])


@unittest.skipIf([p for p in REAL_NEEDED if not p.exists()],
                 f"not built yet: {[str(p) for p in REAL_NEEDED if not p.exists()]}")
class RealSweep(unittest.TestCase):

    def setUp(self):
        self.tmp = Path(tempfile.mkdtemp(prefix="fleet-stress-real-"))

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def test_2x2x1_sweep_of_the_crowd(self):
        out = self.tmp / "stress"
        result = subprocess.run(
            [sys.executable, str(FLEET), "stress", "--agents", "1,2", "--moving", "0,5",
             "--seeds", "1", "--max-time", "5", "--out", str(out)],
            env=dict(os.environ, FLEET_BUILD_DIR=str(REAL_BUILD)), stdin=subprocess.DEVNULL,
            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=500, check=False)
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr + "".join(
            f"\n--- {log}:\n" + "\n".join(log.read_text().splitlines()[-15:])
            for log in out.glob("runs/*/launcher.log")))
        rows = read_rows(out / "results.csv")
        self.assertEqual(len(rows), 4)
        self.assertEqual({(r["agents"], r["moving"]) for r in rows},
                         {(a, m) for a in "12" for m in "05"})
        for row in rows:
            self.assertEqual(row["scenario"], "crowd")
            self.assertIn(row["outcome"], ("all_reached", "timeout"))
            self.assertEqual(row["robots"], row["agents"])
            self.assertLessEqual(float(row["sim_time_s"]), 5.0 + 1e-6)
        table = table_lines(result.stdout)
        self.assertEqual(sum(1 for line in table if line[:3] in (
            [a, m, "-"] for a in "12" for m in "05")), 4)
        pyenv_support.assert_png(self, out / "stress.png", min_width=800)
        self.assertEqual(processes_mentioning(str(self.tmp)), [])


if __name__ == "__main__":
    unittest.main()
