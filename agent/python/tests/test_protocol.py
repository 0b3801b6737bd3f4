"""The agent's protocol state machine against the fake LCM of conftest.py."""

import io
import os

import pytest

from fleet_agent import auth
from fleet_agent import EXIT_BAD_COMMAND, EXIT_DONE, EXIT_REFUSED, EXIT_SILENT, Agent, Velocity

URL = "memq://control"
LANE = "memq://lane1"


def control(types, kind, run_id="run1", robot_id=-1, pid=0, lane_url="", reason=""):
    msg = types["run_control_t"]()
    msg.kind, msg.run_id, msg.robot_id, msg.pid = kind, run_id, robot_id, pid
    msg.lane_url, msg.reason = lane_url, reason
    msg.physics.mass_kg = 10.0
    return msg


def welcome(types, **kw):
    return control(types, types["run_control_t"].WELCOME, robot_id=0, pid=os.getpid(), **kw)


def sensors(types, tick, run_id="run1", robot_id=0):
    msg = types["robot_sensors_t"]()
    msg.tick, msg.run_id, msg.robot_id, msg.utime = tick, run_id, robot_id, tick * 1000
    msg.goal_x_m = 5.0
    return msg


def make_agent(bus, **kw):
    out, err = io.StringIO(), io.StringIO()
    agent = Agent(0, URL, lcm_factory=bus.lcm, clock=bus.clock, wait=bus.wait, out=out, err=err,
                  **kw)
    return agent, out, err


class Recorder:
    def __init__(self, command=None):
        self.ticks = []
        self.command = command

    def __call__(self, s):
        self.ticks.append(s.tick)
        return self.command or Velocity(1.0, 0.1 * s.tick)


def test_full_run_announce_hello_welcome_ticks_stop(bus, types):
    ctl = types["run_control_t"]
    agent, out, _ = make_agent(bus)
    bus.at(0.1, URL, "FLEET_CONTROL", control(types, ctl.ANNOUNCE))
    bus.at(0.9, URL, "FLEET_CONTROL", welcome(types))
    bus.at(1.0, URL, "FLEET_SENSORS_0", sensors(types, 0))
    bus.at(1.1, URL, "FLEET_SENSORS_0", sensors(types, 0))   # re-sent: same answer, no new step
    bus.at(1.2, URL, "FLEET_SENSORS_0", sensors(types, 1))
    bus.at(1.3, URL, "FLEET_SENSORS_0", sensors(types, 0))   # stale: no answer
    bus.at(1.4, URL, "FLEET_CONTROL", control(types, ctl.STOP, reason="all reached"))
    step = Recorder()
    assert agent.run(step) == EXIT_DONE
    hellos = bus.sent("FLEET_HELLO", "hello_t")
    assert 3 <= len(hellos) <= 5, "every 0.2 s from the ANNOUNCE to the WELCOME"
    assert all(h.run_id == "run1" and h.robot_id == 0 and h.pid == os.getpid() for h in hellos)
    assert step.ticks == [0, 1]
    answers = bus.sent("FLEET_COMMAND_0", "robot_command_t")
    assert [a.tick for a in answers] == [0, 0, 1]
    assert answers[0].encode() == answers[1].encode()
    assert answers[2].mode == types["robot_command_t"].MODE_VELOCITY and answers[2].w_radps == 0.1
    assert agent.physics.mass_kg == 10.0
    assert "joined run run1" in out.getvalue()
    assert "run ended (all reached), 2 ticks" in out.getvalue()


def test_sensors_before_welcome_and_of_other_runs_or_robots_are_not_answered(bus, types):
    ctl = types["run_control_t"]
    agent, _, _ = make_agent(bus, run_id="run1")
    bus.at(0.1, URL, "FLEET_SENSORS_0", sensors(types, 0))               # not welcomed yet
    bus.at(0.2, URL, "FLEET_CONTROL", control(types, ctl.ANNOUNCE, run_id="other"))
    bus.at(0.3, URL, "FLEET_CONTROL", control(types, ctl.WELCOME, robot_id=0, pid=os.getpid() + 1))
    bus.at(0.4, URL, "FLEET_CONTROL", welcome(types))
    bus.at(0.5, URL, "FLEET_SENSORS_0", sensors(types, 0, run_id="other"))
    bus.at(0.6, URL, "FLEET_SENSORS_0", sensors(types, 0, robot_id=1))
    bus.at(0.7, URL, "FLEET_SENSORS_0", b"\x00garbage")
    bus.at(0.8, URL, "FLEET_CONTROL", control(types, ctl.STOP, run_id="other"))  # not our run
    bus.at(0.9, URL, "FLEET_CONTROL", control(types, ctl.STOP))
    step = Recorder()
    assert agent.run(step) == EXIT_DONE
    assert step.ticks == []
    assert bus.sent("FLEET_COMMAND_0", "robot_command_t") == []
    assert agent.run_id == "run1", "a given run id is kept"


