import math

import pytest

from fleet_agent import RAY_NAMES, Sensors
from fleet_agent.sensors import from_message, physics_from_message, ray_names


def sensors_msg(types, angles=None, hit_front=True):
    msg = types["robot_sensors_t"]()
    msg.tick, msg.sim_time_s, msg.robot_id, msg.run_id = 7, 0.125, 2, "r"
    msg.x_m, msg.y_m, msg.yaw_rad = 1.0, 2.0, math.pi / 2
    msg.vx_mps, msg.vy_mps, msg.yaw_rate_radps = 0.5, -0.1, 0.25
    msg.goal_x_m, msg.goal_y_m = 1.0, 12.0
    ray_t = __import__("fleet.ray_reading_t", fromlist=["ray_reading_t"]).ray_reading_t
    q = math.pi / 4
    layout = angles if angles is not None else [0.0, -q, -q, q, q, -2 * q, 2 * q]
    for i, angle in enumerate(layout):
        ray = ray_t()
        ray.angle_rad, ray.max_range_m = angle, 8.0
        ray.range_m, ray.hit_kind = (2.0, 1) if (i == 0 and hit_front) else (8.0, 0)
        msg.rays.append(ray)
    msg.num_rays = len(msg.rays)
    return msg


def test_sensors_are_plain_values_with_named_rays(types):
    msg = types["robot_sensors_t"].decode(sensors_msg(types).encode())  # as the wire gives them
    s = from_message(msg)
    assert isinstance(s, Sensors)
    assert (s.tick, s.time_s, s.robot_id) == (7, 0.125, 2)
    assert (s.x_m, s.y_m, s.v_mps, s.lateral_mps, s.w_radps) == (1.0, 2.0, 0.5, -0.1, 0.25)
    assert s.goal == (1.0, 12.0)
    assert [r.name for r in s.rays] == list(RAY_NAMES)
    assert s.rays.front.hit and s.rays.front.range_m == 2.0
    assert s.rays["left"] is s.rays[6] and not s.rays.left.hit
    assert s.neighbours == []


def test_goal_distance_and_bearing_in_the_robot_frame(types):
    s = from_message(sensors_msg(types))
    assert s.goal_distance_m == pytest.approx(10.0)
    assert s.goal_bearing_rad == pytest.approx(0.0, abs=1e-12)  # facing +y, goal straight ahead


def test_a_scenarios_own_layout_gets_numbered_names(types):
    s = from_message(sensors_msg(types, angles=[0.0, 1.0, -1.0]))
    assert [r.name for r in s.rays] == ["ray_0", "ray_1", "ray_2"]
    assert ray_names([]) == ()


def test_an_unknown_ray_name_says_which_exist(types):
    s = from_message(sensors_msg(types))
    with pytest.raises(AttributeError, match="no ray named 'back'.*front"):
        s.rays.back
    with pytest.raises(KeyError):
        s.rays["back"]


def test_neighbours_and_physics(types):
    msg = sensors_msg(types)
    n = __import__("fleet.neighbour_t", fromlist=["neighbour_t"]).neighbour_t()
    n.robot_id, n.rel_x_m, n.rel_y_m, n.vx_mps, n.vy_mps, n.radius_m = 3, 1.5, -2.0, 0.5, 0.0, 1.25
    n.kind = 2  # a tracked moving obstacle
    msg.neighbours.append(n)
    msg.num_neighbours = 1
    s = from_message(types["robot_sensors_t"].decode(msg.encode()))
    assert len(s.neighbours) == 1
    first = s.neighbours[0]
    assert (first.robot_id, first.x_m, first.radius_m, first.kind) == (3, 1.5, 1.25, 2)
    physics = types["run_control_t"]().physics
    physics.mass_kg, physics.control_dt_s = 10.0, 1.0 / 60.0
    assert physics_from_message(physics).mass_kg == 10.0
