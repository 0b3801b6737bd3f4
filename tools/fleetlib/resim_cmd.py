"""tools/fleet resim: re-simulate a recorded lockstep run from its log, and compare frame by frame;
or, from a tick on, hand robots to another controller (the counterfactual)."""

import argparse
import subprocess
import sys
from datetime import datetime
from pathlib import Path

from . import export_cmd, pyenv
from .errors import EXIT_FAILED, EXIT_USAGE, FleetError

DESCRIPTION = """\
Re-simulates the run recorded in LOG (a tools/fleet run log of a lockstep run): the scenario's
text, seed and flags come from the log's FLEET_SCENE message; the world is fed the recorded
commands instead of agents; every FLEET_WORLD frame is compared with the log's.

  tools/fleet resim runs/x/run.lcmlog                      exit 0 "identical", or exit 1 naming
                                                           the first tick and body that differ
  tools/fleet resim LOG --from-tick K --robot I --controller NAME [--param N=V] [--video]
      replays the recorded commands up to tick K, then robot I (repeatable) is driven by a live
      in-process agent with that controller (it has seen every sensor message since the start);
      the others keep their recorded commands (--live-all: every robot goes live). Writes a new
      log, summary and, with --video, a video; says where the runs part.

Exit 0 identical (or a counterfactual that ran), 1 a frame differs (or the re-run failed), 2 the
log cannot be re-simulated (no FLEET_SCENE, a realtime run, no commands: an --inproc run) or bad
flags."""

SCENE_CHANNEL = "FLEET_SCENE"
COMMAND_CHANNEL_PREFIX = "FLEET_COMMAND_"  # one robot's, or a batch's (FLEET_COMMAND_BATCH_<first>)
WORLD_CHANNEL = "FLEET_WORLD"


def make_parser():
    parser = argparse.ArgumentParser(
        prog="tools/fleet resim", description=DESCRIPTION,
        formatter_class=lambda prog: argparse.RawDescriptionHelpFormatter(prog, width=100))
    parser.add_argument("log", metavar="LOG", help="a run's log (DIR/run.lcmlog)")
    parser.add_argument("--out", metavar="DIR", help="default runs/resim-<timestamp>")
    parser.add_argument("--from-tick", type=int, metavar="K",
                        help="hand --robot (or every robot, --live-all) to a live agent from tick K")
    parser.add_argument("--robot", type=int, action="append", default=[], metavar="I",
                        help="with --from-tick: the robot to hand over (repeatable)")
    parser.add_argument("--live-all", action="store_true", help="with --from-tick: every robot")
    parser.add_argument("--controller", metavar="NAME", help="the live agents' controller")
    parser.add_argument("--param", action="append", default=[], metavar="NAME=VALUE",
                        help="the live agents' controller parameter (repeatable)")
    parser.add_argument("--video", action="store_true", help="render DIR/video.mp4 afterwards")
    return parser


def read_log(log_path, fleet_types, counts=None):
    """(the first FLEET_SCENE, [FLEET_WORLD bytes by order]) of a log; `counts`, when given,
    gets the number of command messages (FLEET_COMMAND_*) under "commands"."""
    import lcm
    scene, frames = None, []
    commands = 0
    try:
        log = lcm.EventLog(str(log_path), "r")
    except (OSError, IOError) as error:
        raise FleetError(f"cannot read {log_path}: {error}", EXIT_USAGE) from None
    try:
        for event in log:
            if event.channel == WORLD_CHANNEL:
                frames.append(bytes(event.data))
            elif event.channel.startswith(COMMAND_CHANNEL_PREFIX):
                commands += 1
            elif event.channel == SCENE_CHANNEL and scene is None:
                try:
                    scene = fleet_types.scene_t.decode(event.data)
                except ValueError:
                    pass
    except (OSError, IOError, ValueError) as error:
        print(f"resim: warning: stopped reading {log_path}: {error}", file=sys.stderr)
    finally:
        log.close()
    if counts is not None:
        counts["commands"] = commands
    return scene, frames


def describe_difference(a, b, fleet_types):
    """What differs first between two FLEET_WORLD frames, in words."""
    wa = fleet_types.world_state_t.decode(a)
    wb = fleet_types.world_state_t.decode(b)
    for ra, rb in zip(wa.robots, wb.robots):
        for field in ("status", "behavior", "speed_mps", "active_rays_mask"):
            if getattr(ra, field) != getattr(rb, field):
                return (f"robot {ra.robot_id} {field} {getattr(ra, field)} in the log, "
                        f"{getattr(rb, field)} re-simulated")
    for ba, bb in zip(wa.bodies, wb.bodies):
        for field in ("x_m", "y_m", "yaw_rad"):
            if getattr(ba, field) != getattr(bb, field):
                what = {3: "robot", 2: "moving obstacle", 4: "pedestrian"}.get(ba.kind, "body")
                return (f"{what} {ba.id} {field} {getattr(ba, field):.6f} in the log, "
                        f"{getattr(bb, field):.6f} re-simulated")
    if len(wa.bodies) != len(wb.bodies) or len(wa.robots) != len(wb.robots):
        return "the number of bodies or robots"
    return "the ray readings"


