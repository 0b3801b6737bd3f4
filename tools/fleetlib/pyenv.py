"""Commands that need PyPI packages (matplotlib, mcap, lcm) run under build/pyenv's interpreter,
made by `tools/fleet setup`: when the interpreter running tools/fleet lacks them, the command
re-executes itself there once."""

import importlib.util
import os

from .errors import EXIT_USAGE, FleetError

_REEXEC_ENV = "FLEET_PYENV_REEXEC"


def ensure_modules(paths, command, argv, modules):
    """Returns when every module imports here; else re-runs `tools/fleet COMMAND ARGV` under
    build/pyenv/bin/python, or raises a FleetError saying how to get them."""
    if all(importlib.util.find_spec(name) for name in modules):
        os.environ.pop(_REEXEC_ENV, None)  # the children (tools/fleet run ...) start afresh
        return
    if os.environ.get(_REEXEC_ENV) != "1" and paths.python.exists():
        env = dict(os.environ, **{_REEXEC_ENV: "1"})
        os.execve(str(paths.python), [str(paths.python), str(paths.root / "tools" / "fleet"),
                                      command, *argv], env)
    missing = [name for name in modules if not importlib.util.find_spec(name)]
    raise FleetError(f"{command} needs the Python package(s) {', '.join(missing)} of "
                     f"{paths.python.parent.parent}: run tools/fleet setup", EXIT_USAGE)
