"""`tools/fleet run` against fake world / agent / render executables, and a fake logger:
arguments handed to each process, outputs, exit codes, and that no process outlives a run."""

import re
import signal
import unittest

from launcher_support import LauncherTestCase, pid_alive, processes_mentioning


class RunCompletes(LauncherTestCase):

    def test_complete_run_writes_log_summary_and_table_and_exits_0(self):
        result = self.fleet(*self.run_args("--agents", "3", "--seed", "7", "--param", "k=20",
                                           "--param", "v_max_mps=4", "--controller", "fleet"))
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
        self.assertGreater((self.out / "run.lcmlog").stat().st_size, 0)
        self.assertTrue((self.out / "summary.json").is_file())
        self.assertIn("status tick=180", (self.out / "logs" / "sim.log").read_text())
        for name in ("logger", "agent-0", "agent-1", "agent-2"):
            self.assertTrue((self.out / "logs" / f"{name}.log").is_file(), name)
        table = [line.split() for line in result.stdout.splitlines()]
        self.assertIn(["0", "reached", "yes", "8.5", "21.2", "20.0", "0.75", "0/1/2", "0/0/1", "0"],
                      table)
        self.assertIn(["2", "reached", "yes", "10.5", "21.2", "20.0", "0.75", "0/1/2", "0/0/1",
                       "0"], table)
        self.assertIn("outcome all_reached", result.stdout)
        self.assertIn("reached 3/3", result.stdout)
        self.assert_nothing_left(self.sim_url())

    def test_world_and_agents_share_url_and_run_id_and_get_their_flags(self):
        result = self.fleet(*self.run_args("--agents", "2", "--seed", "7", "--mode", "realtime",
                                           "--max-time", "12.5", "--param", "k=20",
                                           "--controller", "fleet"))
        self.assertEqual(result.returncode, 0, result.stderr)
        sim = self.recorded("sim")
        url = sim[sim.index("--lcm-url") + 1]
        run_id = sim[sim.index("--run-id") + 1]
        self.assertRegex(url, r"^udpm://239\.255\.76\.67:\d+\?ttl=0&recv_buf_size=8388608$")
        port = int(re.search(r":(\d+)\?", url).group(1))
        self.assertTrue(10000 <= port < 28000)
        self.assertRegex(run_id, r"^[0-9a-f]{12}$")
        for flag, value in (("--scenario", str(self.scenario)), ("--agents", "2"),
                            ("--seed", "7"), ("--mode", "realtime"), ("--max-time", "12.5"),
                            ("--controller", "fleet"),
                            ("--summary", str(self.out / "summary.json"))):
            self.assertEqual(sim[sim.index(flag) + 1], value, flag)
        for robot_id in (0, 1):
            agent = self.recorded(f"agent-{robot_id}")
            self.assertEqual(agent[agent.index("--id") + 1], str(robot_id))
            self.assertEqual(agent[agent.index("--lcm-url") + 1], url)
            self.assertEqual(agent[agent.index("--run-id") + 1], run_id)
            self.assertEqual(agent[agent.index("--controller") + 1], "fleet")
            self.assertEqual(agent[agent.index("--param") + 1], "k=20")
        self.assertIsNone(self.recorded("agent-2"))

    def test_scenario_defaults_are_not_overridden(self):
        result = self.fleet(*self.run_args())
        self.assertEqual(result.returncode, 0, result.stderr)
        sim = self.recorded("sim")
        self.assertEqual(sim[sim.index("--agents") + 1], "2")  # from fleet-sim --check
        for flag in ("--seed", "--mode", "--max-time", "--controller"):
            self.assertNotIn(flag, sim)

    def test_given_lcm_url_and_run_id_are_used(self):
        url = "udpm://239.255.76.67:31999?ttl=0"
        result = self.fleet(*self.run_args("--lcm-url", url, "--run-id", "00112233aabb"))
        self.assertEqual(result.returncode, 0, result.stderr)
        agent = self.recorded("agent-1")
        # The user's group and port, with the receive buffer the recorder needs added.
        self.assertEqual(agent[agent.index("--lcm-url") + 1], url + "&recv_buf_size=8388608")
        self.assertEqual(agent[agent.index("--run-id") + 1], "00112233aabb")

    def test_video_renders_after_the_run(self):
        result = self.fleet(*self.run_args("--video"))
        self.assertEqual(result.returncode, 0, result.stderr)
        render = self.recorded("render")
        self.assertEqual(render, [str(self.out / "run.lcmlog"), "--out",
                                  str(self.out / "video.mp4"), "--paths",
                                  str(self.out / "paths.png"), "--speed", "1"])
        self.assertTrue((self.out / "video.mp4").is_file())

    def test_stale_summary_of_an_earlier_run_is_not_reported(self):
        (self.out).mkdir()
        (self.out / "summary.json").write_text('{"outcome": "all_reached", "robots": []}')
        result = self.fleet(*self.run_args(), FAKE_SIM="nosummary")
        self.assertEqual(result.returncode, 1)
        self.assertIn("no summary was written", result.stdout + result.stderr)