def test_a_welcome_with_a_lane_moves_sensors_and_commands_there(bus, types):
    ctl = types["run_control_t"]
    agent, _, _ = make_agent(bus, run_id="run1")
    bus.at(0.1, URL, "FLEET_CONTROL", welcome(types, lane_url=LANE))
    bus.at(0.2, LANE, "FLEET_SENSORS_0", sensors(types, 0))
    bus.at(0.3, URL, "FLEET_CONTROL", control(types, ctl.STOP))
    assert agent.run(Recorder()) == EXIT_DONE
    assert [url for url, channel, _ in bus.published if channel == "FLEET_COMMAND_0"] == [LANE]


def test_refused(bus, types):
    ctl = types["run_control_t"]
    agent, _, err = make_agent(bus, run_id="run1")
    bus.at(0.1, URL, "FLEET_CONTROL", control(types, ctl.REFUSE, robot_id=0, pid=os.getpid(),
                                               reason="robot 0 is taken"))
    assert agent.run(Recorder()) == EXIT_REFUSED
    assert err.getvalue() == "fleet_agent 0: refused by the world: robot 0 is taken\n"


def test_a_world_that_falls_silent_ends_the_agent_with_one_line(bus, types):
    agent, _, err = make_agent(bus, run_id="run1", silence_timeout_s=2.0)
    bus.at(0.1, URL, "FLEET_CONTROL", welcome(types))
    assert agent.run(Recorder()) == EXIT_SILENT
    assert err.getvalue() == "fleet_agent 0: the world has been silent for 2.0 s, exiting\n"
    assert 2.0 < bus.now < 2.3


def test_no_world_at_all(bus, types):
    agent, _, err = make_agent(bus, wait_timeout_s=3.0)
    assert agent.run(Recorder()) == EXIT_SILENT
    assert "no world answered within 3 s on memq://control" in err.getvalue()
    assert bus.sent("FLEET_HELLO", "hello_t") == [], "no hello before a run id is known"


def test_a_bad_command_ends_the_agent_with_a_clear_error(bus, types):
    agent, _, err = make_agent(bus, run_id="run1")
    bus.at(0.1, URL, "FLEET_CONTROL", welcome(types))
    bus.at(0.2, URL, "FLEET_SENSORS_0", sensors(types, 4))
    assert agent.run(lambda s: "forward") == EXIT_BAD_COMMAND
    assert err.getvalue() == ("fleet_agent 0: tick 4: step() must return a Velocity or a Force, "
                              "got 'forward'\n")
    assert bus.sent("FLEET_COMMAND_0", "robot_command_t") == []


def test_a_subclass_overrides_step(bus, types):
    ctl = types["run_control_t"]

    class Mine(Agent):
        def step(self, s):
            return Velocity(0.5, 0.0)

    agent = Mine(0, URL, run_id="run1", lcm_factory=bus.lcm, clock=bus.clock, wait=bus.wait,
                 out=io.StringIO())
    bus.at(0.1, URL, "FLEET_CONTROL", welcome(types))
    bus.at(0.2, URL, "FLEET_SENSORS_0", sensors(types, 0))
    bus.at(0.3, URL, "FLEET_CONTROL", control(types, ctl.STOP))
    assert agent.run() == EXIT_DONE
    assert bus.sent("FLEET_COMMAND_0", "robot_command_t")[0].v_mps == 0.5


# ---- signed runs (tools/fleet run --auth-key) --------------------------------------------------

SECRET_HEX = "00112233445566778899aabbccddeeff00112233445566778899aabbccddeeff"


def key_file(tmp_path, text=SECRET_HEX + "\n", mode=0o600):
    path = tmp_path / "fleet.key"
    path.write_text(text)
    path.chmod(mode)
    return path


def signed(channel, msg, run_id="run1"):
    key = auth.run_key(bytes.fromhex(SECRET_HEX), run_id)
    return auth.sign(key, channel, msg.encode())


