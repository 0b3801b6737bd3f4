"""`tools/fleet export LOG --mcap OUT.mcap`: an LCM log of a run to an MCAP file that Foxglove
opens: the 3D scene, robot frames and per-robot plots of foxglove_scene.py, JSON-encoded against
the JSON schemas in foxglove_schemas/, each message at its frame's simulated time.

Reads the log with the PyPI `lcm` package's EventLog and the generated Python message types
(build/lcmtypes/python); writes with the PyPI `mcap` package; both in build/pyenv (re-executed
there when this interpreter lacks them)."""

import argparse
import json
import os
import sys
from pathlib import Path

from . import foxglove_scene as scene
from . import pyenv
from .errors import EXIT_FAILED, EXIT_OK, EXIT_USAGE, FleetError

SCHEMA_DIR = Path(__file__).resolve().parent / "foxglove_schemas"
SCHEMA_FILES = {scene.SCENE_UPDATE: "SceneUpdate.json",
                scene.FRAME_TRANSFORMS: "FrameTransforms.json",
                scene.ROBOT_PLOT: "RobotPlot.json"}
WORLD_CHANNEL = "FLEET_WORLD"
# Channels whose messages carry the static boxes (scene.static_boxes), with their type's name in
# the generated package: a FLEET_SCENE message with a body list is one more line here.
SCENE_CHANNEL = "FLEET_SCENE"
# Where the statics come from: FLEET_SCENE (scene_t.statics); FLEET_WORLD held them in older logs.
STATIC_CHANNELS = {SCENE_CHANNEL: "scene_t", WORLD_CHANNEL: "world_state_t"}

DESCRIPTION = """\
Converts an LCM log of a run (tools/fleet run writes DIR/run.lcmlog) into an MCAP file for
Foxglove (foxglove.dev): open OUT.mcap there, then load the layout docs/foxglove_layout.json.
Topics, every message stamped with its tick's simulated time:
  /tf               foxglove.FrameTransforms  map -> base_link_<id> (REP-103 frames)
  /scene/static     foxglove.SceneUpdate      walls and static boxes (once, or when they change)
  /scene/moving     foxglove.SceneUpdate      moving obstacles (cubes), pedestrians (cylinders)
  /scene/robots     foxglove.SceneUpdate      robots (red while avoiding), rays, goals
  /robot_<id>/plot  fleet.RobotPlot           speed_mps, behavior, clearance_m, goal_distance_m
One /tf, /scene/moving, /scene/robots and /robot_<id>/plot message per FLEET_WORLD frame. A
truncated or partly corrupt log exports what it can and says what it skipped."""


def make_parser():
    parser = argparse.ArgumentParser(
        prog="tools/fleet export", description=DESCRIPTION,
        formatter_class=lambda prog: argparse.RawDescriptionHelpFormatter(prog, width=100))
    parser.add_argument("log", metavar="LOG", help="an LCM log (e.g. runs/demo/run.lcmlog)")
    parser.add_argument("--mcap", metavar="OUT.mcap", required=True,
                        help="the MCAP file to write (replaced when it exists)")
    return parser


def load_schemas():
    return {name: (SCHEMA_DIR / file).read_bytes() for name, file in SCHEMA_FILES.items()}


def import_types(paths):
    """The generated Python package `fleet` of build/lcmtypes/python."""
    types_dir = paths.build_dir / "lcmtypes" / "python"
    if not (types_dir / "fleet" / "world_state_t.py").is_file():
        raise FleetError(f"the Python message types are not built ({types_dir} missing): run "
                         "tools/fleet setup", EXIT_USAGE)
    sys.path.insert(0, str(types_dir))
    import fleet  # noqa: E402 (generated, found through the path above)
    return fleet


class McapOut:
    """One MCAP file: a schema and a channel registered on a topic's first message."""

    def __init__(self, stream, schemas):
        from mcap.writer import Writer
        self.writer = Writer(stream)
        self.writer.start(profile="", library="fleet export")
        self.schemas = schemas
        self.schema_ids = {}
        self.channel_ids = {}
        self.counts = {}

    def add(self, topic, log_time_ns, message):
        channel = self.channel_ids.get(topic)
        if channel is None:
            name = scene.topic_schema(topic)
            if name not in self.schema_ids:
                self.schema_ids[name] = self.writer.register_schema(
                    name=name, encoding="jsonschema", data=self.schemas[name])
            channel = self.writer.register_channel(topic=topic, message_encoding="json",
                                                   schema_id=self.schema_ids[name])
            self.channel_ids[topic] = channel
        sequence = self.counts.get(topic, 0)
        self.writer.add_message(channel_id=channel, log_time=log_time_ns,
                                publish_time=log_time_ns, sequence=sequence,
                                data=json.dumps(message, separators=(",", ":")).encode())
        self.counts[topic] = sequence + 1

    def finish(self):
        self.writer.finish()


