"""Where things are: everything is found from this file's location, never from a machine path."""

import os
from pathlib import Path

from .errors import EXIT_USAGE, FleetError

# tools/fleetlib/paths.py -> the project root is two levels up.
PROJECT_ROOT = Path(__file__).resolve().parent.parent.parent


class Paths:
    """The project's directories and executables; FLEET_BUILD_DIR overrides the build dir."""

    def __init__(self, root=PROJECT_ROOT, build_dir=None):
        self.root = Path(root)
        if build_dir is None:
            build_dir = os.environ.get("FLEET_BUILD_DIR") or self.root / "build"
        self.build_dir = Path(build_dir).resolve()
        self.scenarios_dir = self.root / "scenarios"
        self.runs_dir = self.root / "runs"
        self.sim_exe = self.build_dir / "sim" / "fleet-sim"
        self.agent_exe = self.build_dir / "agent" / "fleet-agent"
        self.render_exe = self.build_dir / "tools" / "render" / "fleet-render"
        self.logger_exe = self.build_dir / "tools" / "logger" / "fleet-logger"
        self.logcheck_exe = self.build_dir / "tools" / "logcheck" / "fleet-logcheck"
        self.python = self.build_dir / "pyenv" / "bin" / "python"

    def require(self, exe):
        """Returns `exe` as a string, or raises a FleetError saying how to build it."""
        if not os.access(exe, os.X_OK):
            raise FleetError(f"{exe.name} is not built ({exe} missing): run tools/fleet setup",
                             EXIT_USAGE)
        return str(exe)

    def builtin_scenarios(self):
        """Names of the scenarios/<name>.yaml files, sorted."""
        if not self.scenarios_dir.is_dir():
            return []
        return sorted(p.stem for p in self.scenarios_dir.glob("*.yaml"))

    def resolve_scenario(self, name_or_path):
        """A file path (taken as is when it exists or looks like a path) or a built-in name."""
        as_path = Path(name_or_path)
        if as_path.is_file():
            return as_path.resolve()
        looks_like_path = "/" in name_or_path or name_or_path.endswith((".yaml", ".yml"))
        if not looks_like_path:
            builtin = self.scenarios_dir / f"{name_or_path}.yaml"
            if builtin.is_file():
                return builtin
        names = ", ".join(self.builtin_scenarios()) or "(none found)"
        what = "scenario file" if looks_like_path else "scenario"
        raise FleetError(f"{what} '{name_or_path}' not found; built-in scenarios: {names}",
                         EXIT_USAGE)
