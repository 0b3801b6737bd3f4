"""One tick's robot_sensors_t as plain Python values (SI units, REP-103 frames)."""

import math
from dataclasses import dataclass, field
from typing import List, Tuple

# The seven thesis rays in the order the world publishes them (protocol/sensor_layout.h):
# (name, direction in the robot frame [rad], CCW positive).
_Q = math.pi / 4.0
RAY_LAYOUT = (
    ("front", 0.0), ("front_right_long", -_Q), ("front_right_short", -_Q),
    ("front_left_long", _Q), ("front_left_short", _Q), ("right", -2 * _Q), ("left", 2 * _Q),
)
RAY_NAMES = tuple(name for name, _ in RAY_LAYOUT)
HIT_NONE, HIT_STATIC, HIT_MOVING, HIT_ROBOT = 0, 1, 2, 3  # ray_reading_t.HIT_*


@dataclass(frozen=True)
class Ray:
    name: str            # a RAY_NAMES name, or "ray_<i>" for a scenario's own layout
    angle_rad: float     # direction in the robot frame, CCW positive
    max_range_m: float
    range_m: float       # from the robot centre; max_range_m when nothing was hit
    hit_kind: int        # HIT_NONE, HIT_STATIC, HIT_MOVING or HIT_ROBOT

    @property
    def hit(self):
        return self.hit_kind != HIT_NONE


class Rays(tuple):
    """The rays in the world's order; also by name: `rays.front`, `rays["left"]`."""

    def __getattr__(self, name):
        for ray in self:
            if ray.name == name:
                return ray
        raise AttributeError(f"no ray named {name!r} (rays: {', '.join(r.name for r in self)})")

    def __getitem__(self, key):
        if isinstance(key, str):
            try:
                return self.__getattr__(key)
            except AttributeError as error:
                raise KeyError(str(error)) from None
        return tuple.__getitem__(self, key)


@dataclass(frozen=True)
class Neighbour:
    """A robot the neighbour sensor reports, or with the scenario's
    `sensors.neighbours.moving` a moving obstacle or pedestrian (kind)."""
    robot_id: int       # the robot's id; for the other kinds the obstacle's index
    x_m: float          # its centre relative to this robot, in this robot's frame
    y_m: float
    vx_mps: float       # its velocity over the ground, in this robot's frame
    vy_mps: float
    radius_m: float
    kind: int = 3       # body_t.KIND_ROBOT (3), KIND_MOVING (2) or KIND_PEDESTRIAN (4)


@dataclass(frozen=True)
class Physics:
    """The robot's body and control period, from the world's WELCOME."""
    mass_kg: float
    yaw_inertia_kgm2: float
    lever_arm_m: float
    half_extent_m: float
    radius_m: float
    control_dt_s: float


@dataclass(frozen=True)
class Sensors:
    tick: int
    time_s: float                 # simulated time
    robot_id: int
    x_m: float                    # pose in the world frame
    y_m: float
    yaw_rad: float
    v_mps: float                  # forward speed (robot frame)
    lateral_mps: float
    w_radps: float                # yaw rate, CCW positive
    goal: Tuple[float, float]     # in the world frame [m]
    rays: Rays = field(default_factory=Rays)
    neighbours: List[Neighbour] = field(default_factory=list)

    @property
    def goal_distance_m(self):
        return math.hypot(self.goal[0] - self.x_m, self.goal[1] - self.y_m)

    @property
    def goal_bearing_rad(self):
        """Direction of the goal in the robot frame, in (-pi, pi], CCW positive."""
        heading = math.atan2(self.goal[1] - self.y_m, self.goal[0] - self.x_m)
        return math.atan2(math.sin(heading - self.yaw_rad), math.cos(heading - self.yaw_rad))


def ray_names(angles):
    """The thesis names for the thesis layout (seven rays at its angles), else ray_<i>."""
    if len(angles) == len(RAY_LAYOUT) and all(
            abs(a - expected) < 1e-3 for a, (_, expected) in zip(angles, RAY_LAYOUT)):
        return RAY_NAMES
    return tuple(f"ray_{i}" for i in range(len(angles)))


def from_message(msg):
    """The Sensors of a decoded robot_sensors_t."""
    names = ray_names([r.angle_rad for r in msg.rays])
    rays = Rays(Ray(name, r.angle_rad, r.max_range_m, r.range_m, r.hit_kind)
                for name, r in zip(names, msg.rays))
    neighbours = [Neighbour(n.robot_id, n.rel_x_m, n.rel_y_m, n.vx_mps, n.vy_mps, n.radius_m, n.kind)
                  for n in msg.neighbours]
    return Sensors(msg.tick, msg.sim_time_s, msg.robot_id, msg.x_m, msg.y_m, msg.yaw_rad,
                   msg.vx_mps, msg.vy_mps, msg.yaw_rate_radps, (msg.goal_x_m, msg.goal_y_m), rays,
                   neighbours)


def physics_from_message(msg):
    return Physics(msg.mass_kg, msg.yaw_inertia_kgm2, msg.lever_arm_m, msg.half_extent_m,
                   msg.radius_m, msg.control_dt_s)
