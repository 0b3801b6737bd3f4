"""`tools/fleet compare`: suite parsing and its errors, the plan, rows, figures, report and
baseline check (pure), and the smoke suite end to end through the real fleet-sim, fleet-agent and
recorder of the build tree, its CSV and report checked against the runs' own summaries.

Needs PyYAML and matplotlib: run by build/pyenv's python (re-executed there when this
interpreter lacks them); skipped (77) when there is no build/pyenv."""

import csv
import importlib.util
import io
import json
import os
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent.parent
BUILD = Path(os.environ.get("FLEET_TEST_BUILD_DIR") or ROOT / "build")
PYENV_PYTHON = BUILD / "pyenv" / "bin" / "python"

if not (importlib.util.find_spec("yaml") and importlib.util.find_spec("matplotlib")):
    if PYENV_PYTHON.exists() and os.environ.get("FLEET_TEST_REEXEC") != "1":
        os.execve(str(PYENV_PYTHON), [str(PYENV_PYTHON), __file__, *sys.argv[1:]],
                  dict(os.environ, FLEET_TEST_REEXEC="1"))
    print(f"skipped: PyYAML and matplotlib missing (no {PYENV_PYTHON}: run tools/fleet setup)")
    sys.exit(77)

sys.path.insert(0, str(HERE))
from launcher_support import FLEET, processes_mentioning  # noqa: E402
from fleetlib import compare, compare_cmd, suite  # noqa: E402

SUITE = """\
name: tiny
seeds: 3
families:
  - name: thesis
    scenes:
      - {scene: u_shape, seeded: false}
      - thesis_arena
  - name: moving
    scenes:
      - {scene: crowd, label: crowd_10, moving: 10, max_time_s: 60}
"""


def robot(reached=True, t=20.0, path=30.0, line=24.0, hits=(0, 0, 0), at_fault=(0, 0, 0),
          status=None):
    return {"id": 0, "status": status or ("reached" if reached else "running"),
            "reached_goal": reached, "time_to_goal_s": t if reached else None,
            "path_length_m": path, "straight_line_m": line, "min_clearance_m": 0.5,
            "collisions": dict(zip(compare.KINDS, hits)),
            "collisions_at_fault": dict(zip(compare.KINDS, at_fault)),
            "collisions_struck": {k: h - a for k, h, a in zip(compare.KINDS, hits, at_fault)},
            "missed_deadlines": 0}


def summary(outcome, robots, sim_time_s=60.0):
    return {"scenario": "x", "outcome": outcome, "ticks": int(sim_time_s * 60),
            "sim_time_s": sim_time_s, "wall_time_s": 1.0, "robots": robots}


def entry(family="f", label="s", seeded=True):
    return suite.SceneEntry(family, label, label, seeded, None, None, None, None, False, False, 1)


