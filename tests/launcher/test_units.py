"""The launcher's pure parts: summary table, LCM URLs and run ids, status line, check output,
dpkg parsing, build failure excerpt, scenario listing."""

import io
import random
import subprocess
import tempfile
import unittest
from datetime import datetime
from pathlib import Path

import launcher_support  # noqa: F401 (puts tools/ on sys.path)
from fleetlib import lcm_util, run_cmd, scenarios_cmd, setup_cmd, summary
from fleetlib.display import StatusLine
from fleetlib.errors import FleetError
from fleetlib.paths import Paths

SUMMARY = {
    "scenario": "u_shape", "seed": 1, "mode": "lockstep", "run_id": "abc", "controller": "thesis",
    "ticks": 1234, "sim_time_s": 20.57, "wall_time_s": 1.21, "real_time_factor": 17.0,
    "outcome": "timeout",
    "robots": [
        {"id": 0, "status": "reached", "reached_goal": True, "time_to_goal_s": 18.2,
         "path_length_m": 40.1, "straight_line_m": 35.0, "min_clearance_m": 0.41,
         "collisions": {"static": 0, "moving": 1, "robot": 2},
         "collisions_at_fault": {"static": 0, "moving": 1, "robot": 1}, "missed_deadlines": 3},
        {"id": 1, "status": "stuck", "reached_goal": False, "time_to_goal_s": None,
         "path_length_m": 12.0, "straight_line_m": 35.0, "min_clearance_m": 0.05,
         "collisions": {"static": 4, "moving": 0, "robot": 0}, "missed_deadlines": 0},
    ],
}


