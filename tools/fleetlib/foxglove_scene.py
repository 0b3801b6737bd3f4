"""The pure half of `tools/fleet export --mcap`: one decoded FLEET_WORLD frame in, the Foxglove
messages of that tick out, as (topic, dict) pairs for the JSON encoding. No I/O, no clock.

Frames follow REP-103: "map" is the world frame (x east, y north, z up, metres), robot i's body
frame is "base_link_<i>" (x forward, y left). Every timestamp is the frame's simulated time.

Topics (TOPICS: topic -> schema name):
  /tf             foxglove.FrameTransforms  map -> base_link_<i>, every tick
  /scene/static   foxglove.SceneUpdate      walls and static boxes, whenever they change
  /scene/moving   foxglove.SceneUpdate      moving obstacles and pedestrians, every tick
  /scene/robots   foxglove.SceneUpdate      robot bodies, rays (arrows) and goals, every tick
  /robot_<i>/plot fleet.RobotPlot           speed, behaviour, clearance, ..., every tick
"""

import math

# body_t.KIND_*, robot_state_t.STATUS_*, robot_command_t.BEHAVIOR_*, ray_reading_t.HIT_* (the
# lcmtypes/*.lcm constants; repeated here so this module needs no generated code).
KIND_STATIC, KIND_MOVING, KIND_ROBOT, KIND_PEDESTRIAN = 1, 2, 3, 4
BEHAVIOR_GOAL_SEEKING = 0
BEHAVIOR_NAMES = ["goal_seeking", "forward_move", "backward_move", "follow_wall", "very_close",
                  "stop"]
STATUS_NAMES = ["running", "reached", "stuck", "lost"]
HIT_NONE = 0

MAP_FRAME = "map"
TF_TOPIC, STATIC_TOPIC, MOVING_TOPIC, ROBOTS_TOPIC = ("/tf", "/scene/static", "/scene/moving",
                                                      "/scene/robots")
SCENE_UPDATE, FRAME_TRANSFORMS, ROBOT_PLOT = ("foxglove.SceneUpdate", "foxglove.FrameTransforms",
                                              "fleet.RobotPlot")
TOPICS = {TF_TOPIC: FRAME_TRANSFORMS, STATIC_TOPIC: SCENE_UPDATE, MOVING_TOPIC: SCENE_UPDATE,
          ROBOTS_TOPIC: SCENE_UPDATE}

STATIC_COLOR = (0.55, 0.55, 0.58, 1.0)
MOVING_COLOR = (1.0, 0.5, 0.05, 1.0)
PEDESTRIAN_COLOR = (0.58, 0.40, 0.74, 1.0)
AVOIDING_COLOR = (0.84, 0.15, 0.16, 1.0)  # a robot not goal seeking, as in the renderer
RAY_COLOR, ACTIVE_RAY_COLOR = (0.3, 0.6, 1.0, 0.5), (1.0, 0.2, 0.2, 0.9)
ROBOT_PALETTE = [(0.12, 0.47, 0.71), (0.17, 0.63, 0.17), (0.58, 0.40, 0.74), (0.09, 0.75, 0.81),
                 (0.74, 0.74, 0.13), (0.55, 0.34, 0.29), (0.89, 0.47, 0.76), (0.5, 0.5, 0.5)]
GOAL_DIAMETER_M = 0.5
RAY_SHAFT_M, RAY_HEAD_M = 0.03, 0.1


def plot_topic(robot_id):
    return f"/robot_{robot_id}/plot"


def robot_frame(robot_id):
    return f"base_link_{robot_id}"


def stamp(utime_us):
    """A Foxglove time {sec, nsec} from simulated microseconds."""
    sec, rest_us = divmod(int(utime_us), 1_000_000)
    return {"sec": sec, "nsec": rest_us * 1000}


def log_time_ns(utime_us):
    return int(utime_us) * 1000


def yaw_quaternion(yaw_rad):
    return {"x": 0.0, "y": 0.0, "z": math.sin(yaw_rad / 2.0), "w": math.cos(yaw_rad / 2.0)}


def _color(rgba):
    return dict(zip("rgba", (float(c) for c in rgba)))


def _pose(x, y, z, yaw_rad=0.0):
    return {"position": {"x": float(x), "y": float(y), "z": float(z)},
            "orientation": yaw_quaternion(yaw_rad)}


def _cube(body, rgba):
    return {"pose": _pose(body.x_m, body.y_m, body.z_m, body.yaw_rad),
            "size": {"x": 2.0 * body.half_x_m, "y": 2.0 * body.half_y_m, "z": 2.0 * body.half_z_m},
            "color": _color(rgba)}


def _entity(utime_us, entity_id, frame_id=MAP_FRAME, **primitives):
    entity = {"timestamp": stamp(utime_us), "frame_id": frame_id, "id": entity_id,
              "lifetime": {"sec": 0, "nsec": 0}, "frame_locked": frame_id != MAP_FRAME}
    entity.update(primitives)
    return entity


def static_boxes(message):
    """The walls and static boxes of a FLEET_SCENE message (scene_t.statics), or of a FLEET_WORLD
    frame of a log written before the scene was split out (its statics were in every frame)."""
    bodies = getattr(message, "statics", None)
    if bodies is None:
        bodies = getattr(message, "bodies", [])
    return [b for b in bodies if b.kind == KIND_STATIC]


def static_key(boxes):
    """What identifies a static scene: it is published again only when this changes."""
    return tuple((b.id, round(b.x_m, 4), round(b.y_m, 4), round(b.yaw_rad, 4),
                  round(b.half_x_m, 4), round(b.half_y_m, 4), round(b.half_z_m, 4)) for b in boxes)


