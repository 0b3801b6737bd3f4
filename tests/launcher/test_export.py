"""`tools/fleet export LOG --mcap OUT`: the pure scene messages (tools/fleetlib/foxglove_scene.py)
on hand-made frames, bad input, and one short lockstep run of the real build tree exported and read
back with the `mcap` package's reader: topics, schema names and encodings, and message counts and
times against the FLEET_WORLD frames of the log (read with the `lcm` package's EventLog).

Needs lcm and mcap: run by build/pyenv's python (pyenv_support); the real run exits 77 (skipped
for ctest) while the executables are not built."""

import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path
from types import SimpleNamespace

import pyenv_support

pyenv_support.require_modules("lcm", "mcap")

from launcher_support import FLEET, ROOT, main_skipping_when, processes_mentioning  # noqa: E402
from fleetlib import export_cmd, foxglove_scene as scene  # noqa: E402

BUILD = pyenv_support.BUILD
NEEDED = [BUILD / "sim" / "fleet-sim", BUILD / "agent" / "fleet-agent",
          BUILD / "tools" / "logger" / "fleet-logger",
          BUILD / "lcmtypes" / "python" / "fleet" / "world_state_t.py",
          ROOT / "scenarios" / "crowd.yaml"]
ROBOTS = 2


def missing_prerequisites():
    return [str(p) for p in NEEDED if not p.exists()]


def body(kind, ident, x=0.0, y=0.0, yaw=0.0, half=(0.5, 0.5, 0.5)):
    return SimpleNamespace(id=ident, kind=kind, x_m=x, y_m=y, z_m=half[2], yaw_rad=yaw,
                           half_x_m=half[0], half_y_m=half[1], half_z_m=half[2])


def frame(utime=1_500_000, behavior=0):
    rays = [SimpleNamespace(angle_rad=0.0, max_range_m=6.0, range_m=2.5, hit_kind=1),
            SimpleNamespace(angle_rad=math.pi / 2, max_range_m=6.0, range_m=6.0, hit_kind=0)]
    robot = SimpleNamespace(robot_id=3, status=0, behavior=behavior, goal_x_m=4.0, goal_y_m=4.0,
                            speed_mps=0.75, active_rays_mask=0b01, rays=rays)
    return SimpleNamespace(
        utime=utime, tick=90, sim_time_s=utime * 1e-6, bodies=[
            body(scene.KIND_STATIC, 0, 10.0, 0.0), body(scene.KIND_MOVING, 0, 2.0, 2.0),
            body(scene.KIND_PEDESTRIAN, 0, -2.0, 2.0, half=(0.3, 0.3, 0.9)),
            body(scene.KIND_ROBOT, 3, 1.0, 1.0, yaw=math.pi / 2)],
        robots=[robot])


