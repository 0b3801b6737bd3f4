"""`tools/fleet setup` and `tools/fleet test` with fake dpkg-query, apt-get, cmake and ctest first
on PATH: installs only what is missing (apt-get update only then), configures once, builds, is
quick and quiet when up to date, and stops with a clear message and non-zero exit on failure."""

import os
import shutil
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

from launcher_support import FLEET

FAKE_DPKG_QUERY = r"""#!/bin/sh
# prints "<package> install ok installed" for packages listed in $FAKE_STATE/installed
shift 2
for p in "$@"; do
  if grep -qx "$p" "$FAKE_STATE/installed"; then echo "$p install ok installed";
  else echo "dpkg-query: no packages found matching $p" >&2; fi
done
"""
FAKE_APT_GET = r"""#!/bin/sh
echo "apt-get $*" >> "$FAKE_STATE/calls"
if [ -n "$FAKE_APT_FAIL" ] && [ "$1" = install ]; then
  echo "E: Unable to locate package $FAKE_APT_FAIL"; exit 100
fi
if [ "$1" = install ]; then
  shift 2; for p in "$@"; do echo "$p" >> "$FAKE_STATE/installed"; done
fi
exit 0
"""
FAKE_CMAKE = r"""#!/bin/sh
echo "cmake $*" >> "$FAKE_STATE/calls"
if [ "$1" = -S ]; then
  [ -n "$FAKE_CONFIGURE_FAIL" ] && { echo "CMake Error: Could not find LCM"; exit 1; }
  mkdir -p "$4"; touch "$4/CMakeCache.txt" "$4/build.ninja"; exit 0
fi
if [ -n "$FAKE_BUILD_FAIL" ]; then
  echo "[1/2] Building CXX object a.o"; echo "FAILED: a.o"; echo "a.cc:3: error: boom"
  echo "ninja: build stopped: subcommand failed."; exit 1
fi
if [ -f "$FAKE_STATE/built" ]; then echo "ninja: no work to do."; exit 0; fi
echo "[1/2] Building CXX object a.o"; echo "[2/2] Linking CXX executable a"
touch "$FAKE_STATE/built"
"""
FAKE_CTEST = r"""#!/bin/sh
echo "ctest $*" >> "$FAKE_STATE/calls"
exit "${FAKE_CTEST_RC:-0}"
"""


