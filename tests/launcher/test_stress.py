"""`tools/fleet stress`: the pure sweep parts (plan, rows, table, CSV, PNG) and whole sweeps
against the fake world and agents."""

import csv
import io
import signal
import struct
import unittest
import zlib

from launcher_support import LauncherTestCase, processes_mentioning
from fleetlib import png, stress


def decode_png(data):
    """(width, height, rows of RGB bytes) of an 8-bit RGB PNG with filter 0 rows."""
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    pos, idat, width, height = 8, b"", 0, 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        crc = struct.unpack(">I", data[pos + 8 + length:pos + 12 + length])[0]
        assert crc == zlib.crc32(kind + body) & 0xFFFFFFFF
        if kind == b"IHDR":
            width, height = struct.unpack(">II", body[:8])
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw = zlib.decompress(idat)
    stride = width * 3 + 1
    return width, height, [raw[y * stride + 1:(y + 1) * stride] for y in range(height)]


ROBOT = {"status": "reached", "reached_goal": True, "time_to_goal_s": 10.0,
         "path_length_m": 30.0, "straight_line_m": 20.0, "min_clearance_m": 0.5,
         "collisions": {"static": 1, "moving": 2, "robot": 0}, "missed_deadlines": 1}


class SweepParts(unittest.TestCase):

    def test_count_lists(self):
        self.assertEqual(stress.parse_count_list("8, 2,4,2", "--agents", 1), [2, 4, 8])
        with self.assertRaisesRegex(ValueError, "--agents '0,2': every value must be >= 1"):
            stress.parse_count_list("0,2", "--agents", 1)
        with self.assertRaisesRegex(ValueError, "--moving 'a': expected a comma-separated"):
            stress.parse_count_list("a", "--moving", 0)

    def test_plan_covers_every_combination_once(self):
        plan = stress.plan_runs([1, 2], [0, 5, 10], 3)
        self.assertEqual(len(plan), 18)
        self.assertEqual(len(set(plan)), 18)
        self.assertEqual(plan[0], (1, 0, 1))
        self.assertEqual(stress.run_name(2, 10, 3), "a2_m10_s3")

    def test_generated_scenario_names_its_counts(self):
        text = stress.scenario_yaml(25, 90)
        self.assertIn("count: 25\n", text)
        self.assertIn("max_time_s: 90\n", text)
        self.assertIn("name: stress_m25\n", text)

    def test_result_row_from_a_summary(self):
        summary = {"outcome": "timeout", "ticks": 60, "sim_time_s": 1.0, "wall_time_s": 0.1,
                   "real_time_factor": 10.0,
                   "robots": [dict(ROBOT, id=0),
                              dict(ROBOT, id=1, reached_goal=False, status="stuck",
                                   time_to_goal_s=None, min_clearance_m=0.1)]}
        row = stress.result_row(2, 5, 1, 0, summary, "d")
        self.assertEqual((row["robots"], row["reached"], row["success_rate"]), (2, 1, 0.5))
        self.assertEqual(row["mean_time_to_goal_s"], 10.0)
        self.assertEqual(row["mean_path_ratio"], 1.5)
        self.assertEqual(row["min_clearance_m"], 0.1)
        self.assertEqual((row["collisions_static"], row["collisions_moving"]), (2, 4))
        self.assertEqual((row["missed_deadlines"], row["stuck"]), (2, 1))
        empty = stress.result_row(2, 5, 2, 1, None, "d")
        self.assertEqual((empty["outcome"], empty["robots"], empty["success_rate"]),
                         ("none", 0, 0.0))

    def test_csv_and_aggregate_and_table(self):
        summary = {"outcome": "all_reached", "robots": [dict(ROBOT, id=0)],
                   "real_time_factor": 20.0}
        rows = [stress.result_row(1, 0, 1, 0, summary, "a"),
                stress.result_row(1, 0, 2, 1, None, "b")]
        parsed = list(csv.DictReader(io.StringIO(stress.csv_text(rows))))
        self.assertEqual(list(parsed[0]), stress.CSV_FIELDS)
        self.assertEqual((parsed[0]["success_rate"], parsed[1]["outcome"]), ("1", "none"))
        cells = stress.aggregate(rows)
        cell = cells[(1, 0)]
        self.assertEqual((cell["runs"], cell["failed_runs"], cell["success_rate"]), (2, 1, 1.0))
        self.assertEqual(cell["collisions_per_run"], 1.5)
        table = stress.format_table(cells)
        self.assertEqual(table[1].split(), ["1", "0", "2", "1", "100%", "10.0", "1.5", "0.50",
                                            "20.0"])

    def test_plot_colours_cells_by_success(self):
        good = {"runs": 1, "failed_runs": 0, "success_rate": 1.0, "collisions_per_run": 0.0}
        bad = dict(good, success_rate=0.0)
        canvas = stress.plot({(1, 0): good, (1, 10): bad}, [1], [0, 10])
        width, height, rows = decode_png(canvas.to_png())
        self.assertEqual((width, height), (canvas.width, canvas.height))
        # Cell corners (inside the 2 px gap, away from the text).
        top, left, cell_w = 80, 110, 110
        green = tuple(rows[top + 5][(left + 5) * 3:(left + 5) * 3 + 3])
        red = tuple(rows[top + 5][(left + cell_w + 5) * 3:(left + cell_w + 5) * 3 + 3])
        self.assertEqual(green, (50, 200, 60))
        self.assertEqual(red, (220, 60, 60))

    def test_png_round_trip_and_text_ink(self):
        canvas = png.Canvas(40, 20)
        canvas.text(1, 1, "8", color=(0, 0, 255))
        self.assertEqual(canvas.pixel(3, 1), (0, 0, 255))  # top bar of the 8, 2 px per dot
        self.assertEqual(canvas.pixel(0, 0), (255, 255, 255))
        width, height, rows = decode_png(canvas.to_png())
        self.assertEqual((width, height), (40, 20))
        self.assertEqual(tuple(rows[1][9:12]), (0, 0, 255))
        with self.assertRaisesRegex(ValueError, "expected 12 bytes"):
            png.encode_png(2, 2, b"\0" * 11)


