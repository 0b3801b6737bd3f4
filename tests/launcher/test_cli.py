"""tools/fleet's command line: help for every command; usage errors exit 2 before anything
starts."""

import unittest

from launcher_support import LauncherTestCase

COMMANDS = ["setup", "demo", "test", "run", "render", "scenarios", "stress", "bench", "export",
            "spy"]


class Help(LauncherTestCase):

    def test_overview_names_every_command(self):
        result = self.fleet("--help")
        self.assertEqual(result.returncode, 0)
        for command in COMMANDS:
            self.assertIn(f"\n  {command} ", result.stdout)

    def test_every_command_has_help(self):
        for command in COMMANDS:
            with self.subTest(command=command):
                result = self.fleet(command, "--help")
                self.assertEqual(result.returncode, 0, result.stderr)
                self.assertIn(f"tools/fleet {command}", result.stdout)
        self.assertIsNone(self.recorded("sim"), "help must not start a run")
        self.assertEqual(self.recorded("render"), ["--help"])  # render's help is fleet-render's

    def test_no_command_and_unknown_command(self):
        self.assertEqual(self.fleet().returncode, 2)
        result = self.fleet("frobnicate")
        self.assertEqual(result.returncode, 2)
        self.assertIn("unknown command 'frobnicate'", result.stderr)


class UsageErrors(LauncherTestCase):

    def assert_usage_error(self, args, message, **fake):
        result = self.fleet(*args, **fake)
        self.assertEqual(result.returncode, 2, result.stdout + result.stderr)
        self.assertIn(message, result.stderr)
        self.assertEqual(self.recorded_pids(), [], "nothing may start on bad input")

    def test_bad_run_arguments(self):
        cases = [
            (["run"], "required: SCENARIO"),
            (self.run_args("--agents", "0"), "--agents: expected a positive integer"),
            (self.run_args("--seed", "-1"), "--seed: expected an integer >= 0"),
            (self.run_args("--max-time", "nan"), "--max-time: expected a positive number"),
            (self.run_args("--mode", "fast"), "invalid choice: 'fast'"),
            (self.run_args("--param", "k"), "--param 'k': expected NAME=VALUE"),
            (self.run_args("--run-id", "xyz"), "--run-id: expected hex characters"),
            (self.run_args("--agents-only"), "--agents-only needs the world's --lcm-url"),
            (self.run_args("--agents-only", "--world-only"), "exclude each other"),
            (self.run_args("--lcm-url", "memq://"), "in-process only"),
            (["run", "no_such_scenario"], "scenario 'no_such_scenario' not found"),
            (["run", "missing/file.yaml"], "scenario file 'missing/file.yaml' not found"),
        ]
        for args, message in cases:
            with self.subTest(args=args):
                self.assert_usage_error(args, message)

    def test_missing_executables_say_how_to_build(self):
        (self.build / "sim" / "fleet-sim").unlink()
        self.assert_usage_error(self.run_args(), "fleet-sim is not built")

    def test_missing_renderer_is_reported_before_the_run(self):
        (self.build / "tools" / "render" / "fleet-render").unlink()
        self.assert_usage_error(self.run_args("--video"), "fleet-render is not built")
        self.assert_usage_error(["render", "x.lcmlog"], "fleet-render is not built")

    def test_commands_without_arguments_refuse_them(self):
        for command in ("demo", "scenarios"):
            with self.subTest(command=command):
                self.assert_usage_error([command, "extra"], "takes no arguments")
        self.assert_usage_error(["setup", "extra"], "setup takes only --java")


class Passthrough(LauncherTestCase):

    def test_render_passes_every_argument(self):
        result = self.fleet("render", "a.lcmlog", "--out", "v.mp4", "--fps", "24", "--view",
                            "orbit")
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual(self.recorded("render"),
                         ["a.lcmlog", "--out", "v.mp4", "--fps", "24", "--view", "orbit"])

    def test_scenarios_formats_the_worlds_listing(self):
        result = self.fleet("scenarios")
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual(result.stdout.splitlines(),
                         ["scenario  description", "empty     An empty arena, one robot",
                          "u_shape   A U-shaped trap in front of the goal"])


if __name__ == "__main__":
    unittest.main()
