"""A fleet across hosts through the launcher: the world in one network namespace and the agents of
disjoint robot sets in two others (`tools/fleet run --world-only` / `--agents-only --ids A-B`),
joined by a bridge, LCM multicast with ttl=1; the run's FLEET_WORLD frames equal a one-host run's.
Needs root and iproute2 (skipped otherwise) and lcm (build/pyenv, pyenv_support)."""

import os
import shutil
import subprocess
import sys
import tempfile
import time
import unittest
from pathlib import Path

import pyenv_support

pyenv_support.require_modules("lcm")

import lcm  # noqa: E402

from launcher_support import FLEET, processes_mentioning  # noqa: E402

BUILD = pyenv_support.BUILD
sys.path.insert(0, str(BUILD / "lcmtypes" / "python"))
TAG = str(os.getpid())
NAMESPACES = {"world": f"fw{TAG}", "a": f"fa{TAG}", "b": f"fb{TAG}"}
SWITCH = f"fs{TAG}"
# Namespaces of our own: no other traffic there. recv_buf_size as the launcher sizes its own URLs:
# without it the recorder drops frames in a lockstep burst (fleet-logcheck says so).
URL = "udpm://239.255.76.67:7667?ttl=1&recv_buf_size=8388608"


def sh(command):
    return subprocess.run(command, shell=True, stdout=subprocess.DEVNULL,
                          stderr=subprocess.DEVNULL).returncode


def make_hosts():
    """Three 'hosts' and a switch namespace whose bridge joins them; None or what failed."""
    steps = [f"ip netns add {SWITCH}", f"ip -n {SWITCH} link add br0 type bridge",
             f"ip -n {SWITCH} link set br0 type bridge mcast_snooping 0",
             f"ip -n {SWITCH} link set br0 up"]
    for index, (role, ns) in enumerate(NAMESPACES.items()):
        host_end, switch_end = f"h{role}{TAG}", f"s{role}{TAG}"
        steps += [f"ip netns add {ns}", f"ip link add {host_end} type veth peer name {switch_end}",
                  f"ip link set {host_end} netns {ns}", f"ip link set {switch_end} netns {SWITCH}",
                  f"ip -n {SWITCH} link set {switch_end} master br0",
                  f"ip -n {SWITCH} link set {switch_end} up",
                  f"ip -n {ns} addr add 10.232.0.{index + 1}/24 dev {host_end}",
                  f"ip -n {ns} link set lo up", f"ip -n {ns} link set {host_end} up",
                  f"ip -n {ns} route add 224.0.0.0/4 dev {host_end}",
                  # the recorder's burst buffer (tools/fleet setup does this on the host)
                  f"ip netns exec {ns} sysctl -qw net.core.rmem_max=16777216"]
    for step in steps:
        if sh(step) != 0:
            return f"'{step}' failed (network namespaces need root and iproute2)"
    return None


def remove_hosts():
    for ns in [*NAMESPACES.values(), SWITCH]:
        sh(f"ip netns del {ns}")


def frames_without_run_id(log_path):
    from fleet import world_state_t
    frames = []
    for event in lcm.EventLog(str(log_path), "r"):
        if event.channel == "FLEET_WORLD":
            frame = world_state_t.decode(event.data)
            frame.run_id = ""
            frames.append(frame.encode())
    return frames


class Hosts(unittest.TestCase):

    def setUp(self):
        if os.geteuid() != 0 or not shutil.which("ip"):
            self.skipTest("needs root and iproute2 for network namespaces")
        problem = make_hosts()
        if problem:
            remove_hosts()
            self.skipTest(problem)
        self.tmp = Path(tempfile.mkdtemp(prefix="fleet-hosts-"))
        self.env = dict(os.environ, FLEET_BUILD_DIR=str(BUILD))

    def tearDown(self):
        remove_hosts()
        if not os.environ.get("KEEP"): shutil.rmtree(self.tmp, ignore_errors=True)

    def fleet_in(self, ns, *args):
        return subprocess.Popen(["ip", "netns", "exec", ns, sys.executable, str(FLEET), *args],
                                env=self.env, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                                stderr=subprocess.STDOUT, text=True)

    def test_agents_of_two_hosts_drive_one_world_as_one_host_would(self):
        common = ["crossing_4", "--max-time", "20", "--lcm-url", URL]
        world = self.fleet_in(NAMESPACES["world"], "run", *common, "--world-only",
                              "--out", str(self.tmp / "spread"))
        time.sleep(1.0)  # the world announces its run; agents-only agents join the first one
        first = self.fleet_in(NAMESPACES["a"], "run", *common, "--agents-only", "--ids", "0-1")
        second = self.fleet_in(NAMESPACES["b"], "run", *common, "--agents-only", "--ids", "2-3",
                               "--robots-per-agent", "2")
        outputs = [p.communicate(timeout=240)[0] for p in (world, first, second)]
        for process, output in zip((world, first, second), outputs):
            self.assertEqual(process.returncode, 0, output)
        self.assertIn("outcome timeout  ticks 1200", outputs[0])  # 20 s of the 50 s crossing
        alone = subprocess.run([sys.executable, str(FLEET), "run", "crossing_4", "--max-time", "20",
                                "--out", str(self.tmp / "alone")], env=self.env,
                               stdin=subprocess.DEVNULL, capture_output=True, text=True,
                               timeout=240)
        self.assertEqual(alone.returncode, 0, alone.stdout + alone.stderr)
        spread = frames_without_run_id(self.tmp / "spread" / "run.lcmlog")
        one_host = frames_without_run_id(self.tmp / "alone" / "run.lcmlog")
        self.assertGreater(len(spread), 100)
        self.assertEqual(len(spread), len(one_host), outputs[0] + alone.stdout)
        for tick, (a, b) in enumerate(zip(spread, one_host)):
            self.assertEqual(a, b, f"FLEET_WORLD differs at tick {tick}")
        self.assertEqual(processes_mentioning(URL), [])


if __name__ == "__main__":
    unittest.main()