class SweepsWithFakes(LauncherTestCase):

    def test_sweep_writes_results_table_and_plot(self):
        out = self.tmp / "stress"
        result = self.fleet("stress", "--agents", "1,3", "--moving", "0,5", "--seeds", "2",
                            "--out", str(out), timeout=300)
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
        rows = list(csv.DictReader((out / "results.csv").open()))
        self.assertEqual(len(rows), 8)
        self.assertEqual({(r["agents"], r["moving"], r["seed"]) for r in rows},
                         {(a, m, s) for a in "13" for m in "05" for s in "12"})
        self.assertTrue(all(r["outcome"] == "all_reached" for r in rows))
        self.assertEqual({r["robots"] for r in rows if r["agents"] == "3"}, {"3"})
        table = [line.split() for line in result.stdout.splitlines()]
        self.assertIn(["3", "5", "2", "0", "100%", "9.5", "9.0", "0.75", "20.0"], table)
        decode_png((out / "stress.png").read_bytes())
        scenario = (out / "scenarios" / "stress_m5.yaml").read_text()
        self.assertIn("count: 5", scenario)
        launched = self.recorded("sim")  # the last run's world
        self.assertIn("--seed", launched)

    def test_failed_runs_fail_the_sweep(self):
        result = self.fleet("stress", "--agents", "1", "--moving", "0", "--seeds", "2",
                            "--out", str(self.tmp / "stress"), FAKE_SIM="abort")
        self.assertEqual(result.returncode, 1)
        self.assertIn("2 of 2 runs did not complete", result.stderr)

    def test_bad_input_starts_nothing(self):
        for args, message in ((["--agents", "0"], "every value must be >= 1"),
                              (["--moving", "x"], "expected a comma-separated list"),
                              (["--seeds", "0"], "must be >= 1")):
            with self.subTest(args=args):
                result = self.fleet("stress", *args, "--out", str(self.tmp / "s"))
                self.assertEqual(result.returncode, 2)
                self.assertIn(message, result.stderr)
        result = self.fleet("stress", "--out", str(self.tmp / "s"), FAKE_SIM_CHECK="bad")
        self.assertEqual(result.returncode, 2)
        self.assertEqual(self.recorded_pids(), [])

    def test_sigint_stops_every_run(self):
        out = self.tmp / "stress"
        launcher = self.start_fleet("stress", "--agents", "1", "--moving", "0", "--seeds", "4",
                                    "--jobs", "2", "--out", str(out), FAKE_SIM="hang")
        self.wait_for(lambda: len(list(out.glob("runs/*/logs/sim.log"))) == 2, "2 runs")
        self.wait_for(lambda: len(self.recorded_pids()) >= 2, "their processes")
        launcher.send_signal(signal.SIGINT)
        stdout, stderr = launcher.communicate(timeout=120)
        self.assertEqual(launcher.returncode, 130, stdout + stderr)
        self.assertIn("SIGINT received: stopping 2 run(s)", stdout)
        self.assertEqual(processes_mentioning(str(self.tmp)), [])


if __name__ == "__main__":
    unittest.main()