def test_a_keyed_agent_joins_only_a_run_signed_for_it_and_signs_what_it_sends(bus, types, tmp_path):
    ctl = types["run_control_t"]
    agent, out, _ = make_agent(bus, auth_key_file=str(key_file(tmp_path)))
    bus.at(0.1, URL, "FLEET_CONTROL", control(types, ctl.ANNOUNCE, run_id="forged"))  # unsigned
    bus.at(0.5, URL, "FLEET_CONTROL", signed("FLEET_CONTROL", control(types, ctl.ANNOUNCE)))
    bus.at(0.9, URL, "FLEET_CONTROL", signed("FLEET_CONTROL", welcome(types)))
    bus.at(1.0, URL, "FLEET_SENSORS_0", sensors(types, 0))                             # unsigned
    bus.at(1.1, URL, "FLEET_SENSORS_0", signed("FLEET_SENSORS_0", sensors(types, 1)))
    bus.at(1.2, URL, "FLEET_CONTROL", control(types, ctl.STOP))                        # unsigned
    bus.at(1.3, URL, "FLEET_CONTROL", signed("FLEET_CONTROL", control(types, ctl.STOP)))
    step = Recorder()
    assert agent.run(step) == EXIT_DONE
    assert agent.run_id == "run1", "the forged ANNOUNCE was not adopted"
    assert step.ticks == [1], "the unsigned tick was dropped"
    assert agent.bad_signatures == 3
    key = auth.run_key(bytes.fromhex(SECRET_HEX), "run1")
    sent = [(c, d) for _, c, d in bus.published]
    assert sent and all(auth.verify(key, c, d) is not None for c, d in sent), "every message signed"
    assert [c for c, _ in sent].count("FLEET_COMMAND_0") == 1
    assert "joined run run1" in out.getvalue()


def test_an_unkeyed_agent_on_a_signed_run_says_it_needs_the_key(bus, types):
    ctl = types["run_control_t"]
    agent, _, err = make_agent(bus, silence_timeout_s=2.0)
    bus.at(0.1, URL, "FLEET_CONTROL", signed("FLEET_CONTROL", control(types, ctl.ANNOUNCE)))
    # The world drops the agent's unsigned hellos: it never welcomes it.
    assert agent.run(Recorder()) == EXIT_SILENT
    assert err.getvalue() == ("fleet_agent 0: the world has been silent for 2.0 s, exiting (the "
                              "run's messages are signed: pass its key file, --auth-key FILE)\n")


def test_a_key_file_open_to_others_or_too_short_is_one_line(tmp_path):
    with pytest.raises(auth.KeyFileError, match="chmod 600"):
        Agent(0, URL, auth_key_file=str(key_file(tmp_path, mode=0o644)), lcm_factory=lambda url: None)
    with pytest.raises(auth.KeyFileError, match="at least 32"):
        Agent(0, URL, auth_key_file=str(key_file(tmp_path, text="abcd\n")), lcm_factory=lambda url: None)


def test_a_keyed_agent_given_the_run_id_signs_its_first_hellos(bus, types, tmp_path):
    ctl = types["run_control_t"]
    agent, _, _ = make_agent(bus, run_id="run1", auth_key_file=str(key_file(tmp_path)))
    bus.at(0.5, URL, "FLEET_CONTROL", signed("FLEET_CONTROL", control(types, ctl.STOP)))
    assert agent.run(Recorder()) == EXIT_DONE
    key = auth.run_key(bytes.fromhex(SECRET_HEX), "run1")
    hellos = [d for _, c, d in bus.published if c == "FLEET_HELLO"]
    assert hellos and all(auth.verify(key, "FLEET_HELLO", d) is not None for d in hellos)


def test_hellos_back_off_on_the_schedule_of_fleet_agent():
    # The first waits of agent/hello_backoff.cc for robots 0 and 999 (its splitmix64 stream), in us.
    from fleet_agent.agent import HelloBackoff
    for robot_id, expected in ((0, [118019, 578154, 473262, 1034929, 1800629, 4752614]),
                               (999, [295670, 244208, 691806, 2275312, 3242338, 2905357])):
        backoff = HelloBackoff(robot_id)
        assert [round(backoff.next_interval_s() * 1e6) for _ in expected] == expected


def test_an_unanswered_agent_says_hello_less_and_less_often(bus, types):
    ctl = types["run_control_t"]
    agent, _, _ = make_agent(bus, silence_timeout_s=30.0)
    bus.at(0.1, URL, "FLEET_CONTROL", control(types, ctl.ANNOUNCE))
    bus.at(20.0, URL, "FLEET_CONTROL", control(types, ctl.STOP))
    assert agent.run(Recorder()) == EXIT_DONE
    hellos = bus.sent("FLEET_HELLO", "hello_t")
    assert 6 <= len(hellos) <= 12, f"{len(hellos)} hellos in 20 s (every 0.2 s would be 100)"
