"""`tools/fleet setup`: Debian packages, the kernel's UDP receive buffer limit, CMake configure
(Release, Ninja), build, and the Python environment of the Python agent example; idempotent."""

import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

from .errors import FleetError

PACKAGES = [
    "build-essential", "cmake", "ninja-build", "pkg-config", "libode-dev", "libeigen3-dev",
    "liblcm-dev", "liblcm-bin", "libglib2.0-dev", "libosmesa6-dev", "libglu1-mesa-dev",
    "libgtest-dev", "libgmock-dev", "ffmpeg", "libyaml-cpp-dev", "nlohmann-json3-dev",
    "zlib1g-dev", "libcli11-dev", "libssl-dev", "iproute2", "python3", "python3-venv",
]
# The launcher asks LCM for an 8 MiB receive buffer (recv_buf_size) so a lockstep burst is not
# dropped; the kernel caps it at net.core.rmem_max.
RMEM_MAX_PATH = "/proc/sys/net/core/rmem_max"
RMEM_WANTED = 16 * 1024 * 1024
# `setup --java`: a JDK to build the Java message types (build/lcmtypes/fleet_types.jar), a JRE
# with AWT for lcm-spy, LCM's jar and lcm-spy's chart library, and Xvfb + xwd for its test.
JAVA_PACKAGES = ["default-jdk-headless", "default-jre", "liblcm-java", "libjchart2d-java", "xvfb",
                 "x11-apps"]
# PyPI: the LCM bindings of the Python agent SDK and `export`; PyYAML for `compare`;
# matplotlib for the stress, bench and compare plots; mcap for `export --mcap`; pytest for the
# SDK's tests. Then the SDK itself (agent/python, editable) and a .pth file naming the generated
# message types (build/lcmtypes/python).
PYTHON_PACKAGES = ["lcm", "pyyaml", "matplotlib", "mcap", "pytest"]
PYTHON_MODULES = ["lcm", "yaml", "matplotlib", "mcap", "pytest",  # what each of them is imported as
                  "fleet_agent", "fleet.robot_command_t"]
BUILD_LOG_NAME = "fleet-build.log"
_FAILURE_LINES = 80


def say(message):
    print(f"setup: {message}", flush=True)


def missing_packages(packages, run=subprocess.run):
    """The packages dpkg does not report as 'install ok installed' (one dpkg-query call)."""
    try:
        result = run(["dpkg-query", "-W", "-f=${Package} ${Status}\n", *packages],
                     stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True, check=False)
    except FileNotFoundError:
        raise FleetError("dpkg-query not found: setup needs a Debian-based system "
                         f"(or install these yourself: {' '.join(packages)})") from None
    installed = set()
    for line in result.stdout.splitlines():
        name, _, status = line.partition(" ")
        if status.strip() == "install ok installed":
            installed.add(name.split(":")[0])
    return [p for p in packages if p not in installed]


def install_packages(missing):
    prefix = []
    if os.geteuid() != 0:
        if not shutil.which("sudo"):
            raise FleetError("need root or sudo to install: " + " ".join(missing))
        prefix = ["sudo"]
    env = dict(os.environ, DEBIAN_FRONTEND="noninteractive")
    say(f"installing {len(missing)} missing package(s): {' '.join(missing)}")
    for step in (["apt-get", "update"], ["apt-get", "install", "-y", *missing]):
        command = prefix + step
        result = subprocess.run(command, env=env, stdin=subprocess.DEVNULL,
                                stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                                check=False)
        if result.returncode != 0:
            tail = "\n".join(result.stdout.splitlines()[-20:])
            raise FleetError(f"{tail}\nsetup: '{' '.join(command)}' failed "
                             f"(exit {result.returncode})")
    still = missing_packages(missing)
    if still:
        raise FleetError("packages still missing after apt-get install: " + " ".join(still))


def ensure_packages(packages=PACKAGES):
    missing = missing_packages(packages)
    if not missing:
        say(f"packages ok ({len(packages)} installed)")
        return
    install_packages(missing)
    say("packages ok (installed " + " ".join(missing) + ")")


def is_configured(build_dir):
    return (build_dir / "CMakeCache.txt").is_file() and (
        (build_dir / "build.ninja").is_file() or (build_dir / "Makefile").is_file())


def configure(root, build_dir, again=False):
    """cmake -S -B when not configured yet, or `again` (setup --java: CMake looks for Java)."""
    if is_configured(build_dir) and not again:
        say(f"configure ok ({build_dir} already configured)")
        return
    command = ["cmake", "-S", str(root), "-B", str(build_dir)]
    if not (build_dir / "CMakeCache.txt").is_file():
        command += ["-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release"]
    say(f"configure {build_dir} (Release, Ninja)")
    result = subprocess.run(command, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True, check=False)
    if result.returncode != 0:
        tail = "\n".join(result.stdout.splitlines()[-_FAILURE_LINES:])
        raise FleetError(f"{tail}\nsetup: cmake configure failed (exit {result.returncode})")


