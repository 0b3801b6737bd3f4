"""Test helpers: a fake build tree (fake fleet-sim / fleet-agent / fleet-render / fleet-logger /
fleet-logcheck wrappers), the
launcher as a real subprocess, and checks that no process of a run is left."""

import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
import unittest
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent.parent
FLEET = ROOT / "tools" / "fleet"
FAKES = HERE / "fakes"
sys.path.insert(0, str(ROOT / "tools"))

SCENARIO_TEXT = "name: fake\ndescription: a scenario only the fake world reads\n"


def _wrapper(path, fake):
    """A shell wrapper that execs the fake with this interpreter (the pid stays the same)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(f'#!/bin/sh\nexec "{sys.executable}" "{FAKES / fake}" "$@"\n')
    path.chmod(0o755)


def processes_mentioning(text):
    """Pids of live (non-zombie) processes whose command line contains text."""
    found = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit() or int(entry) == os.getpid():
            continue
        try:
            cmdline = Path(f"/proc/{entry}/cmdline").read_bytes().replace(b"\0", b" ")
        except OSError:
            continue
        if text.encode() in cmdline:
            found.append(int(entry))
    return found


def pid_alive(pid):
    try:
        status = Path(f"/proc/{pid}/status").read_text()
    except OSError:
        return False
    return "\nState:\tZ" not in status


class LauncherTestCase(unittest.TestCase):
    """Each test gets a temp dir with build/ (fakes), rec/ (what the fakes recorded), a scenario."""

    def setUp(self):
        self.tmp = Path(tempfile.mkdtemp(prefix="fleet-launcher-test-"))
        self.build = self.tmp / "build"
        self.rec = self.tmp / "rec"
        self.rec.mkdir()
        _wrapper(self.build / "sim" / "fleet-sim", "fake_sim.py")
        _wrapper(self.build / "agent" / "fleet-agent", "fake_agent.py")
        _wrapper(self.build / "tools" / "render" / "fleet-render", "fake_render.py")
        _wrapper(self.build / "tools" / "logger" / "fleet-logger", "fake_logger.py")
        _wrapper(self.build / "tools" / "logcheck" / "fleet-logcheck", "fake_logcheck.py")
        self.scenario = self.tmp / "fake.yaml"
        self.scenario.write_text(SCENARIO_TEXT)
        self.out = self.tmp / "out"
        self.launchers = []

    def tearDown(self):
        for launcher in self.launchers:
            if launcher.poll() is None:
                launcher.kill()
                launcher.wait()
        for pid in processes_mentioning(str(self.tmp)):
            os.kill(pid, 9)
        shutil.rmtree(self.tmp, ignore_errors=True)

    def env(self, **fake):
        env = dict(os.environ, FLEET_BUILD_DIR=str(self.build), FAKE_RECORD_DIR=str(self.rec))
        env.update({k: str(v) for k, v in fake.items()})
        return env

    def run_args(self, *extra):
        return ["run", str(self.scenario), "--out", str(self.out), *extra]

    def fleet(self, *args, timeout=60, **fake):
        """Runs tools/fleet to the end; returns the CompletedProcess (text)."""
        # In the test's own directory: a relative output (render --out v.mp4) lands there.
        return subprocess.run([sys.executable, str(FLEET), *args], env=self.env(**fake),
                              cwd=self.tmp, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, text=True, timeout=timeout, check=False)

    def start_fleet(self, *args, **fake):
        launcher = subprocess.Popen([sys.executable, str(FLEET), *args], env=self.env(**fake),
                                    cwd=self.tmp, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                                    stderr=subprocess.PIPE, text=True)
        self.launchers.append(launcher)
        return launcher

    def wait_for(self, predicate, what, limit_s=30.0):
        """Polls a condition (a handshake on files the fakes write), failing after limit_s."""
        deadline = time.monotonic() + limit_s
        while not predicate():
            if time.monotonic() > deadline:
                self.fail(f"timed out waiting for {what}")
            time.sleep(0.02)

    def recorded(self, name):
        path = self.rec / f"{name}.json"
        return json.loads(path.read_text()) if path.exists() else None

    def recorded_pids(self):
        # A fake writes its pid file as it starts: an empty one is not written yet.
        return [int(text) for text in (p.read_text().strip() for p in self.rec.glob("*.pid")) if text]

    def assert_nothing_left(self, url):
        """No process of this run is alive."""
        for pid in self.recorded_pids():
            self.assertFalse(pid_alive(pid), f"process {pid} outlived the launcher")
        self.assertEqual(processes_mentioning(url), [], f"a process on {url} outlived the launcher")
        self.assertEqual(processes_mentioning(str(self.tmp)), [])

    def sim_url(self):
        argv = self.recorded("sim")
        return argv[argv.index("--lcm-url") + 1]


def main_skipping_when(missing, what="not built yet"):
    """unittest.main for a module whose real cases skip themselves while `missing` (a list of
    prerequisites) is not empty: its fake-backed cases still run; exit 1 on a failure, else 77
    (ctest's "skipped") while something is missing, else 0."""
    program = unittest.main(exit=False)
    if not program.result.wasSuccessful():
        sys.exit(1)
    if missing:
        print(f"skipped: {what}: " + ", ".join(missing))
        sys.exit(77)