class SceneMessages(unittest.TestCase):

    def test_times_and_frames(self):
        self.assertEqual(scene.stamp(1_500_000), {"sec": 1, "nsec": 500_000_000})
        self.assertEqual(scene.log_time_ns(1_500_000), 1_500_000_000)
        q = scene.yaw_quaternion(math.pi / 2)
        self.assertAlmostEqual(q["z"], math.sqrt(0.5))
        self.assertAlmostEqual(q["w"], math.sqrt(0.5))
        tf = scene.transforms(frame())["transforms"]
        self.assertEqual([(t["parent_frame_id"], t["child_frame_id"]) for t in tf],
                         [("map", "base_link_3")])
        self.assertEqual(tf[0]["translation"], {"x": 1.0, "y": 1.0, "z": 0.5})

    def test_static_boxes_come_from_the_body_list_and_only_when_changed(self):
        boxes = scene.static_boxes(frame())
        self.assertEqual([b.kind for b in boxes], [scene.KIND_STATIC])
        self.assertEqual(scene.static_key(boxes), scene.static_key(scene.static_boxes(frame())))
        update = scene.static_update(0, boxes)
        self.assertEqual(update["deletions"][0]["type"], 1)  # replaces the previous scene
        cube = update["entities"][0]["cubes"][0]
        self.assertEqual(cube["size"], {"x": 1.0, "y": 1.0, "z": 1.0})
        self.assertEqual(scene.static_boxes(SimpleNamespace()), [])

    def test_tick_messages_cover_every_topic(self):
        messages = dict(scene.tick_messages(frame()))
        self.assertEqual(list(messages), ["/tf", "/scene/moving", "/scene/robots",
                                          "/robot_3/plot"])
        moving = messages["/scene/moving"]["entities"][0]
        self.assertEqual((len(moving["cubes"]), len(moving["cylinders"])), (1, 1))
        robot, goal = messages["/scene/robots"]["entities"]
        self.assertEqual((robot["frame_id"], robot["frame_locked"]), ("base_link_3", True))
        self.assertEqual(goal["frame_id"], "map")
        arrows = robot["arrows"]
        self.assertAlmostEqual(arrows[0]["shaft_length"] + arrows[0]["head_length"], 2.5)
        self.assertEqual(arrows[0]["color"]["r"], scene.ACTIVE_RAY_COLOR[0])  # bit 0 active
        self.assertNotEqual(arrows[1]["color"], arrows[0]["color"])
        plot = messages["/robot_3/plot"]
        self.assertEqual((plot["speed_mps"], plot["clearance_m"], plot["behavior_name"]),
                         (0.75, 2.5, "goal_seeking"))
        self.assertAlmostEqual(plot["goal_distance_m"], math.hypot(3.0, 3.0))
        self.assertEqual(plot["active_rays"], 1)
        json.dumps(messages)  # plain JSON all the way down

    def test_robots_turn_red_while_avoiding(self):
        seeking = scene.robot_color(3, scene.BEHAVIOR_GOAL_SEEKING)
        self.assertEqual(scene.robot_color(3, 3), scene.AVOIDING_COLOR)
        self.assertEqual(scene.robot_color(3, 5), seeking)  # stop is not avoiding
        self.assertEqual(len(seeking), 4)

    def test_every_schema_file_is_json_schema_named_as_its_topic_says(self):
        schemas = export_cmd.load_schemas()
        for name, data in schemas.items():
            self.assertEqual(json.loads(data)["title"], name)
        for topic in ["/tf", "/scene/static", "/scene/moving", "/scene/robots", "/robot_0/plot"]:
            self.assertIn(scene.topic_schema(topic), schemas)


class BadInput(unittest.TestCase):

    def setUp(self):
        self.tmp = Path(tempfile.mkdtemp(prefix="fleet-export-bad-"))

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def fleet(self, *args):
        return subprocess.run([sys.executable, str(FLEET), "export", *args],
                              env=dict(os.environ, FLEET_BUILD_DIR=str(BUILD)),
                              stdin=subprocess.DEVNULL, capture_output=True, text=True,
                              timeout=120, check=False)

    def assert_one_line_error(self, result, code, text):
        self.assertEqual(result.returncode, code, result.stdout + result.stderr)
        lines = result.stderr.strip().splitlines()
        self.assertIn(text, lines[-1])

    def test_bad_arguments_exit_2_with_one_line(self):
        log = self.tmp / "run.lcmlog"
        log.write_bytes(b"")
        self.assert_one_line_error(self.fleet(str(self.tmp / "none.lcmlog"), "--mcap",
                                              str(self.tmp / "o.mcap")), 2, "not found")
        self.assert_one_line_error(self.fleet(str(log), "--mcap", str(self.tmp / "o.json")), 2,
                                   "ending in .mcap")
        self.assert_one_line_error(self.fleet(str(log), "--mcap",
                                              str(self.tmp / "no" / "o.mcap")), 2,
                                   "does not exist")
        self.assert_one_line_error(self.fleet(str(log)), 2, "--mcap")

    @unittest.skipIf(missing_prerequisites(), "not built")
    def test_a_file_without_frames_exits_1_and_writes_nothing(self):
        log = self.tmp / "junk.lcmlog"
        log.write_bytes(b"not an lcm log\n" * 100)
        out = self.tmp / "o.mcap"
        self.assert_one_line_error(self.fleet(str(log), "--mcap", str(out)), 1,
                                   "no FLEET_WORLD frame")
        self.assertEqual(list(self.tmp.glob("o.mcap*")), [])


def world_frames(log_path):
    """(utime, robots) of every FLEET_WORLD frame of an LCM log, in order."""
    import lcm

    sys.path.insert(0, str(BUILD / "lcmtypes" / "python"))
    import fleet

    frames = []
    log = lcm.EventLog(str(log_path), "r")
    for event in log:
        if event.channel == "FLEET_WORLD":
            world = fleet.world_state_t.decode(event.data)
            frames.append((world.utime, world.num_robots))
    log.close()
    return frames