class SummaryTable(unittest.TestCase):

    def test_one_line_per_robot_and_the_run_line(self):
        lines = summary.format_summary(SUMMARY)
        self.assertEqual(lines[0].split(), ["robot", "status", "goal", "t_goal_s", "path_m",
                                            "straight_m", "min_clear_m", "hits", "s/m/r",
                                            "at_fault", "s/m/r", "missed"])
        self.assertEqual(lines[1].split(),
                         ["0", "reached", "yes", "18.2", "40.1", "35.0", "0.41", "0/1/2", "0/1/1",
                          "3"])
        self.assertEqual(lines[2].split(),
                         ["1", "stuck", "no", "-", "12.0", "35.0", "0.05", "4/0/0", "-", "0"])
        self.assertEqual(lines[3], "scenario u_shape  seed 1  mode lockstep  controller thesis  "
                                   "outcome timeout  ticks 1234  sim 20.57 s  wall 1.21 s  "
                                   "rtf 17.0")
        self.assertEqual(lines[4], "reached 1/2")

    def test_columns_are_aligned(self):
        lines = summary.robot_table(SUMMARY)
        self.assertEqual(len({line.index("status") for line in lines[:1]}), 1)
        self.assertEqual(lines[1].index("reached"), lines[0].index("status"))
        self.assertEqual(lines[2].index("stuck"), lines[0].index("status"))

    def test_missing_fields_show_a_dash(self):
        lines = summary.format_summary({"robots": [{"id": 4}, "junk"]})
        self.assertEqual(lines[1].split(), ["4", "-", "-", "-", "-", "-", "-", "-", "-", "-"])
        self.assertEqual(len(lines), 4)  # the non-object robot is skipped
        self.assertIn("outcome -", lines[2])

    def test_load_summary_errors_say_why(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = Path(tmp) / "summary.json"
            with self.assertRaisesRegex(ValueError, "no summary was written"):
                summary.load_summary(path)
            path.write_text("{truncated")
            with self.assertRaisesRegex(ValueError, "unreadable"):
                summary.load_summary(path)
            path.write_text("[1, 2]")
            with self.assertRaisesRegex(ValueError, "not a JSON object"):
                summary.load_summary(path)


class LcmUrls(unittest.TestCase):

    def test_fresh_url_has_a_port_in_range_and_differs_per_seed(self):
        urls = {lcm_util.fresh_lcm_url(random.Random(seed)) for seed in range(50)}
        self.assertGreater(len(urls), 40)
        for url in urls:
            group, port, ttl = lcm_util.udpm_endpoint(url)
            self.assertEqual((group, ttl), ("239.255.76.67", 0))
            self.assertTrue(10000 <= port < 28000)
            self.assertTrue(url.endswith("?ttl=0&recv_buf_size=8388608"))

    def test_default_generator_differs_between_calls(self):
        self.assertGreater(len({lcm_util.fresh_lcm_url() for _ in range(20)}), 1)

    def test_run_id_is_12_hex_characters(self):
        ids = {lcm_util.new_run_id() for _ in range(20)}
        self.assertEqual(len(ids), 20)
        for run_id in ids:
            self.assertRegex(run_id, r"^[0-9a-f]{12}$")

    def test_endpoint_of_urls(self):
        self.assertEqual(lcm_util.udpm_endpoint("udpm://239.255.76.67:7667?ttl=1"),
                         ("239.255.76.67", 7667, 1))
        self.assertEqual(lcm_util.udpm_endpoint("udpm://"), ("239.255.76.67", 7667, 0))
        self.assertIsNone(lcm_util.udpm_endpoint("tcpq://localhost:7700"))

    def test_a_users_url_gets_the_receive_buffer_the_recorder_needs(self):
        self.assertEqual(lcm_util.with_receive_buffer("udpm://239.255.76.67:7700?ttl=1"),
                         "udpm://239.255.76.67:7700?ttl=1&recv_buf_size=8388608")
        self.assertEqual(lcm_util.with_receive_buffer("udpm://239.255.76.67:7700"),
                         "udpm://239.255.76.67:7700?recv_buf_size=8388608")
        kept = "udpm://239.255.76.67:7700?ttl=0&recv_buf_size=1048576"
        self.assertEqual(lcm_util.with_receive_buffer(kept), kept, "a size the user chose stays")
        self.assertEqual(lcm_util.with_receive_buffer("tcpq://localhost:7700"), "tcpq://localhost:7700")

    def test_bad_urls_are_refused_with_a_reason(self):
        for url, reason in (("239.255.76.67:7667", "bad LCM URL"), ("memq://", "in-process"),
                            ("udpm://239.255.76.67:70000", "port must be"),
                            ("udpm://239.255.76.67:x", "bad LCM URL")):
            with self.subTest(url=url), self.assertRaisesRegex(ValueError, reason):
                lcm_util.check_lcm_url(url)
        lcm_util.check_lcm_url("udpm://239.255.76.67:7667?ttl=0")


class FakeTty(io.StringIO):

    def isatty(self):
        return True


class StatusLines(unittest.TestCase):

    def test_tty_overwrites_one_line(self):
        stream = FakeTty()
        line = StatusLine(stream)
        line.update("tick=1")
        line.update("tick=2")
        line.message("agent lost")
        line.finish()
        text = stream.getvalue()
        self.assertTrue(text.startswith("\rtick=1\x1b[K\rtick=2\x1b[K"))
        self.assertIn("\r\x1b[Kagent lost\n\rtick=2\x1b[K", text)
        self.assertTrue(text.endswith("\n"))

    def test_pipe_prints_now_and_then_and_the_last_at_the_end(self):
        now = [0.0]
        stream = io.StringIO()
        line = StatusLine(stream, interval_s=5.0, clock=lambda: now[0])
        for tick in range(10):
            now[0] = tick * 1.0
            line.update(f"tick={tick}")
        line.finish()
        self.assertEqual(stream.getvalue().splitlines(), ["tick=0", "tick=5", "tick=9"])


class CheckOutput(unittest.TestCase):

    def test_key_values_are_parsed(self):
        self.assertEqual(run_cmd.parse_check_output("robots=4 max_time_s=120\nnoise\n"),
                         {"robots": "4", "max_time_s": "120"})

    def test_default_out_dir_is_unique(self):
        with tempfile.TemporaryDirectory() as tmp:
            now = datetime(2026, 1, 2, 3, 4, 5)
            first = run_cmd.default_out_dir(tmp, "u_shape", now)
            self.assertEqual(first.name, "u_shape-20260102-030405")
            first.mkdir()
            self.assertEqual(run_cmd.default_out_dir(tmp, "u_shape", now).name,
                             "u_shape-20260102-030405-2")


class ScenarioOverrides(unittest.TestCase):

    def test_run_flags_reach_the_world_as_its_own(self):
        from fleetlib import cli
        args = cli.make_run_parser().parse_args(["crowd", "--moving", "5", "--track-moving"])
        self.assertEqual(run_cmd.scenario_overrides(args), ["--moving", "5", "--track-moving"])
        beacons = cli.make_run_parser().parse_args(["swap_2", "--neighbours"])
        self.assertEqual(run_cmd.scenario_overrides(beacons), ["--neighbours"])
        plain = cli.make_run_parser().parse_args(["crowd"])
        self.assertEqual(run_cmd.scenario_overrides(plain), [])


class Setup(unittest.TestCase):

    def test_missing_packages_from_one_dpkg_query(self):
        calls = []

        def fake_run(argv, **_):
            calls.append(argv)
            out = ("cmake install ok installed\nlibode-dev:amd64 install ok installed\n"
                   "ffmpeg deinstall ok config-files\n")
            return subprocess.CompletedProcess(argv, 1, stdout=out)

        missing = setup_cmd.missing_packages(["cmake", "libode-dev", "ffmpeg", "ninja-build"],
                                             run=fake_run)
        self.assertEqual(missing, ["ffmpeg", "ninja-build"])
        self.assertEqual(len(calls), 1)
        self.assertEqual(calls[0][:3], ["dpkg-query", "-W", "-f=${Package} ${Status}\n"])

    def test_package_list_is_the_briefs(self):
        for name in ("build-essential", "liblcm-bin", "libosmesa6-dev", "ffmpeg", "python3",
                     "nlohmann-json3-dev", "libgmock-dev", "libcli11-dev", "iproute2"):
            self.assertIn(name, setup_cmd.PACKAGES)

    def test_failure_excerpt_starts_at_the_failed_step(self):
        lines = ["[1/3] ok", "FAILED: a.o", "a.cc:1: error: boom", "ninja: build stopped"]
        self.assertEqual(setup_cmd._failure_excerpt(lines), lines[1:])
        self.assertEqual(setup_cmd._failure_excerpt(["x"] * 100), ["x"] * 80)

    def test_is_configured_needs_cache_and_build_file(self):
        with tempfile.TemporaryDirectory() as tmp:
            build = Path(tmp)
            self.assertFalse(setup_cmd.is_configured(build))
            (build / "CMakeCache.txt").touch()
            self.assertFalse(setup_cmd.is_configured(build))
            (build / "build.ninja").touch()
            self.assertTrue(setup_cmd.is_configured(build))


class Scenarios(unittest.TestCase):

    def test_listing_is_parsed_and_aligned(self):
        entries = scenarios_cmd.parse_listing("empty\tAn open arena\nu_shape\tA trap\n\n")
        self.assertEqual(entries, [("empty", "An open arena"), ("u_shape", "A trap")])
        self.assertEqual(scenarios_cmd.format_table(entries),
                         ["scenario  description", "empty     An open arena",
                          "u_shape   A trap"])

    def test_names_resolve_to_files_and_unknown_ones_list_the_builtins(self):
        with tempfile.TemporaryDirectory() as tmp:
            root = Path(tmp)
            (root / "scenarios").mkdir()
            (root / "scenarios" / "empty.yaml").write_text("description: 'An open arena'\n")
            (root / "scenarios" / "swap_2.yaml").write_text("name: swap_2\n")
            paths = Paths(root, root / "build")
            self.assertEqual(paths.resolve_scenario("empty"), root / "scenarios" / "empty.yaml")
            self.assertEqual(scenarios_cmd.read_descriptions(paths),
                             [("empty", "An open arena"), ("swap_2", "")])
            with self.assertRaisesRegex(FleetError, "'nope' not found; built-in scenarios: "
                                                    "empty, swap_2"):
                paths.resolve_scenario("nope")
            with self.assertRaisesRegex(FleetError, "scenario file 'x/y.yaml' not found"):
                paths.resolve_scenario("x/y.yaml")


if __name__ == "__main__":
    unittest.main()
