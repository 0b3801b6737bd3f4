"""`tools/fleet scenarios`: the built-in scenarios, one line each (fleet-sim --list-scenarios)."""

import os
import re
import subprocess

from .errors import FleetError

_DESCRIPTION = re.compile(r"^description:\s*(.*?)\s*$")


def parse_listing(text):
    """'name<TAB>description' lines -> [(name, description)]."""
    entries = []
    for line in text.splitlines():
        if not line.strip():
            continue
        name, _, description = line.partition("\t")
        entries.append((name.strip(), description.strip()))
    return entries


def read_descriptions(paths):
    """Fallback while fleet-sim is not built: the top-level description: line of each file."""
    entries = []
    for name in paths.builtin_scenarios():
        description = ""
        with open(paths.scenarios_dir / f"{name}.yaml", encoding="utf-8", errors="replace") as f:
            for line in f:
                match = _DESCRIPTION.match(line)
                if match:
                    description = match.group(1).strip("'\"")
                    break
        entries.append((name, description))
    return entries


def format_table(entries):
    width = max([len("scenario")] + [len(name) for name, _ in entries])
    lines = [f"{'scenario'.ljust(width)}  description"]
    lines += [f"{name.ljust(width)}  {description}".rstrip() for name, description in entries]
    return lines


def scenarios_command(paths):
    if os.access(paths.sim_exe, os.X_OK):
        result = subprocess.run([str(paths.sim_exe), "--list-scenarios", str(paths.scenarios_dir)],
                                stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                                stderr=subprocess.PIPE, text=True, check=False, timeout=120)
        if result.returncode != 0:
            lines = [line for line in result.stderr.splitlines() if line.strip()]
            raise FleetError(lines[-1] if lines else
                             f"fleet-sim --list-scenarios failed (exit {result.returncode})")
        entries = parse_listing(result.stdout)
    else:
        entries = read_descriptions(paths)
        print(f"(fleet-sim not built: descriptions read from {paths.scenarios_dir})")
    if not entries:
        raise FleetError(f"no scenarios found in {paths.scenarios_dir}")
    for line in format_table(entries):
        print(line)
    return 0
