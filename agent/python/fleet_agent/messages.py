"""Finds Fleet's generated LCM message types (the Python package `fleet`, written by lcm-gen into
<build>/lcmtypes/python) and imports them.

Looked for, in order: already importable (PYTHONPATH, or the .pth file `tools/fleet setup`
puts into build/pyenv); the directory in $FLEET_LCMTYPES_PATH; <source tree>/build/lcmtypes/python
when this package is used from the source tree (pip install -e).
"""

import importlib
import os
import sys
from pathlib import Path

ENV_VAR = "FLEET_LCMTYPES_PATH"
_NAMES = ("hello_t", "robot_command_t", "robot_sensors_t", "run_control_t")


class TypesNotFound(ImportError):
    pass


def _candidates():
    env = os.environ.get(ENV_VAR)
    if env:
        yield Path(env)
    yield Path(__file__).resolve().parents[3] / "build" / "lcmtypes" / "python"


def _import():
    importlib.import_module("fleet")
    return {name: getattr(importlib.import_module("fleet." + name), name) for name in _NAMES}


def load_types():
    """{name: class} of the message types the agent uses; TypesNotFound says how to get them."""
    try:
        return _import()
    except (ImportError, AttributeError):
        pass
    for path in _candidates():
        if (path / "fleet" / "robot_command_t.py").is_file():
            sys.path.insert(0, str(path))
            sys.modules.pop("fleet", None)
            return _import()
    raise TypesNotFound(
        "fleet_agent: Fleet's generated LCM types (package 'fleet') are not importable: build "
        "Fleet (tools/fleet setup) and set " + ENV_VAR + "=<build>/lcmtypes/python")
