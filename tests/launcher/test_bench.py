"""`tools/fleet bench`: the pure parts (tools/fleetlib/bench.py, bench_plot.py) in-process, and one
real `tools/fleet bench --quick` against the build tree (FLEET_TEST_BUILD_DIR, set by ctest; else
build/) whose bench.json must hold every contract key with positive numbers. Never asserts a
speed. Runs the pure tests and then exits 77 (skipped for ctest) while the executables are not
built."""

import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

import pyenv_support

pyenv_support.require_modules("matplotlib")

from launcher_support import FLEET, ROOT, main_skipping_when, processes_mentioning  # noqa: E402

sys.path.insert(0, str(ROOT / "tools"))
from fleetlib import bench, bench_plot  # noqa: E402 (needs the path above)

BUILD = Path(os.environ.get("FLEET_TEST_BUILD_DIR") or ROOT / "build")
NEEDED = [BUILD / "sim" / "fleet-sim", BUILD / "agent" / "fleet-agent",
          BUILD / "tools" / "render" / "fleet-render",
          BUILD / "tools" / "bench" / "fleet-lcm-pingpong",
          ROOT / "scenarios" / "thesis_arena.yaml"]
QUICK_TIMEOUT_S = 560  # a backstop against a hang, not a speed assertion (ctest allows 600)


def missing_prerequisites():
    return [str(p) for p in NEEDED if not p.exists()]


def sample_document():
    world = [{"robots": n, "ticks_per_s": 6000.0 / n, "rtf": 100.0 / n,
              "bare_ode_ticks_per_s": 3000.0 / n, "overhead": 0.5} for n in (1, 10, 100, 1000)]
    lockstep = [{"agents": n, "ticks_per_s": 5000.0 / (n * n), "rtf": 5000.0 / (60 * n * n),
                 "p50_ms": 0.1 * n, "p99_ms": 0.3 * n, "wall_ms_per_tick": 0.2 * n * n}
                for n in (1, 10, 50, 100)]
    return bench.make_document("test machine", "2024-01-01", 14000.0, world, lockstep,
                               {"fps_raw": 90.0, "fps_encoded": 50.0},
                               {"world_rss_mb_1000": 20.0, "agent_rss_mb": 12.0})