class SuiteFormat(unittest.TestCase):

    def test_a_suite_parses_with_defaults(self):
        parsed = suite.parse_suite(SUITE, "tiny.yaml")
        self.assertEqual(parsed.name, "tiny")
        self.assertEqual(parsed.seeds, 3)
        self.assertEqual([f.name for f in parsed.families], ["thesis", "moving"])
        u_shape, arena = parsed.families[0].scenes
        self.assertFalse(u_shape.seeded)
        self.assertTrue(arena.seeded)
        self.assertEqual(arena.label, "thesis_arena")
        crowd = parsed.families[1].scenes[0]
        self.assertEqual((crowd.label, crowd.scene, crowd.moving, crowd.max_time_s),
                         ("crowd_10", "crowd", 10, 60.0))
        self.assertEqual(crowd.line, 10)

    def test_track_moving_turns_the_tracker_on_for_that_scene(self):
        parsed = suite.parse_suite(
            "families:\n  - name: m\n    scenes:\n"
            "      - {scene: crowd, label: t, track_moving: true}\n      - crowd\n", "s.yaml")
        tracked, plain = parsed.families[0].scenes
        self.assertTrue(tracked.track_moving)
        self.assertFalse(plain.track_moving)
        self.assertIn("--track-moving", compare_cmd.scene_overrides(tracked))
        self.assertNotIn("--neighbours", compare_cmd.scene_overrides(tracked))
        beacons = suite.parse_suite("families:\n  - name: f\n    scenes:\n"
                                    "      - {scene: swap_2, neighbours: true}\n", "s.yaml")
        self.assertEqual(compare_cmd.scene_overrides(beacons.families[0].scenes[0]), ["--neighbours"])
        self.assertNotIn("--track-moving", compare_cmd.scene_overrides(plain))
        with self.assertRaisesRegex(suite.SuiteError, r"track_moving: expected true or false$"):
            suite.parse_suite("families:\n  - name: m\n    scenes:\n"
                              "      - {scene: crowd, track_moving: 1}\n", "s.yaml")

    def test_errors_name_file_line_and_field(self):
        cases = [
            ("families: []\n", r"^s.yaml:1: families: a suite needs at least one family$"),
            ("name: x\n", r"^s.yaml:1: families: missing"),
            ("families:\n  - name: a\n    scenes: [u_shape]\n    colour: red\n",
             r"^s.yaml:4: families\[0\].colour: unknown key \(allowed: name, scenes\)$"),
            ("families:\n  - name: a\n    scenes:\n      - {scene: u_shape, seeds: 3}\n",
             r"^s.yaml:4: families\[0\].scenes\[0\].seeds: unknown key"),
            ("families:\n  - name: a\n    scenes:\n      - {scene: u_shape, agents: 0}\n",
             r"^s.yaml:4: families\[0\].scenes\[0\].agents: 0 is outside \[1, 10000\]$"),
            ("families:\n  - name: a\n    scenes:\n      - {scene: u_shape, max_time_s: x}\n",
             r"^s.yaml:4: families\[0\].scenes\[0\].max_time_s: expected a number$"),
            ("families:\n  - name: a\n    scenes:\n      - {scene: u_shape, seeded: 2}\n",
             r"^s.yaml:4: families\[0\].scenes\[0\].seeded: expected true or false$"),
            ("families:\n  - name: a\n    scenes: [u_shape, u_shape]\n",
             r"^s.yaml:3: families\[0\].scenes\[1\].label: scene 'u_shape' twice in family 'a'"),
            ("families:\n  - name: a\n    scenes: [u_shape]\n  - name: a\n    scenes: [l]\n",
             r"^s.yaml:4: families\[1\].name: family 'a' twice$"),
            ("families:\n  - name: a\n    scenes: []\n",
             r"^s.yaml:3: families\[0\].scenes: a family needs at least one scene$"),
            ("families: [\n", r"^s.yaml:2: \(syntax\): "),
            ("seeds: 0\nfamilies: []\n", r"^s.yaml:1: seeds: 0 is outside \[1, 1000\]$"),
        ]
        for text, pattern in cases:
            with self.subTest(text=text):
                with self.assertRaisesRegex(suite.SuiteError, pattern):
                    suite.parse_suite(text, "s.yaml")

    def test_built_in_suites_parse_and_name_existing_scenes(self):
        for name in ("standard", "smoke", "tracked", "beacons"):
            parsed = suite.load_suite(ROOT / "scenarios" / "suites" / f"{name}.yaml")
            for family in parsed.families:
                for scene in family.scenes:
                    self.assertTrue((ROOT / "scenarios" / f"{scene.scene}.yaml").is_file(),
                                    f"{name}: {scene.scene}")
        standard = suite.load_suite(ROOT / "scenarios" / "suites" / "standard.yaml")
        self.assertEqual([f.name for f in standard.families],
                         ["thesis", "clutter", "rooms", "corridors", "doorway", "fleets",
                          "moving"])