def export(log_path, out, fleet_types):
    """Writes every frame of the log to `out` (an McapOut); returns (frames, skipped, first and
    last simulated time [s])."""
    import lcm
    decoders = {WORLD_CHANNEL: fleet_types.world_state_t}
    decoders.update({c: getattr(fleet_types, t) for c, t in STATIC_CHANNELS.items()
                     if hasattr(fleet_types, t)})
    frames, skipped, first, last = 0, 0, None, None
    published_static = None
    last_utime = 0
    try:
        log = lcm.EventLog(str(log_path), "r")
    except (OSError, IOError) as error:
        raise FleetError(f"cannot read {log_path}: {error}", EXIT_USAGE) from None
    try:
        for event in log:
            decoder = decoders.get(event.channel)
            if decoder is None:
                continue
            try:
                message = decoder.decode(event.data)
            except Exception:  # noqa: BLE001 (another fingerprint, a cut message: any decode error)
                skipped += 1
                continue
            utime = getattr(message, "utime", last_utime)
            if event.channel in STATIC_CHANNELS:
                boxes = scene.static_boxes(message)
                key = scene.static_key(boxes)
                if boxes and key != published_static:
                    out.add(scene.STATIC_TOPIC, scene.log_time_ns(utime),
                            scene.static_update(utime, boxes))
                    published_static = key
            if event.channel != WORLD_CHANNEL:
                continue
            for topic, payload in scene.tick_messages(message):
                out.add(topic, scene.log_time_ns(message.utime), payload)
            frames += 1
            last_utime = message.utime
            first = message.sim_time_s if first is None else first
            last = message.sim_time_s
    except (OSError, IOError, ValueError) as error:  # a truncated or corrupt tail
        print(f"export: warning: stopped reading {log_path}: {error}", file=sys.stderr)
    finally:
        log.close()
    return frames, skipped, first, last


def export_command(paths, argv):
    args = make_parser().parse_args(argv)
    log_path = Path(args.log)
    if not log_path.is_file():
        raise FleetError(f"log '{args.log}' not found", EXIT_USAGE)
    out_path = Path(args.mcap)
    if out_path.suffix != ".mcap":
        raise FleetError(f"--mcap '{args.mcap}': expected a file name ending in .mcap",
                         EXIT_USAGE)
    if not out_path.resolve().parent.is_dir():
        raise FleetError(f"--mcap '{args.mcap}': directory {out_path.resolve().parent} does "
                         "not exist", EXIT_USAGE)
    pyenv.ensure_modules(paths, "export", argv, ["lcm", "mcap"])
    fleet_types = import_types(paths)
    schemas = load_schemas()
    tmp_path = out_path.with_name(out_path.name + ".tmp")
    try:
        with open(tmp_path, "wb") as stream:
            out = McapOut(stream, schemas)
            frames, skipped, first, last = export(log_path, out, fleet_types)
            out.finish()
    except OSError as error:
        tmp_path.unlink(missing_ok=True)
        raise FleetError(f"cannot write {out_path}: {error.strerror}", EXIT_FAILED) from None
    except BaseException:
        tmp_path.unlink(missing_ok=True)
        raise
    if frames == 0:
        tmp_path.unlink(missing_ok=True)
        raise FleetError(f"no {WORLD_CHANNEL} frame in {log_path}: nothing to export",
                         EXIT_FAILED)
    os.replace(tmp_path, out_path)
    messages = sum(out.counts.values())
    if skipped:
        print(f"export: skipped {skipped} message(s) that did not decode", file=sys.stderr)
    print(f"export: {out_path}: {frames} ticks (sim {first:.2f}-{last:.2f} s), {messages} "
          f"messages on {len(out.counts)} topics")
    return EXIT_OK