class PureParts(unittest.TestCase):

    def test_world_row_reads_fleet_sim_bench_json(self):
        line = ('status\n{"robots":100,"static_boxes":240,"moving":20,"ticks":600,'
                '"ticks_per_s":2880.5,"rtf":48.0,"bare_ode_ticks_per_s":700.0,'
                '"overhead":0.24,"peak_rss_mb":7.3}\n')
        row = bench.world_row(bench.parse_json_line(line, "fleet-sim"))
        self.assertEqual(row["robots"], 100)
        self.assertAlmostEqual(row["ticks_per_s"], 2880.5)
        self.assertAlmostEqual(row["overhead"], 0.24)

    def test_best_world_row_is_the_fastest_repeat(self):
        rows = [{"robots": 10, "ticks_per_s": t} for t in (900.0, 1500.0, 1200.0)]
        self.assertEqual(bench.best_world_row(rows)["ticks_per_s"], 1500.0)
        self.assertIsNone(bench.best_world_row([]))

    def test_missing_or_non_positive_figures_are_refused_with_the_key(self):
        with self.assertRaisesRegex(ValueError, "printed no JSON"):
            bench.parse_json_line("no json here\n", "fleet-sim --bench")
        with self.assertRaisesRegex(ValueError, "'rtf'"):
            bench.world_row({"robots": 1, "ticks_per_s": 1.0, "rtf": 0,
                             "bare_ode_ticks_per_s": 1.0, "overhead": 1.0, "peak_rss_mb": 1.0})
        with self.assertRaisesRegex(ValueError, "wall_time_s"):
            bench.lockstep_row(1, {"ticks": 10, "wall_time_s": float("inf")})

    def test_lockstep_row_derives_ticks_per_second_and_cpu_per_tick(self):
        summary = {"ticks": 300, "wall_time_s": 0.5, "real_time_factor": 10.0,
                   "tick_latency_ms": {"p50": 0.2, "p99": 1.5}, "peak_rss_mb": 9.0,
                   "resent_sensors": 4,
                   "robots": [{"status": "lost", "missed_deadlines": 2},
                              {"status": "running", "missed_deadlines": 1}]}
        row = bench.lockstep_row(10, summary, cpu_s=0.9)
        self.assertAlmostEqual(row["ticks_per_s"], 600.0)
        self.assertAlmostEqual(row["wall_ms_per_tick"], 1000.0 / 600.0, places=3)
        self.assertAlmostEqual(row["cpu_ms_per_tick"], 3.0)
        self.assertEqual((row["p50_ms"], row["p99_ms"]), (0.2, 1.5))
        self.assertEqual((row["resent_sensors"], row["missed_deadlines"], row["lost_agents"]),
                         (4, 3, 1))

    def test_agent_rss_is_read_from_the_last_report(self):
        log = "joined\nfleet-agent 3: run ended (timeout), 180 ticks answered, peak RSS 5.4 MB\n"
        self.assertEqual(bench.agent_rss_mb(log), 5.4)
        self.assertIsNone(bench.agent_rss_mb("crashed before the end\n"))

    def test_cost_exponent_of_a_quadratic_curve_is_two(self):
        rows = [{"agents": n, "cost": 0.01 * n * n} for n in (1, 10, 50, 100)]
        self.assertAlmostEqual(bench.cost_exponent(rows, "agents", "cost"), 2.0, places=3)
        self.assertIsNone(bench.cost_exponent(rows[:2], "agents", "cost"))  # one point past N=1
        rows[3]["lost_agents"] = 5  # an incomplete run is left out of the fit
        rows[3]["cost"] = 1.0
        self.assertAlmostEqual(bench.cost_exponent(rows, "agents", "cost"), 2.0, places=3)

    def test_targets_say_met_not_met_and_not_measured(self):
        doc = sample_document()
        results = {name: met for name, _, met in bench.evaluate_targets(doc)}
        self.assertFalse(results["world alone N=100 >= 40x real time"])  # 1x
        self.assertTrue(results["world alone overhead vs bare ODE <= 1.3 (worst N)"])
        self.assertTrue(results["lockstep 1 agent >= 5000 ticks/s"])  # exactly 5000
        self.assertFalse(results["renderer 1280x720 with encoding >= 60 fps"])
        self.assertTrue(results["world at N=1000 < 200 MB"])
        self.assertFalse(results["one agent < 10 MB"])
        doc["lockstep"][0]["lost_agents"] = 1  # fast because it stopped waiting: not met
        results = {name: met for name, _, met in bench.evaluate_targets(doc)}
        self.assertFalse(results["lockstep 1 agent >= 5000 ticks/s"])
        doc["world_alone"] = doc["world_alone"][:3]
        results = {name: met for name, _, met in bench.evaluate_targets(doc)}
        self.assertIsNone(results["world alone N=1000 >= 2x real time"])

    def test_pedestrian_figures_are_the_rtf_and_its_ratio_to_blind_walkers(self):
        figures = bench.pedestrian_figures({"rtf": 25.0}, {"rtf": 50.0})
        self.assertEqual(figures, {"pedestrians_1000_rtf": 25.0, "pedestrians_1000_blind_rtf": 50.0,
                                   "pedestrians_1000_vs_blind": 0.5})
        self.assertIsNone(bench.pedestrian_figures({"rtf": 25.0}, None)["pedestrians_1000_vs_blind"])
        doc = sample_document()
        name = "world alone, 1000 pedestrians, 120 boxes, 10 robots >= 20x real time"
        self.assertIsNone({n: m for n, _, m in bench.evaluate_targets(doc)}[name])
        doc.update(figures)
        self.assertTrue({n: m for n, _, m in bench.evaluate_targets(doc)}[name])
        doc["pedestrians_1000_rtf"] = 19.0
        self.assertFalse({n: m for n, _, m in bench.evaluate_targets(doc)}[name])

    def test_arena_figures_are_the_large_arena_memory_and_speed_ratio(self):
        small = {"ticks_per_s": 1000.0, "peak_rss_mb": 7.5}
        large = {"ticks_per_s": 900.0, "peak_rss_mb": 7.7}
        figures = bench.arena_figures(small, large)
        self.assertEqual(figures["arena_1e6_rss_mb"], 7.7)
        self.assertEqual(figures["arena_1e6_vs_240"], 0.9)
        self.assertIsNone(bench.arena_figures(None, large)["arena_1e6_vs_240"])
        doc = sample_document()
        rss = "world alone, 10^6 m arena, 10 robots, 120 boxes < 50 MB"
        speed = "10^6 m arena ticks/s within 20% of the 240 m arena's"
        self.assertIsNone({n: m for n, _, m in bench.evaluate_targets(doc)}[rss])
        doc.update(figures)
        results = {n: m for n, _, m in bench.evaluate_targets(doc)}
        self.assertTrue(results[rss])
        self.assertTrue(results[speed])
        doc["arena_1e6_vs_240"] = 0.79
        doc["arena_1e6_rss_mb"] = 300.0
        results = {n: m for n, _, m in bench.evaluate_targets(doc)}
        self.assertFalse(results[rss])
        self.assertFalse(results[speed])
        self.assertIn("sparse world", "\n".join(bench.format_report(doc)))

    def test_thread_figures_are_both_rtfs_and_the_speedup(self):
        figures = bench.threads_figures({"rtf": 2.0}, {"rtf": 3.5})
        self.assertEqual(figures, {"world_alone_1000_rtf_1_thread": 2.0,
                                   "world_alone_1000_rtf_2_threads": 3.5,
                                   "world_alone_1000_threads_speedup": 1.75})
        doc = sample_document()
        doc.update(figures)
        name = "world alone N=1000, 2 threads >= 4x real time"
        self.assertFalse({n: m for n, _, m in bench.evaluate_targets(doc)}[name])
        doc["world_alone_1000_rtf_2_threads"] = 4.0
        self.assertTrue({n: m for n, _, m in bench.evaluate_targets(doc)}[name])
        self.assertIn("speed-up 1.75", "\n".join(bench.format_report(doc)))

    def test_report_puts_each_figure_next_to_its_baseline(self):
        text = "\n".join(bench.format_report(sample_document()))
        self.assertIn("bare ticks/s", text)
        self.assertIn("of floor", text)
        self.assertIn("NOT MET renderer", text)
        self.assertIn("met     world at N=1000 < 200 MB", text)

    def test_plot_curves_are_the_measured_series(self):
        labels = [c[0] for c in bench_plot.curves(sample_document())]
        self.assertEqual(labels, ["bare ODE loop", "world alone", "lockstep over LCM"])
        for _, _, good, _ in bench_plot.curves(sample_document()):
            self.assertTrue(good)
            self.assertEqual(good, sorted(good))

    def test_plot_shows_the_one_port_curve_only_when_lanes_were_measured(self):
        doc = sample_document()
        doc["lockstep_one_port"] = [{"agents": n, "ticks_per_s": 900.0 / n} for n in (1, 10)]
        self.assertNotIn("lockstep, one port", [c[0] for c in bench_plot.curves(doc)])
        doc["lockstep_lanes"] = "launcher default (--lanes auto)"
        one_port = [c for c in bench_plot.curves(doc) if c[0] == "lockstep, one port"]
        self.assertEqual(one_port[0][2], [(1, 900.0), (10, 90.0)])

    def test_runs_that_lost_agents_are_drawn_apart(self):
        doc = sample_document()
        doc["lockstep"] = [{"agents": 1, "ticks_per_s": 500.0},
                           {"agents": 10, "ticks_per_s": 50.0, "lost_agents": 2}]
        lockstep = [c for c in bench_plot.curves(doc) if c[0] == "lockstep over LCM"][0]
        self.assertEqual((lockstep[2], lockstep[3]), ([(1, 500.0)], [(10, 50.0)]))

    def test_plot_is_a_real_png_even_of_an_empty_document(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = Path(tmp) / "scaling.png"
            bench_plot.write_plot(sample_document(), path)
            pyenv_support.assert_png(self, path, min_width=600)
            bench_plot.write_plot(bench.make_document("m", "d", None, [], [], {}, {}), path)
            pyenv_support.assert_png(self, path, min_width=600)


class RealQuickBench(unittest.TestCase):
    """One `tools/fleet bench --quick` shared by the checks below."""

    @classmethod
    def setUpClass(cls):
        missing = missing_prerequisites()
        if missing:
            raise unittest.SkipTest("not built: " + ", ".join(missing))
        cls.tmp = Path(tempfile.mkdtemp(prefix="fleet-bench-test-"))
        cls.out = cls.tmp / "out"
        env = dict(os.environ, FLEET_BUILD_DIR=str(BUILD))
        cls.result = subprocess.run(
            [sys.executable, str(FLEET), "bench", "--quick", "--out", str(cls.out)], env=env,
            stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
            text=True, timeout=QUICK_TIMEOUT_S, check=False)
        path = cls.out / "bench.json"
        cls.doc = json.loads(path.read_text()) if path.exists() else None

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def assert_positive(self, value, what):
        self.assertIsInstance(value, (int, float), what)
        self.assertTrue(value > 0 and math.isfinite(value), f"{what} = {value!r}")

    def test_quick_bench_succeeds_and_prints_the_targets(self):
        output = self.result.stdout + self.result.stderr
        self.assertEqual(self.result.returncode, 0, output)
        self.assertIn("targets:", self.result.stdout)
        self.assertIn("bare ticks/s", self.result.stdout)
        self.assertIn("of floor", self.result.stdout)

    def test_bench_json_has_every_contract_key_with_positive_figures(self):
        doc = self.doc
        self.assertIsNotNone(doc, self.result.stderr)
        self.assertTrue(doc["machine"] and doc["date"])
        self.assert_positive(doc["lcm_pingpong_per_s"], "lcm_pingpong_per_s")
        self.assertEqual([r["robots"] for r in doc["world_alone"]], [1, 10, 100])
        for row in doc["world_alone"]:
            for key in ("ticks_per_s", "rtf", "bare_ode_ticks_per_s", "overhead"):
                self.assert_positive(row[key], f"world_alone[{row['robots']}].{key}")
        self.assertEqual([r["agents"] for r in doc["lockstep"]], [1, 10])
        for row in doc["lockstep"]:
            for key in ("ticks_per_s", "rtf", "p50_ms", "p99_ms"):
                self.assert_positive(row[key], f"lockstep[{row['agents']}].{key}")
        for key in ("fps_raw", "fps_encoded"):
            self.assert_positive(doc["render"][key], f"render.{key}")
        for key in ("pedestrians_1000_rtf", "pedestrians_1000_vs_blind"):
            self.assert_positive(self.doc[key], key)
        for key in ("arena_1e6_rss_mb", "arena_1e6_vs_240", "world_alone_1000_rtf_1_thread",
                    "world_alone_1000_rtf_2_threads"):
            self.assert_positive(self.doc[key], key)
        for key in ("world_rss_mb_1000", "agent_rss_mb"):
            self.assert_positive(doc["memory"][key], f"memory.{key}")
        self.assert_positive(doc["log_bytes_per_tick"], "log_bytes_per_tick")
        self.assertLess(doc["log_bytes_per_tick"], 10700, "the statics are no longer in every frame")
        # the 1000-robot rows are the full bench's only
        self.assertIsNone(doc["lockstep_1000_batched_rtf"])
        self.assertIsNone(doc["lockstep_1000_processes_rtf"])

    def test_figures_are_consistent_with_each_other(self):
        for row in self.doc["world_alone"]:
            self.assertAlmostEqual(row["rtf"], row["ticks_per_s"] / 60.0, delta=row["rtf"] * 0.01)
            self.assertAlmostEqual(row["overhead"],
                                   row["bare_ode_ticks_per_s"] / row["ticks_per_s"],
                                   delta=row["overhead"] * 0.01)
        for row in self.doc["lockstep"]:
            self.assertLessEqual(row["p50_ms"], row["p99_ms"])

    def test_scaling_plot_is_written(self):
        pyenv_support.assert_png(self, self.out / "scaling.png", min_width=600)

    def test_no_process_outlives_the_bench(self):
        self.assertEqual(processes_mentioning(str(self.out)), [])


class BadInput(unittest.TestCase):

    def test_unknown_flag_and_unusable_out_dir_exit_2(self):
        for args in (["--bogus"], ["--out", "/proc/no-such-dir/bench"]):
            result = subprocess.run([sys.executable, str(FLEET), "bench", *args],
                                    stdin=subprocess.DEVNULL, capture_output=True, text=True,
                                    timeout=60, check=False)
            self.assertEqual(result.returncode, 2, args)
            self.assertEqual(len(result.stderr.strip().splitlines()[-1:]), 1)


if __name__ == "__main__":
    main_skipping_when(missing_prerequisites())