class SetupWithFakeTools(unittest.TestCase):

    def setUp(self):
        self.tmp = Path(tempfile.mkdtemp(prefix="fleet-setup-test-"))
        self.bin = self.tmp / "bin"
        self.bin.mkdir()
        for name, text in (("dpkg-query", FAKE_DPKG_QUERY), ("apt-get", FAKE_APT_GET),
                           ("cmake", FAKE_CMAKE), ("ctest", FAKE_CTEST)):
            (self.bin / name).write_text(text)
            (self.bin / name).chmod(0o755)
        (self.tmp / "installed").write_text("")
        (self.tmp / "calls").write_text("")
        self.build = self.tmp / "build"

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def install_all_but(self, *missing):
        sys.path.insert(0, str(FLEET.parent))
        from fleetlib.setup_cmd import PACKAGES
        (self.tmp / "installed").write_text(
            "".join(f"{p}\n" for p in PACKAGES if p not in missing))

    def fleet(self, *args, **env):
        full_env = dict(os.environ, PATH=f"{self.bin}:{os.environ['PATH']}",
                        FAKE_STATE=str(self.tmp), FLEET_BUILD_DIR=str(self.build),
                        FLEET_SETUP_SKIP_PYTHON="1")
        full_env.update(env)
        return subprocess.run([sys.executable, str(FLEET), *args], env=full_env,
                              stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, text=True, timeout=60, check=False)

    def calls(self):
        text = (self.tmp / "calls").read_text()
        (self.tmp / "calls").write_text("")
        return text.splitlines()

    @unittest.skipUnless(os.geteuid() == 0, "the install path without sudo needs root")
    def test_first_setup_installs_missing_configures_and_builds_then_is_idempotent(self):
        self.install_all_but("ffmpeg", "libode-dev")
        result = self.fleet("setup")
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
        calls = self.calls()
        self.assertEqual(calls[0], "apt-get update")
        self.assertEqual(calls[1], "apt-get install -y libode-dev ffmpeg")
        self.assertEqual(calls[2], f"cmake -S {FLEET.parent.parent} -B {self.build} -G Ninja "
                                   "-DCMAKE_BUILD_TYPE=Release")
        self.assertEqual(calls[3], f"cmake --build {self.build} -j {os.cpu_count()}")
        self.assertIn("setup: build ok (2 steps", result.stdout)
        self.assertLessEqual(len(result.stdout.splitlines()), 6)

        again = self.fleet("setup")
        self.assertEqual(again.returncode, 0, again.stderr)
        self.assertEqual(self.calls(), [f"cmake --build {self.build} -j {os.cpu_count()}"])
        from fleetlib.setup_cmd import PACKAGES
        lines = again.stdout.splitlines()
        self.assertEqual(lines[0], f"setup: packages ok ({len(PACKAGES)} installed)")
        self.assertTrue(lines[1].startswith("setup: network"), lines[1])
        self.assertEqual(lines[2:], [
            f"setup: configure ok ({self.build} already configured)",
            "setup: build ok (up to date)",
            "setup: python skipped (FLEET_SETUP_SKIP_PYTHON=1)"])

    @unittest.skipUnless(os.geteuid() == 0, "the install path without sudo needs root")
    def test_setup_java_installs_the_java_packages_and_configures_again(self):
        self.install_all_but()
        self.assertEqual(self.fleet("setup").returncode, 0)
        self.calls()
        result = self.fleet("setup", "--java")
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
        from fleetlib.setup_cmd import JAVA_PACKAGES
        calls = self.calls()
        self.assertEqual(calls[:2], ["apt-get update",
                                     "apt-get install -y " + " ".join(JAVA_PACKAGES)])
        self.assertEqual(calls[2], f"cmake -S {FLEET.parent.parent} -B {self.build}")
        self.assertEqual(calls[3], f"cmake --build {self.build} -j {os.cpu_count()}")

    @unittest.skipUnless(os.geteuid() == 0, "the install path without sudo needs root")
    def test_failed_install_stops_before_cmake(self):
        self.install_all_but("ffmpeg")
        result = self.fleet("setup", FAKE_APT_FAIL="ffmpeg")
        self.assertEqual(result.returncode, 1)
        self.assertIn("E: Unable to locate package ffmpeg", result.stderr)
        self.assertIn("'apt-get install -y ffmpeg' failed (exit 100)", result.stderr)
        self.assertFalse(any(c.startswith("cmake") for c in self.calls()))

    def test_failed_configure_and_failed_build_say_so(self):
        self.install_all_but()
        result = self.fleet("setup", FAKE_CONFIGURE_FAIL="1")
        self.assertEqual(result.returncode, 1)
        self.assertIn("CMake Error: Could not find LCM", result.stderr)
        self.assertIn("setup: cmake configure failed (exit 1)", result.stderr)

        result = self.fleet("setup", FAKE_BUILD_FAIL="1")
        self.assertEqual(result.returncode, 1)
        self.assertTrue(result.stderr.startswith("FAILED: a.o\na.cc:3: error: boom"))
        self.assertIn(f"setup: build failed (exit 1); full output in {self.build}/fleet-build.log",
                      result.stderr)
        self.assertIn("[1/2] Building", (self.build / "fleet-build.log").read_text())

    def test_test_runs_setup_then_ctest_with_extra_arguments(self):
        self.install_all_but()
        result = self.fleet("test", "-R", "scenario")
        self.assertEqual(result.returncode, 0, result.stderr)
        calls = self.calls()
        self.assertEqual(calls[-1], f"ctest --test-dir {self.build} --output-on-failure -j2 "
                                    "--timeout 600 --no-tests=error -R scenario")
        self.assertTrue(calls[-2].startswith("cmake --build"))

    def test_test_fails_when_ctest_fails_or_setup_fails(self):
        self.install_all_but()
        result = self.fleet("test", FAKE_CTEST_RC="8")
        self.assertEqual(result.returncode, 1)
        self.assertIn("test: FAILED (ctest exit 8)", result.stdout)
        self.calls()
        result = self.fleet("test", FAKE_BUILD_FAIL="1")
        self.assertEqual(result.returncode, 1)
        self.assertFalse(any(c.startswith("ctest") for c in self.calls()))


if __name__ == "__main__":
    unittest.main()