def _failure_excerpt(lines):
    """What a user needs from a failed build: from the first FAILED: line, else the tail."""
    for index, line in enumerate(lines):
        if line.startswith("FAILED:"):
            return lines[index:index + _FAILURE_LINES]
    return lines[-_FAILURE_LINES:]


def build(build_dir):
    """cmake --build with one progress line (live on a terminal); the full output goes to
    build/fleet-build.log."""
    jobs = os.cpu_count() or 2
    command = ["cmake", "--build", str(build_dir), "-j", str(jobs)]
    log_path = build_dir / BUILD_LOG_NAME
    tty = sys.stdout.isatty()
    started = time.monotonic()
    lines = []
    steps = 0
    with open(log_path, "w", encoding="utf-8") as log, subprocess.Popen(
            command, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
            text=True, errors="replace") as process:
        last_note = started
        for line in process.stdout:
            log.write(line)
            line = line.rstrip("\n")
            lines.append(line)
            if line.startswith("["):
                steps += 1
                if tty:
                    print(f"\rsetup: build {line[:90]}\x1b[K", end="", flush=True)
                elif time.monotonic() - last_note > 30.0:
                    say(f"build {line[:90]}")
                    last_note = time.monotonic()
        code = process.wait()
    if tty:
        print("\r\x1b[K", end="", flush=True)
    if code != 0:
        excerpt = "\n".join(_failure_excerpt(lines))
        raise FleetError(f"{excerpt}\nsetup: build failed (exit {code}); full output in {log_path}")
    seconds = time.monotonic() - started
    if any("no work to do" in line for line in lines):
        say("build ok (up to date)")
    else:
        say(f"build ok ({steps} steps, {seconds:.1f} s)")


def ensure_receive_buffer(path=RMEM_MAX_PATH, wanted=RMEM_WANTED):
    """Raises net.core.rmem_max to `wanted` when it is lower and we may; warns otherwise."""
    try:
        current = int(open(path, encoding="ascii").read().strip())
    except (OSError, ValueError):
        say(f"network: cannot read {path}; LCM receive buffers keep the kernel default")
        return
    if current >= wanted:
        say(f"network ok (rmem_max {current // 1024} KiB)")
        return
    try:
        with open(path, "w", encoding="ascii") as stream:
            stream.write(str(wanted))
        say(f"network ok (rmem_max raised from {current // 1024} to {wanted // 1024} KiB)")
    except OSError:
        say(f"network: rmem_max is {current // 1024} KiB and cannot be raised here; bursts may "
            f"be dropped (as root: sysctl -w net.core.rmem_max={wanted})")


_WRITE_TYPES_PTH = ("import pathlib, sys, sysconfig; "
                    "pathlib.Path(sysconfig.get_paths()['purelib'], 'fleet_lcmtypes.pth')"
                    ".write_text(sys.argv[1] + '\\n')")


def ensure_python_env(build_dir):
    """build/pyenv: a virtual environment with PYTHON_PACKAGES (the Python agent SDK, compare)
    and the SDK (agent/python) installed editable."""
    if os.environ.get("FLEET_SETUP_SKIP_PYTHON") == "1":  # offline machines and setup's own tests
        say("python skipped (FLEET_SETUP_SKIP_PYTHON=1)")
        return
    env_dir = build_dir / "pyenv"
    python = env_dir / "bin" / "python"
    probe = [str(python), "-c", "import " + ", ".join(PYTHON_MODULES)]
    if python.exists() and subprocess.run(probe, stdout=subprocess.DEVNULL,
                                          stderr=subprocess.DEVNULL, check=False).returncode == 0:
        say(f"python ok ({env_dir})")
        return
    say(f"python: creating {env_dir} with {' '.join(PYTHON_PACKAGES)} and agent/python")
    sdk = Path(__file__).resolve().parents[2] / "agent" / "python"
    for command in ([sys.executable, "-m", "venv", str(env_dir)],
                    [str(python), "-m", "pip", "install", "-q", *PYTHON_PACKAGES],
                    [str(python), "-m", "pip", "install", "-q", "-e", str(sdk)],
                    [str(python), "-c", _WRITE_TYPES_PTH, str(build_dir / "lcmtypes" / "python")]):
        result = subprocess.run(command, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                                stderr=subprocess.STDOUT, text=True, check=False)
        if result.returncode != 0:
            tail = "\n".join(result.stdout.splitlines()[-20:])
            raise FleetError(f"{tail}\nsetup: '{' '.join(command)}' failed "
                             f"(exit {result.returncode})")
    say(f"python ok ({env_dir})")


def run_setup(paths, java=False):
    ensure_packages(PACKAGES + JAVA_PACKAGES if java else PACKAGES)
    ensure_receive_buffer()
    configure(paths.root, paths.build_dir, again=java)
    build(paths.build_dir)
    ensure_python_env(paths.build_dir)
