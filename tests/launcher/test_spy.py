"""`tools/fleet spy`: lane URLs and run directories (pure), bad input, and, when Java is there
(tools/fleet setup --java; CI installs it), the real thing: build/lcmtypes/fleet_types.jar holds
every message type, and lcm-spy started by `tools/fleet spy RUN_DIR` under Xvfb against a live
realtime run finds the types, draws its window (an xwd screenshot that is not one colour) and
leaves nothing running after Ctrl-C. Exits 77 (skipped for ctest) after the pure tests while the
build, a JDK, the jar, Xvfb or xwd is missing."""

import os
import shutil
import signal
import struct
import subprocess
import sys
import tempfile
import time
import unittest
import zipfile
from pathlib import Path

from launcher_support import FLEET, ROOT, processes_mentioning, main_skipping_when
from fleetlib import spy_cmd
from fleetlib.errors import FleetError

BUILD = Path(os.environ.get("FLEET_TEST_BUILD_DIR") or ROOT / "build")
JAR = BUILD / "lcmtypes" / "fleet_types.jar"
TYPES = sorted(p.stem for p in (ROOT / "lcmtypes").glob("*.lcm"))
NEEDED = [BUILD / "sim" / "fleet-sim", BUILD / "agent" / "fleet-agent",
          BUILD / "tools" / "logger" / "fleet-logger", JAR,
          BUILD / "lcmtypes" / spy_cmd.CLASSPATH_FILE, ROOT / "scenarios" / "thesis_arena.yaml"]
PROGRAMS = ["java", "Xvfb", "xwd"]
WINDOW_LIMIT_S = 60.0  # a backstop for a hang, not a speed assertion
BASE = "udpm://239.255.76.67:20000?ttl=0&recv_buf_size=8388608"


def missing_prerequisites():
    return ([str(p) for p in NEEDED if not p.exists()] +
            [p for p in PROGRAMS if not shutil.which(p)])


class Lanes(unittest.TestCase):

    def test_lane_urls_follow_protocol_lanes_h(self):
        self.assertEqual(spy_cmd.lane_url(BASE, 1),
                         "udpm://239.255.76.67:20001?ttl=0&recv_buf_size=8388608")
        self.assertEqual(spy_cmd.watched_url(BASE, 4, "world"), spy_cmd.lane_url(BASE, 1))
        self.assertEqual(spy_cmd.watched_url(BASE, 4, "control"), BASE)
        self.assertEqual(spy_cmd.watched_url(BASE, 4, "6"), spy_cmd.lane_url(BASE, 2 + 6 % 4))
        for lane in ("world", "control", "3"):
            self.assertEqual(spy_cmd.watched_url(BASE, 0, lane), BASE)  # no lanes: one port
        for lane in ("robot", "-1"):
            with self.assertRaises(FleetError):
                spy_cmd.watched_url(BASE, 4, lane)

    def test_a_run_directory_gives_its_url_and_lanes(self):
        with tempfile.TemporaryDirectory() as tmp:
            run = Path(tmp)
            with self.assertRaisesRegex(FleetError, "not a run directory"):
                spy_cmd.run_endpoint(run)
            (run / "logs").mkdir()
            (run / "logs" / "sim.log").write_text("")
            with self.assertRaisesRegex(FleetError, "does not name"):
                spy_cmd.run_endpoint(run)
            (run / "logs" / "sim.log").write_text(
                f"fleet-sim: run 0a1b, scenario s, 8 robots, lockstep, lcm {BASE}, 8 robot lanes\n"
                "status tick=1\n")
            self.assertEqual(spy_cmd.run_endpoint(run), (BASE, 8))


class BadInput(unittest.TestCase):

    def spy(self, *args, **env):
        return subprocess.run([sys.executable, str(FLEET), "spy", *args],
                              env=dict(os.environ, FLEET_BUILD_DIR=str(BUILD), **env),
                              stdin=subprocess.DEVNULL, capture_output=True, text=True,
                              timeout=60, check=False)

    def test_bad_targets_exit_2_with_one_line_and_start_nothing(self):
        with tempfile.TemporaryDirectory() as tmp:
            cases = [(["--log", str(Path(tmp) / "none.lcmlog")], "not found"),
                     ([tmp, "--log", "x"], "not both"),
                     (["--bogus"], "unrecognized arguments"),
                     ([str(Path(tmp) / "nowhere")], "neither a run directory"),
                     ([tmp], "not a run directory"),
                     (["memq://"], "in-process only"),
                     ([BASE, "--lane", "left"], "--lane 'left'"),
                     ([tmp, "--lanes", "2"], "--lanes goes with a URL")]
            for args, text in cases:
                result = self.spy(*args, DISPLAY=":1")
                self.assertEqual(result.returncode, 2, (args, result.stderr))
                self.assertIn(text, result.stderr.strip().splitlines()[-1], args)

    def test_no_display_is_a_clear_error(self):
        if not (BUILD / "lcmtypes" / spy_cmd.CLASSPATH_FILE).exists() or not shutil.which("java"):
            self.skipTest("no Java types")
        env = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
        result = subprocess.run([sys.executable, str(FLEET), "spy", BASE],
                                env=dict(env, FLEET_BUILD_DIR=str(BUILD)),
                                stdin=subprocess.DEVNULL, capture_output=True, text=True,
                                timeout=60, check=False)
        self.assertEqual(result.returncode, 2, result.stderr)
        self.assertIn("no DISPLAY", result.stderr)