class Figures(unittest.TestCase):

    def test_plan_runs_seeded_scenes_for_every_seed_and_others_once(self):
        parsed = suite.parse_suite(SUITE, "tiny.yaml")
        plan = compare.plan_runs(parsed, ["thesis", "fleet"], 3)
        self.assertEqual(len(plan), 2 * (1 + 3 + 3))
        self.assertEqual({s.seed for s in plan if s.entry.label == "u_shape"}, {1})
        self.assertEqual(compare.run_name(plan[0]), "thesis/u_shape/thesis_s1")

    def test_spl_and_robot_minutes(self):
        self.assertAlmostEqual(compare.robot_spl(robot(path=30.0, line=24.0)), 0.8)
        self.assertEqual(compare.robot_spl(robot(path=10.0, line=24.0)), 1.0)  # max(p, l)
        self.assertEqual(compare.robot_spl(robot(reached=False)), 0.0)
        self.assertAlmostEqual(compare.robot_minutes(robot(t=30.0), 60.0), 0.5)
        self.assertAlmostEqual(compare.robot_minutes(robot(reached=False), 60.0), 1.0)

    def test_result_row_totals_and_means(self):
        run = summary("timeout", [robot(hits=(1, 2, 0), at_fault=(1, 0, 0)),
                                  robot(reached=False, hits=(0, 1, 1), at_fault=(0, 1, 1),
                                        status="stuck")])
        row = compare.result_row(compare.RunSpec(entry(), "fleet", 4), 0, run, "d")
        self.assertEqual((row["success"], row["reached"], row["robots"], row["timeout"]),
                         (0, 1, 2, 1))
        self.assertAlmostEqual(row["spl"], 0.4)
        self.assertEqual((row["collisions_moving"], row["at_fault_moving"],
                          row["struck_moving"]), (3, 1, 2))
        self.assertEqual(row["stuck"], 1)
        self.assertAlmostEqual(row["robot_minutes"], 20.0 / 60.0 + 1.0)
        self.assertEqual(compare.result_row(compare.RunSpec(entry(), "fleet", 1), 1, None,
                                            "d")["outcome"], "none")

    def test_aggregate_per_family_and_controller(self):
        rows = [compare.result_row(compare.RunSpec(entry(), c, s), 0, run, "d")
                for c, s, run in (
                    ("a", 1, summary("all_reached", [robot(t=30.0, hits=(1, 0, 0),
                                                           at_fault=(1, 0, 0))])),
                    ("a", 2, summary("timeout", [robot(reached=False)])),
                    ("b", 1, summary("all_reached", [robot(t=60.0)])))]
        cells = compare.aggregate(rows)
        a = cells[("f", "a")]
        self.assertEqual(a["runs"], 2)
        self.assertAlmostEqual(a["success_rate"], 0.5)
        self.assertAlmostEqual(a["spl"], 0.4)
        self.assertAlmostEqual(a["robot_minutes"], 1.5)
        self.assertAlmostEqual(a["at_fault_static_per_min"], 1 / 1.5)
        self.assertEqual(a["timeouts"], 1)
        table = "\n".join(compare.family_table(cells, "f"))
        self.assertIn("| a | 2 | 50 % |", table)
        self.assertIn("| b | 1 | **100 %** | **0.80** |", table)

    def test_csv_round_trip(self):
        row = compare.result_row(compare.RunSpec(entry(), "fleet", 2), 0,
                                 summary("all_reached", [robot()]), "d")
        back = compare.read_csv(compare.csv_text([row]), "r.csv")[0]
        self.assertEqual((back["seed"], back["success"], back["at_fault_static"]), (2, 1, 0))
        self.assertAlmostEqual(back["spl"], row["spl"], places=5)
        with self.assertRaisesRegex(ValueError, r"^x.csv: not a compare results.csv"):
            compare.read_csv("a,b\n1,2\n", "x.csv")
        broken = compare.csv_text([row]).replace(",1,1,1,", ",1,x,1,", 1)
        with self.assertRaisesRegex(ValueError, r"^x.csv:2: "):
            compare.read_csv(broken, "x.csv")

    def test_baseline_reports_changes_and_regressions(self):
        def rows(successes):
            return [compare.result_row(compare.RunSpec(entry(), "fleet", i + 1), 0,
                                       summary("all_reached" if ok else "timeout",
                                               [robot(reached=ok)]), "d")
                    for i, ok in enumerate(successes)]
        old = rows([True] * 10)
        lines, regressions = compare.compare_with_baseline(old, rows([True] * 10), 5.0)
        self.assertEqual(regressions, [])
        self.assertIn("same", lines[0])
        lines, regressions = compare.compare_with_baseline(old, rows([True] * 9 + [False]), 5.0)
        self.assertEqual(len(regressions), 1)
        self.assertIn("success fell 10 points", regressions[0])
        self.assertIn("worse", lines[0])
        # 9 of 10 against 10 of 10 is within what 10 runs can tell; 2 of 10 is not.
        self.assertIn("95 % intervals 72-100 % -> 60-98 % (10 -> 10 runs): overlap, within the noise",
                      lines[0])
        self.assertIn("within the noise", regressions[0])
        lines, _ = compare.compare_with_baseline(old, rows([True] * 2 + [False] * 8), 5.0)
        self.assertIn("95 % intervals 72-100 % -> 6-51 % (10 -> 10 runs): apart", lines[0])
        _, regressions = compare.compare_with_baseline(old, rows([True] * 9 + [False]), 10.0)
        self.assertEqual(regressions, [])

    def test_wilson_interval(self):
        low, high = compare.wilson_interval(10, 10)
        self.assertAlmostEqual(high, 1.0)
        self.assertAlmostEqual(low, 0.7225, places=3)
        self.assertEqual(compare.wilson_interval(0, 0), (0.0, 1.0))