def first_difference(old, new):
    for tick, (a, b) in enumerate(zip(old, new)):
        if a != b:
            return tick
    return None if len(old) == len(new) else min(len(old), len(new))


def resim_command(paths, argv):
    args = make_parser().parse_args(argv)
    log_path = Path(args.log).resolve()
    if not log_path.is_file():
        raise FleetError(f"log '{args.log}' not found", EXIT_USAGE)
    taking_over = args.from_tick is not None
    if taking_over and args.from_tick < 0:
        raise FleetError(f"--from-tick {args.from_tick}: expected a tick >= 0", EXIT_USAGE)
    if taking_over and not (args.robot or args.live_all):
        raise FleetError("--from-tick needs --robot I (repeatable) or --live-all", EXIT_USAGE)
    if not taking_over and (args.robot or args.live_all or args.controller or args.param):
        raise FleetError("--robot, --live-all, --controller and --param need --from-tick K",
                         EXIT_USAGE)
    pyenv.ensure_modules(paths, "resim", argv, ["lcm"])
    fleet_types = export_cmd.import_types(paths)
    counts = {}
    scene, old_frames = read_log(log_path, fleet_types, counts)
    if scene is None:
        raise FleetError(f"{log_path}: no FLEET_SCENE message: the log's scenario cannot be "
                         "reconstructed (recorded before Fleet recorded its scenes?)", EXIT_USAGE)
    if scene.mode != "lockstep":
        raise FleetError(f"{log_path}: a {scene.mode} run: only lockstep runs can be "
                         "re-simulated (a realtime run depends on the wall clock)", EXIT_USAGE)
    if not old_frames:
        raise FleetError(f"{log_path}: no FLEET_WORLD frame to compare with", EXIT_USAGE)
    if counts["commands"] == 0:
        raise FleetError(f"{log_path}: no FLEET_COMMAND message to replay (a run with --inproc keeps "
                         "its commands inside the world): record it without --inproc to "
                         "re-simulate it", EXIT_USAGE)
    if taking_over and args.from_tick >= len(old_frames):
        raise FleetError(f"--from-tick {args.from_tick}: the log has ticks 0..{len(old_frames) - 1}",
                         EXIT_USAGE)
    robots = fleet_types.world_state_t.decode(old_frames[0]).num_robots
    for robot in args.robot:
        if not 0 <= robot < robots:
            raise FleetError(f"--robot {robot}: the run has robots 0..{robots - 1}", EXIT_USAGE)

    out_dir = Path(args.out).resolve() if args.out else (
        paths.runs_dir / f"resim-{datetime.now().strftime('%Y%m%d-%H%M%S')}")
    scenario_dir = out_dir / "scenario"
    scenario_dir.mkdir(parents=True, exist_ok=True)
    scenario_file = scenario_dir / (scene.scenario_file or f"{scene.scenario}.yaml")
    scenario_file.write_text(scene.scenario_text)

    argv = [sys.executable, str(paths.root / "tools" / "fleet"), "run", str(scenario_file),
            *scene.world_args, "--mode", "lockstep", "--run-id", scene.run_id,
            "--out", str(out_dir), "--replay", str(log_path)]
    if taking_over:
        argv += ["--takeover-tick", str(args.from_tick)]
        for robot in (range(robots) if args.live_all else sorted(set(args.robot))):
            argv += ["--takeover-robot", str(robot)]
        if args.controller:
            argv += ["--controller", args.controller]
        for param in args.param:
            argv += ["--param", param]
    if args.video:
        argv += ["--video"]
    print(f"resim: {scene.scenario} (seed {scene.seed}, {len(old_frames)} ticks recorded) "
          f"-> {out_dir}", flush=True)
    run = subprocess.run(argv)
    if run.returncode not in (0, 1):
        raise FleetError(f"resim: the re-run failed (tools/fleet run exit {run.returncode})",
                         EXIT_FAILED)
    _, new_frames = read_log(out_dir / "run.lcmlog", fleet_types)
    tick = first_difference(old_frames, new_frames)
    if taking_over:
        if tick is None:
            print(f"resim: robot(s) taken over at tick {args.from_tick}: the run is identical to "
                  "the recorded one")
        else:
            print(f"resim: ticks 0..{tick - 1} identical; the runs part at tick {tick}"
                  + (f": {describe_difference(old_frames[tick], new_frames[tick], fleet_types)}"
                     if tick < min(len(old_frames), len(new_frames)) else
                     f" (the log has {len(old_frames)} ticks, the re-run {len(new_frames)})"))
        return 0
    if tick is None:
        print(f"resim: identical: {len(new_frames)} FLEET_WORLD frames equal the log's")
        return 0
    if tick >= min(len(old_frames), len(new_frames)):
        print(f"resim: differs: the log has {len(old_frames)} frames, the re-run "
              f"{len(new_frames)} (equal up to tick {tick - 1})")
    else:
        print(f"resim: differs at tick {tick}: "
              f"{describe_difference(old_frames[tick], new_frames[tick], fleet_types)}")
    return EXIT_FAILED