def static_update(utime_us, boxes):
    """/scene/static: every static box as one entity (replacing the previous static scene)."""
    return {"deletions": [{"timestamp": stamp(utime_us), "type": 1, "id": ""}],
            "entities": [_entity(utime_us, "static",
                                 cubes=[_cube(b, STATIC_COLOR) for b in boxes])]}


def moving_update(world):
    """/scene/moving: moving obstacles as cubes, pedestrians as upright cylinders."""
    cubes = [_cube(b, MOVING_COLOR) for b in world.bodies if b.kind == KIND_MOVING]
    cylinders = [dict(_cube(b, PEDESTRIAN_COLOR), bottom_scale=1.0, top_scale=1.0)
                 for b in world.bodies if b.kind == KIND_PEDESTRIAN]
    return {"deletions": [],
            "entities": [_entity(world.utime, "moving", cubes=cubes, cylinders=cylinders)]}


def robot_color(robot_id, behavior):
    """The robot's own colour, red while a rule other than goal seeking (or stop) drives it."""
    if behavior != BEHAVIOR_GOAL_SEEKING and behavior < len(BEHAVIOR_NAMES) - 1:
        return AVOIDING_COLOR
    return ROBOT_PALETTE[robot_id % len(ROBOT_PALETTE)] + (1.0,)


def _robot_bodies(world):
    return {b.id: b for b in world.bodies if b.kind == KIND_ROBOT}


def _rays(robot, height_m):
    arrows = []
    for index, ray in enumerate(robot.rays):
        active = bool(robot.active_rays_mask >> index & 1)
        length = max(0.0, float(ray.range_m))
        head = min(RAY_HEAD_M, length)
        arrows.append({"pose": _pose(0.0, 0.0, height_m, ray.angle_rad),
                       "shaft_length": length - head, "shaft_diameter": RAY_SHAFT_M,
                       "head_length": head, "head_diameter": 2.5 * RAY_SHAFT_M,
                       "color": _color(ACTIVE_RAY_COLOR if active else RAY_COLOR)})
    return arrows


def robots_update(world):
    """/scene/robots: per robot its body and rays in base_link_<i> (frame locked, so they follow
    /tf) and its goal as a sphere in map."""
    bodies = _robot_bodies(world)
    entities = []
    for robot in world.robots:
        body = bodies.get(robot.robot_id)
        frame = robot_frame(robot.robot_id)
        half = (body.half_x_m, body.half_y_m, body.half_z_m) if body else (0.25, 0.25, 0.25)
        cube = {"pose": _pose(0.0, 0.0, 0.0),
                "size": {"x": 2.0 * half[0], "y": 2.0 * half[1], "z": 2.0 * half[2]},
                "color": _color(robot_color(robot.robot_id, robot.behavior))}
        entities.append(_entity(world.utime, f"robot_{robot.robot_id}", frame, cubes=[cube],
                                arrows=_rays(robot, 0.0)))
        goal = {"pose": _pose(robot.goal_x_m, robot.goal_y_m, GOAL_DIAMETER_M / 2.0),
                "size": {k: GOAL_DIAMETER_M for k in "xyz"},
                "color": _color(ROBOT_PALETTE[robot.robot_id % len(ROBOT_PALETTE)] + (0.6,))}
        entities.append(_entity(world.utime, f"goal_{robot.robot_id}", spheres=[goal]))
    return {"deletions": [], "entities": entities}


def transforms(world):
    """/tf: map -> base_link_<i> for every robot with a body in the frame."""
    bodies = _robot_bodies(world)
    return {"transforms": [
        {"timestamp": stamp(world.utime), "parent_frame_id": MAP_FRAME,
         "child_frame_id": robot_frame(robot.robot_id),
         "translation": {"x": float(bodies[robot.robot_id].x_m),
                         "y": float(bodies[robot.robot_id].y_m),
                         "z": float(bodies[robot.robot_id].z_m)},
         "rotation": yaw_quaternion(bodies[robot.robot_id].yaw_rad)}
        for robot in world.robots if robot.robot_id in bodies]}


def _name(names, index):
    return names[index] if 0 <= index < len(names) else str(index)


def robot_plot(world, robot, body):
    ranges = [float(r.range_m) for r in robot.rays]
    goal = (math.hypot(robot.goal_x_m - body.x_m, robot.goal_y_m - body.y_m)
            if body is not None else None)
    return {"timestamp": stamp(world.utime), "tick": int(world.tick),
            "robot_id": int(robot.robot_id), "speed_mps": float(robot.speed_mps),
            "behavior": int(robot.behavior),
            "behavior_name": _name(BEHAVIOR_NAMES, robot.behavior),
            "status": int(robot.status), "status_name": _name(STATUS_NAMES, robot.status),
            "clearance_m": min(ranges) if ranges else None,
            "goal_distance_m": goal,
            "active_rays": bin(robot.active_rays_mask & 0xFFFFFFFF).count("1")}


def tick_messages(world):
    """Every per-tick message of one FLEET_WORLD frame: [(topic, dict)], /tf first."""
    bodies = _robot_bodies(world)
    messages = [(TF_TOPIC, transforms(world)), (MOVING_TOPIC, moving_update(world)),
                (ROBOTS_TOPIC, robots_update(world))]
    messages += [(plot_topic(r.robot_id), robot_plot(world, r, bodies.get(r.robot_id)))
                 for r in world.robots]
    return messages


def topic_schema(topic):
    return TOPICS.get(topic) or (ROBOT_PLOT if topic.endswith("/plot") else None)