def read_mcap(path):
    """({topic: (schema name, schema encoding, message encoding)}, {topic: [log_time, ...]},
    first message of each topic decoded)."""
    from mcap.reader import make_reader

    channels, times, first = {}, {}, {}
    with open(path, "rb") as stream:
        for schema, channel, message in make_reader(stream).iter_messages():
            channels[channel.topic] = (schema.name, schema.encoding, channel.message_encoding)
            times.setdefault(channel.topic, []).append(message.log_time)
            first.setdefault(channel.topic, json.loads(message.data))
    return channels, times, first


@unittest.skipIf(missing_prerequisites(), "not built")
class RealExport(unittest.TestCase):
    """One short lockstep run of the crowd (2 robots, moving obstacles), exported once."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = Path(tempfile.mkdtemp(prefix="fleet-export-real-"))
        run_dir = cls.tmp / "run"
        env = dict(os.environ, FLEET_BUILD_DIR=str(BUILD))
        cls.run_result = subprocess.run(
            [sys.executable, str(FLEET), "run", "crowd", "--agents", str(ROBOTS), "--moving", "3",
             "--max-time", "2", "--out", str(run_dir)], env=env, stdin=subprocess.DEVNULL,
            capture_output=True, text=True, timeout=300, check=False)
        cls.log = run_dir / "run.lcmlog"
        cls.out = cls.tmp / "run.mcap"
        cls.result = subprocess.run(
            [sys.executable, str(FLEET), "export", str(cls.log), "--mcap", str(cls.out)],
            env=env, stdin=subprocess.DEVNULL, capture_output=True, text=True, timeout=300,
            check=False)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def test_run_and_export_succeed(self):
        self.assertEqual(self.run_result.returncode, 0,
                         self.run_result.stdout + self.run_result.stderr)
        self.assertEqual(self.result.returncode, 0, self.result.stdout + self.result.stderr)
        self.assertIn(f"{len(world_frames(self.log))} ticks", self.result.stdout)

    def test_topics_schemas_and_encodings(self):
        channels, _, _ = read_mcap(self.out)
        expected = {"/tf": "foxglove.FrameTransforms", "/scene/static": "foxglove.SceneUpdate",
                    "/scene/moving": "foxglove.SceneUpdate",
                    "/scene/robots": "foxglove.SceneUpdate"}
        expected.update({f"/robot_{i}/plot": "fleet.RobotPlot" for i in range(ROBOTS)})
        self.assertEqual({t: c[0] for t, c in channels.items()}, expected)
        self.assertEqual({c[1:] for c in channels.values()}, {("jsonschema", "json")})

    def test_one_message_per_tick_at_its_simulated_time(self):
        frames = world_frames(self.log)
        self.assertGreater(len(frames), 60)  # 2 simulated s at 60 Hz
        _, times, _ = read_mcap(self.out)
        ticks = [utime * 1000 for utime, _ in frames]
        for topic in ["/tf", "/scene/moving", "/scene/robots", "/robot_0/plot", "/robot_1/plot"]:
            self.assertEqual(times[topic], ticks, topic)
        # the walls, once, at the time of the FLEET_SCENE before the first tick
        self.assertEqual(len(times["/scene/static"]), 1)
        self.assertLess(times["/scene/static"][0], ticks[0])

    def test_first_messages_hold_the_scene(self):
        _, _, first = read_mcap(self.out)
        self.assertGreaterEqual(len(first["/scene/static"]["entities"][0]["cubes"]), 4)  # walls
        self.assertEqual(len(first["/scene/moving"]["entities"][0]["cubes"]) +
                         len(first["/scene/moving"]["entities"][0]["cylinders"]), 3)
        self.assertEqual({t["child_frame_id"] for t in first["/tf"]["transforms"]},
                         {"base_link_0", "base_link_1"})
        self.assertEqual(first["/robot_1/plot"]["robot_id"], 1)

    def test_a_truncated_log_exports_its_intact_frames(self):
        cut = self.tmp / "cut.lcmlog"
        data = self.log.read_bytes()
        cut.write_bytes(data[:len(data) // 2])
        out = self.tmp / "cut.mcap"
        result = subprocess.run([sys.executable, str(FLEET), "export", str(cut), "--mcap",
                                 str(out)], env=dict(os.environ, FLEET_BUILD_DIR=str(BUILD)),
                                stdin=subprocess.DEVNULL, capture_output=True, text=True,
                                timeout=300, check=False)
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
        _, times, _ = read_mcap(out)
        self.assertLess(len(times["/tf"]), len(world_frames(self.log)))
        self.assertGreater(len(times["/tf"]), 0)

    def test_nothing_is_left_running(self):
        self.assertEqual(processes_mentioning(str(self.tmp)), [])


if __name__ == "__main__":
    main_skipping_when(missing_prerequisites())