REAL_NEEDED = [BUILD / "sim" / "fleet-sim", BUILD / "agent" / "fleet-agent",
               BUILD / "tools" / "logger" / "fleet-logger",
               BUILD / "tools" / "logcheck" / "fleet-logcheck"]


@unittest.skipUnless(all(p.exists() for p in REAL_NEEDED), "fleet executables not built")
class SmokeSuiteEndToEnd(unittest.TestCase):
    """`tools/fleet compare --suite smoke` with the real processes."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = Path(tempfile.mkdtemp(prefix="fleet-compare-test-"))
        cls.out = cls.tmp / "out"
        cls.result = cls.fleet("compare", "--suite", "smoke", "--controllers", "thesis,fleet",
                               "--seeds", "2", "--out", str(cls.out))

    @classmethod
    def fleet(cls, *args):
        env = dict(os.environ, FLEET_BUILD_DIR=str(BUILD))
        return subprocess.run([sys.executable, str(FLEET), *args], env=env,
                              stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, text=True, timeout=600, check=False)

    def test_exits_0_with_results_report_and_plots(self):
        self.assertEqual(self.result.returncode, 0, self.result.stderr)
        for name in ("results.csv", "report.md", "success.png", "collisions.png"):
            data = (self.out / name).read_bytes()
            self.assertTrue(data, name)
        self.assertEqual((self.out / "success.png").read_bytes()[:8], b"\x89PNG\r\n\x1a\n")
        self.assertEqual(processes_mentioning(str(self.out)), [])

    def test_rows_match_the_runs_summaries(self):
        rows = list(csv.DictReader(io.StringIO((self.out / "results.csv").read_text())))
        # four_cubes and swap_2 are not seeded: one run each; crowd_5 two seeds; two controllers
        self.assertEqual(len(rows), 2 * (1 + 1 + 2))
        self.assertEqual({r["family"] for r in rows}, {"thesis", "fleets", "moving"})
        for row in rows:
            run = json.loads((Path(row["run_dir"]) / "summary.json").read_text())
            self.assertEqual(row["outcome"], run["outcome"])
            self.assertEqual(row["controller"], run["controller"])
            self.assertEqual(int(row["seed"]), run["seed"])
            self.assertEqual(int(row["robots"]), len(run["robots"]))
            self.assertEqual(int(row["reached"]),
                             sum(1 for r in run["robots"] if r["reached_goal"]))
            for kind in compare.KINDS:
                self.assertEqual(int(row[f"collisions_{kind}"]),
                                 sum(r["collisions"][kind] for r in run["robots"]))

    def test_report_numbers_are_those_of_the_summaries(self):
        report = (self.out / "report.md").read_text()
        rows = list(csv.DictReader(io.StringIO((self.out / "results.csv").read_text())))
        for family in ("thesis", "fleets", "moving"):
            for controller in ("thesis", "fleet"):
                runs = [json.loads((Path(r["run_dir"]) / "summary.json").read_text())
                        for r in rows if r["family"] == family and r["controller"] == controller]
                success = sum(1 for r in runs if r["outcome"] == "all_reached") / len(runs)
                spl = [compare.robot_spl(robot) for run in runs for robot in run["robots"]]
                expected = (f"| {controller} | {len(runs)} | "
                            f"{100 * success:.0f} %")
                section = report.split(f"## {family}\n", 1)[1].split("\n## ", 1)[0]
                line = next(l for l in section.splitlines() if l.startswith(f"| {controller} |"))
                self.assertEqual(line.replace("**", "")[:len(expected)], expected, line)
                self.assertIn(f"{sum(spl) / len(spl):.2f}", line)

    def test_baseline_against_itself_passes_and_against_a_better_one_fails(self):
        baseline = self.out / "results.csv"
        better = self.tmp / "better.csv"
        rows = list(csv.DictReader(io.StringIO(baseline.read_text())))
        for row in rows:
            row["success"] = "1"
            row["outcome"] = "all_reached"
        with better.open("w", newline="") as stream:
            writer = csv.DictWriter(stream, fieldnames=list(rows[0]))
            writer.writeheader()
            writer.writerows(rows)
        again = self.fleet("compare", "--suite", "smoke", "--seeds", "2", "--out",
                           str(self.tmp / "again"), "--baseline", str(baseline))
        self.assertEqual(again.returncode, 0, again.stdout + again.stderr)
        self.assertIn("baseline", again.stdout)
        worse = self.fleet("compare", "--suite", "smoke", "--seeds", "2", "--out",
                           str(self.tmp / "worse"), "--baseline", str(better))
        if any(r["outcome"] != "all_reached" for r in
               csv.DictReader(io.StringIO((self.tmp / "worse" / "results.csv").read_text()))):
            self.assertEqual(worse.returncode, 1, worse.stdout + worse.stderr)
            self.assertIn("REGRESSION", worse.stderr)

    def test_bad_input_exits_2_with_one_line(self):
        bad = self.tmp / "bad.yaml"
        bad.write_text("families:\n  - name: a\n    scenes: [no_such_scene]\n")
        result = self.fleet("compare", "--suite", str(bad), "--out", str(self.tmp / "bad"))
        self.assertEqual(result.returncode, 2)
        self.assertRegex(result.stderr.strip(), r"bad.yaml:3: a/no_such_scene: scenario "
                                                r"'no_such_scene' not found")
        self.assertEqual(len(result.stderr.strip().splitlines()), 1)
        result = self.fleet("compare", "--suite", "smoke", "--controllers", "fleet,",
                            "--out", str(self.tmp / "bad2"))
        self.assertEqual(result.returncode, 2)
        result = self.fleet("compare", "--suite", "smoke", "--baseline", str(bad),
                            "--out", str(self.tmp / "bad3"))
        self.assertEqual(result.returncode, 2)
        self.assertIn("not a compare results.csv", result.stderr)
        self.assertFalse((self.tmp / "bad").exists())


if __name__ == "__main__":
    unittest.main()