class RunRefusesBadInput(LauncherTestCase):

    def test_check_error_is_printed_and_nothing_is_started(self):
        result = self.fleet(*self.run_args(), FAKE_SIM_CHECK="bad")
        self.assertEqual(result.returncode, 2)
        self.assertIn("fake.yaml:3: robots[0].goal: goal (3, 4) lies inside static box 7",
                      result.stderr)
        self.assertEqual(self.recorded_pids(), [])
        self.assertFalse(self.out.exists())

    def test_external_id_out_of_range(self):
        result = self.fleet(*self.run_args("--external", "5"))
        self.assertEqual(result.returncode, 2)
        self.assertIn("--external 5: robot ids are 0..1", result.stderr)
        self.assertEqual(self.recorded_pids(), [])

    def test_world_refusing_its_input_at_start_exits_2(self):
        result = self.fleet(*self.run_args(), FAKE_SIM="badinput")
        self.assertEqual(result.returncode, 2, result.stdout)
        self.assert_nothing_left(self.sim_url())


class RunFailures(LauncherTestCase):

    def test_aborted_run_exits_1_and_still_prints_the_table(self):
        result = self.fleet(*self.run_args(), FAKE_SIM="abort")
        self.assertEqual(result.returncode, 1)
        self.assertIn("outcome aborted", result.stdout)
        self.assertIn("world aborted the run", result.stderr)
        self.assertIn("sim: error: world aborted", result.stdout)
        self.assert_nothing_left(self.sim_url())

    def test_crashed_agent_tears_everything_down(self):
        result = self.fleet(*self.run_args("--agents", "3"), FAKE_SIM="hang", FAKE_AGENT="crash",
                            FAKE_AGENT_IDS="1")
        self.assertEqual(result.returncode, 1)
        self.assertIn("agent-1 died early (exit 3)", result.stderr)
        # The world was stopped with SIGINT and wrote its aborted summary.
        self.assertIn("outcome aborted", result.stdout)
        self.assert_nothing_left(self.sim_url())

    def test_crashed_world_is_reported(self):
        result = self.fleet(*self.run_args(), FAKE_SIM="crash")
        self.assertEqual(result.returncode, 1)
        self.assertIn("world crashed (killed by SIGABRT)", result.stderr)
        self.assertIn("no summary was written", result.stdout)
        self.assert_nothing_left(self.sim_url())

    def test_overall_timeout_stops_a_hanging_world(self):
        result = self.fleet(*self.run_args("--timeout", "1"), FAKE_SIM="hang")
        self.assertEqual(result.returncode, 1)
        self.assertIn("overall timeout (1 s wall clock)", result.stderr)
        self.assert_nothing_left(self.sim_url())

    def test_agent_that_ignores_stop_is_stopped_with_a_warning(self):
        result = self.fleet(*self.run_args(), FAKE_AGENT="deaf", FAKE_AGENT_IDS="0")
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("warning: agent-0 ignored the world's STOP", result.stdout)
        self.assert_nothing_left(self.sim_url())

    def test_agent_that_ignores_signals_is_killed_and_fails_the_run(self):
        result = self.fleet(*self.run_args(), FAKE_AGENT="stubborn", FAKE_AGENT_IDS="1")
        self.assertEqual(result.returncode, 1)
        self.assertIn("agent-1 did not stop (killed by SIGKILL after SIGINT/SIGTERM/SIGKILL)",
                      result.stderr)
        self.assert_nothing_left(self.sim_url())