def screenshot_spread(display, path):
    """xwd of the root window into `path`; the spread (max - min) of its 8-bit channels."""
    with open(path, "wb") as stream:
        subprocess.run(["xwd", "-root", "-silent", "-display", display], stdout=stream,
                       stdin=subprocess.DEVNULL, timeout=30, check=True)
    data = Path(path).read_bytes()
    header_size, ncolors = struct.unpack(">I", data[:4])[0], struct.unpack(">I", data[76:80])[0]
    pixels = data[header_size + ncolors * 12:]
    return max(pixels) - min(pixels) if pixels else 0


@unittest.skipIf(missing_prerequisites(), "Java, Xvfb or the build missing")
class LiveSpy(unittest.TestCase):

    def setUp(self):
        self.tmp = Path(tempfile.mkdtemp(prefix="fleet-spy-"))
        self.children = []

    def tearDown(self):
        for child in reversed(self.children):
            if child.poll() is None:
                os.killpg(child.pid, signal.SIGKILL)
            child.wait(timeout=30)
        shutil.rmtree(self.tmp, ignore_errors=True)

    def start(self, argv, **kwargs):
        child = subprocess.Popen(argv, stdin=subprocess.DEVNULL, start_new_session=True,
                                 **kwargs)
        self.children.append(child)
        return child

    def wait_for(self, predicate, what):
        deadline = time.monotonic() + WINDOW_LIMIT_S
        while not predicate():
            if time.monotonic() > deadline:
                self.fail(f"timed out waiting for {what}")
            time.sleep(0.2)

    def start_xvfb(self):
        """Xvfb on a display it picks itself, read back through -displayfd (no sleep)."""
        read_end, write_end = os.pipe()
        self.start(["Xvfb", "-displayfd", str(write_end), "-screen", "0", "1024x768x24",
                    "-nolisten", "tcp"], pass_fds=[write_end], stdout=subprocess.DEVNULL,
                   stderr=subprocess.DEVNULL)
        os.close(write_end)
        with os.fdopen(read_end) as stream:
            number = stream.readline().strip()
        self.assertTrue(number.isdigit(), "Xvfb did not report its display")
        return f":{number}"

    def test_the_jar_holds_every_message_type(self):
        names = set(zipfile.ZipFile(JAR).namelist())
        self.assertGreaterEqual(len(TYPES), 14)  # every .lcm file of lcmtypes/
        for name in TYPES:
            self.assertIn(f"fleet/{name}.class", names)

    def test_lcm_spy_decodes_a_live_run(self):
        display = self.start_xvfb()
        run_dir = self.tmp / "run"
        env = dict(os.environ, FLEET_BUILD_DIR=str(BUILD))
        run = self.start([sys.executable, str(FLEET), "run", "thesis_arena", "--agents", "1",
                          "--mode", "realtime", "--max-time", "120", "--out", str(run_dir)],
                         env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        sim_log = run_dir / "logs" / "sim.log"
        self.wait_for(lambda: sim_log.exists() and "robot lanes" in sim_log.read_text(),
                      "the world's first line")
        url, _ = spy_cmd.run_endpoint(run_dir)
        spy_out = self.tmp / "spy.out"
        with open(spy_out, "wb") as stream:
            spy = self.start([sys.executable, str(FLEET), "spy", str(run_dir)],
                             env=dict(env, DISPLAY=display), stdout=stream,
                             stderr=subprocess.STDOUT)
        self.wait_for(lambda: f"Found {len(TYPES)} LCM types" in spy_out.read_text(),
                      f"lcm-spy to find the {len(TYPES)} types")
        shot = self.tmp / "screen.xwd"
        self.wait_for(lambda: screenshot_spread(display, shot) > 100, "lcm-spy's window")
        self.assertIn(f"on {url}", spy_out.read_text())
        os.killpg(spy.pid, signal.SIGINT)  # as Ctrl-C in a terminal does
        self.assertEqual(spy.wait(timeout=60), 130, spy_out.read_text())
        self.assertEqual(processes_mentioning(f"--lcm-url={url}"), [])  # lcm-spy's java
        os.killpg(run.pid, signal.SIGINT)
        self.assertEqual(run.wait(timeout=120), 130)
        self.assertEqual(processes_mentioning(str(self.tmp)), [])


if __name__ == "__main__":
    main_skipping_when(missing_prerequisites(), "missing")