class RunStopsOnSignals(LauncherTestCase):

    def start_hanging_run(self, **fake):
        launcher = self.start_fleet(*self.run_args("--agents", "2"), FAKE_SIM="hang", **fake)
        self.wait_for(lambda: len(self.recorded_pids()) == 3, "world and 2 agents to start")
        log = self.out / "logs" / "sim.log"
        self.wait_for(lambda: log.exists() and "status" in log.read_text(), "a status line")
        return launcher

    def test_sigint_tears_every_child_down_and_keeps_log_and_summary(self):
        launcher = self.start_hanging_run()
        url = self.sim_url()
        launcher.send_signal(signal.SIGINT)
        stdout, stderr = launcher.communicate(timeout=60)
        self.assertEqual(launcher.returncode, 130, stderr)
        self.assertIn("SIGINT received: stopping every process", stdout)
        self.assertIn("outcome aborted", stdout)
        self.assertGreater((self.out / "run.lcmlog").stat().st_size, 0)
        self.assert_nothing_left(url)

    def test_sigterm_with_a_world_that_ignores_signals_still_leaves_nothing(self):
        launcher = self.start_fleet(*self.run_args(), FAKE_SIM="stubborn")
        self.wait_for(lambda: len(self.recorded_pids()) == 3, "world and 2 agents to start")
        url = self.sim_url()
        launcher.send_signal(signal.SIGTERM)
        _, stderr = launcher.communicate(timeout=60)
        self.assertEqual(launcher.returncode, 128 + signal.SIGTERM, stderr)
        self.assert_nothing_left(url)

    def test_killed_launcher_takes_its_children_along(self):
        launcher = self.start_hanging_run()
        url = self.sim_url()
        launcher.kill()
        launcher.communicate()
        # The kernel delivers SIGTERM to each child (PR_SET_PDEATHSIG); wait for them to go.
        self.wait_for(lambda: not any(map(pid_alive, self.recorded_pids())), "children to exit")
        self.wait_for(lambda: not processes_mentioning(url), "the logger to exit")


class RunSplit(LauncherTestCase):

    def test_world_only_starts_no_agent_and_prints_the_agents_command(self):
        launcher = self.start_fleet(*self.run_args("--world-only"), FAKE_SIM="hang")
        self.wait_for(lambda: self.recorded("sim") is not None, "the world to start")
        url = self.sim_url()
        launcher.send_signal(signal.SIGINT)
        stdout, _ = launcher.communicate(timeout=60)
        self.assertEqual([p.name for p in self.rec.glob("agent-*")], [])
        self.assertIn("--agents-only --agents 2 --lcm-url", stdout)
        self.assertIn(url, stdout.replace("'", ""))
        self.assert_nothing_left(url)

    def test_agents_only_starts_agents_without_run_id(self):
        url = "udpm://239.255.76.67:31998?ttl=0"
        launcher = self.start_fleet(*self.run_args("--agents-only", "--lcm-url", url,
                                                   "--agents", "2"))
        self.wait_for(lambda: len(self.recorded_pids()) == 2, "2 agents to start")
        (self.rec / "stop").touch()  # the fake world's STOP
        stdout, stderr = launcher.communicate(timeout=60)
        self.assertEqual(launcher.returncode, 0, stdout + stderr)
        self.assertIsNone(self.recorded("sim"))
        for robot_id in (0, 1):
            self.assertNotIn("--run-id", self.recorded(f"agent-{robot_id}"))
        self.assertFalse((self.out / "run.lcmlog").exists())
        self.assert_nothing_left(url)

    def test_external_ids_are_skipped_and_their_command_printed(self):
        launcher = self.start_fleet(*self.run_args("--agents", "3", "--external", "1"),
                                    FAKE_SIM="hang")
        self.wait_for(lambda: len(self.recorded_pids()) == 3, "world and agents 0 and 2")
        url = self.sim_url()
        launcher.send_signal(signal.SIGINT)
        stdout, _ = launcher.communicate(timeout=60)
        self.assertIsNone(self.recorded("agent-1"))
        self.assertIsNotNone(self.recorded("agent-2"))
        self.assertIn("robot 1 is external: start its agent with:", stdout)
        self.assertRegex(stdout, r"fleet-agent --id 1 --lcm-url \S+ --run-id [0-9a-f]{12}")
        self.assert_nothing_left(url)

    def test_inproc_hands_the_agents_flags_to_the_world_and_starts_no_agent(self):
        result = self.fleet(*self.run_args("--agents", "2", "--inproc", "--controller", "orca",
                                           "--param", "k=20"))
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
        sim = self.recorded("sim")
        self.assertIn("--inproc", sim)
        self.assertEqual(sim[sim.index("--agent-controller") + 1], "orca")
        self.assertEqual(sim[sim.index("--param") + 1], "k=20")
        self.assertEqual([p.name for p in self.rec.glob("agent-*")], [])
        self.assert_nothing_left(self.sim_url())

    def test_inproc_with_external_agents_is_a_usage_error(self):
        result = self.fleet(*self.run_args("--inproc", "--external", "0"))
        self.assertEqual(result.returncode, 2)
        self.assertIn("--inproc runs every agent inside the world", result.stderr)
        self.assertIsNone(self.recorded("sim"))


if __name__ == "__main__":
    unittest.main()
