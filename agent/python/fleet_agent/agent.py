"""The protocol of one robot's agent, as fleet-agent speaks it (agent/robot_agent.cc and
agent/agent_process.cc):

    FLEET_CONTROL  ANNOUNCE: learn the run id (unless given) | WELCOME (this id and pid): join the
                   robot's lane (lane_url) | REFUSE: exit 3 | STOP: exit 0
    FLEET_HELLO    <- hello_t until welcomed: after 0.2 s, then 0.4, 0.8 ... up to 3.2 s, each
                   wait scaled by a factor in [0.5, 1.5) seeded by the robot id (agent/hello_backoff.h)
    FLEET_SENSORS_<id> -> step(sensors) -> FLEET_COMMAND_<id> on the lane; a re-sent tick gets the
                   same answer without calling step again, an older tick none
    silence        nothing of the run for silence_timeout_s after hearing it, or no world at all
                   within wait_timeout_s: exit 1 with a one-line message
    a key          (auth_key_file, --auth-key: a run started with tools/fleet run --auth-key)
                   every message published is signed for the run (auth.py), every message heard
                   must be: the run is learnt only from an ANNOUNCE signed for it, the rest is
                   dropped and counted; without a key a signed run says it wants one
"""

import argparse
import os
import select
import socket
import struct
import sys
import time

from . import auth, commands, messages, sensors

DEFAULT_LCM_URL = "udpm://239.255.76.67:7667?ttl=0"
HELLO_FIRST_INTERVAL_S = 0.2
HELLO_MAX_INTERVAL_S = 3.2
POLL_S = 0.05
EXIT_DONE = 0         # the run ended (STOP)
EXIT_SILENT = 1       # the world vanished or never came
EXIT_BAD_COMMAND = 2  # step() returned something the world would reject
EXIT_REFUSED = 3      # the world refused this agent (another agent drives the robot)
EXIT_FAILURE = 4      # the LCM bindings or Fleet's message types are missing


class HelloBackoff:
    """When to say hello again: agent/hello_backoff.h's schedule (the same splitmix64 stream per
    robot id), so a thousand agents started together do not repeat in step. The jitter only moves
    when a hello goes out; nothing the simulation computes depends on it."""

    _MASK = (1 << 64) - 1

    def __init__(self, robot_id):
        self._state = 0x48454C4C4F ^ (robot_id & 0xFFFFFFFF)
        self._base_s = HELLO_FIRST_INTERVAL_S

    def _next_u64(self):
        self._state = (self._state + 0x9E3779B97F4A7C15) & self._MASK
        z = self._state
        z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & self._MASK
        z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & self._MASK
        return z ^ (z >> 31)

    def next_interval_s(self):
        u = (self._next_u64() >> 11) * (1.0 / 9007199254740992.0)  # [0, 1)
        base_us = int(round(self._base_s * 1e6))
        interval_s = int(base_us * (0.5 + u)) / 1e6
        self._base_s = min(self._base_s * 2, HELLO_MAX_INTERVAL_S)
        return interval_s


def _default_lcm(url):
    import lcm  # the PyPI package `lcm`; imported here so the unit tests need no LCM
    return lcm.LCM(url)


class Agent:
    """One robot's agent. Pass `step` to run(), or subclass and override step()."""

    def __init__(self, robot_id, lcm_url=DEFAULT_LCM_URL, run_id=None, controller="python",
                 silence_timeout_s=5.0, wait_timeout_s=60.0, out=None, err=None,
                 lcm_factory=_default_lcm, clock=time.monotonic, wait=select.select,
                 auth_key_file=None):
        """auth_key_file: the run's key file (tools/fleet keygen); auth.KeyFileError if unusable."""
        self.robot_id = int(robot_id)
        self.lcm_url = lcm_url
        self.run_id = run_id or ""
        self.controller = controller
        self.silence_timeout_s = silence_timeout_s
        self.wait_timeout_s = wait_timeout_s
        self.physics = None          # a sensors.Physics once welcomed
        self.welcomed = False
        self.answered = 0            # ticks answered (step calls)
        self._out = out or sys.stdout
        self._err = err or sys.stderr
        self._types = messages.load_types()
        self._lcm_factory = lcm_factory
        self._clock = clock
        self._wait = wait
        self._step = None
        self._exit = None
        self._last_tick = -1
        self._last_command = None    # encoded answer to _last_tick
        self._last_heard = None
        self._next_hello = 0.0
        self._hello_backoff = HelloBackoff(self.robot_id)
        self._secret = auth.load_key_file(auth_key_file) if auth_key_file else None
        # The run's key, once its run id is known (given, or from a signed ANNOUNCE); keyed only.
        self._key = auth.run_key(self._secret, self.run_id) if self._secret and self.run_id else None
        self.bad_signatures = 0      # messages of a keyed run dropped for their signature
        self._signed_unheard = False  # unkeyed, and the run's messages carry signatures
        self._control = lcm_factory(lcm_url)
        self._lane = self._control   # until WELCOME names the robot's lane
        self._sensors_channel = f"FLEET_SENSORS_{self.robot_id}"
        self._command_channel = f"FLEET_COMMAND_{self.robot_id}"
        self._control.subscribe("FLEET_CONTROL", self._on_control)
        self._control.subscribe(self._sensors_channel, self._on_sensors)

    def step(self, sensors):
        """One control step: a Sensors in, a commands.Velocity or commands.Force out."""
        if self._step is None:
            raise NotImplementedError("pass step to Agent.run() or override Agent.step()")
        return self._step(sensors)

    def run(self, step=None):
        """Drives the robot until the run ends; returns an EXIT_* code."""
        if step is not None:
            self._step = step
        start = self._clock()
        while self._exit is None:
            now = self._clock()
            if not self.welcomed and self.run_id and now >= self._next_hello:
                self._hello()
                self._next_hello = now + self._hello_backoff.next_interval_s()
            if self._last_heard is None and now - start > self.wait_timeout_s:
                return self._fail(EXIT_SILENT, f"no world answered within {self.wait_timeout_s:.0f}"
                                               f" s on {self.lcm_url}, exiting" + self._auth_note())
            if self._last_heard is not None and now - self._last_heard > self.silence_timeout_s:
                return self._fail(EXIT_SILENT, f"the world has been silent for "
                                               f"{self.silence_timeout_s:.1f} s, exiting"
                                  + self._auth_note())
            self._handle(POLL_S)
        return self._exit

    # ---- internals ---------------------------------------------------------------------------
    def _say(self, text):
        print(f"fleet_agent {self.robot_id}: {text}", file=self._out, flush=True)

    def _fail(self, code, text):
        print(f"fleet_agent {self.robot_id}: {text}", file=self._err, flush=True)
        self._exit = code
        return code

    def _auth_note(self):
        if self._signed_unheard:
            return " (the run's messages are signed: pass its key file, --auth-key FILE)"
        if self.bad_signatures:
            return (f" ({self.bad_signatures} messages had a bad signature: another key, or "
                    "another run)")
        return ""

    def _publish(self, lane, channel, payload):
        if self._secret is not None:
            payload = auth.sign(self._key, channel, payload)
        lane.publish(channel, payload)

    def _heard(self, channel, data, run_id):
        """The message's bytes when this agent may hear them (keyed: signed for run_id), else None."""
        if self._secret is None:
            if auth.has_trailer(data):
                self._signed_unheard = True
            return data
        key = self._key if self._key is not None and run_id == self.run_id else \
            auth.run_key(self._secret, run_id)
        payload = auth.verify(key, channel, data)
        if payload is None:
            self.bad_signatures += 1
        return payload

    def _handle(self, timeout_s):
        instances = [self._control] if self._lane is self._control else [self._control, self._lane]
        ready, _, _ = self._wait([i.fileno() for i in instances], [], [], timeout_s)
        for instance in instances:
            if instance.fileno() in ready:
                instance.handle()

    def _hello(self):
        msg = self._types["hello_t"]()
        msg.utime = int(time.time() * 1e6)
        msg.run_id, msg.tick, msg.robot_id = self.run_id, self._last_tick, self.robot_id
        msg.controller, msg.pid, msg.host = self.controller, os.getpid(), socket.gethostname()
        self._publish(self._control, "FLEET_HELLO", msg.encode())

    def _on_control(self, channel, data):
        control_t = self._types["run_control_t"]
        try:
            msg = control_t.decode(data)
        except (ValueError, struct.error):  # another type on the channel: not ours
            return
        # Keyed, a run is adopted only from an ANNOUNCE signed for it, and heard only signed.
        if self.run_id and msg.run_id != self.run_id:
            return
        if self._heard(channel, data, msg.run_id) is None:
            return
        if not self.run_id and msg.kind == control_t.ANNOUNCE:
            self.run_id = msg.run_id
        if msg.run_id != self.run_id:
            return
        if self._secret is not None and self._key is None:
            self._key = auth.run_key(self._secret, self.run_id)
        self._last_heard = self._clock()
        mine = msg.robot_id == self.robot_id and msg.pid == os.getpid()
        if msg.kind == control_t.WELCOME and mine and not self.welcomed:
            self.physics = sensors.physics_from_message(msg.physics)
            if msg.lane_url and msg.lane_url != self.lcm_url:
                self._lane = self._lcm_factory(msg.lane_url)
                self._lane.subscribe(self._sensors_channel, self._on_sensors)
            self.welcomed = True
            self._say(f"joined run {self.run_id}")
        elif msg.kind == control_t.REFUSE and mine:
            self._fail(EXIT_REFUSED, f"refused by the world: {msg.reason}")
        elif msg.kind == control_t.STOP:
            self._say(f"run ended ({msg.reason}), {self.answered} ticks answered")
            self._exit = EXIT_DONE

    def _on_sensors(self, channel, data):
        sensors_t = self._types["robot_sensors_t"]
        try:
            msg = sensors_t.decode(data)
        except (ValueError, struct.error):
            return
        if msg.run_id != self.run_id or msg.robot_id != self.robot_id:
            return
        if self._heard(channel, data, msg.run_id) is None:
            return
        self._last_heard = self._clock()
        if not self.welcomed or msg.tick < self._last_tick or self._exit is not None:
            return  # before WELCOME the world re-sends; an older tick is stale
        if msg.tick > self._last_tick:
            try:
                command = commands.to_message(self.step(sensors.from_message(msg)),
                                              self._types["robot_command_t"], msg)
            except commands.CommandError as error:
                self._fail(EXIT_BAD_COMMAND, f"tick {msg.tick}: {error}")
                return
            self._last_command, self._last_tick = command.encode(), msg.tick
            self.answered += 1
        self._publish(self._lane, self._command_channel, self._last_command)


def run_from_command_line(step, description="Drive one Fleet robot from Python.", argv=None):
    """Parses --id, --lcm-url, --run-id, --silence-timeout, --wait-timeout and runs `step`;
    returns the exit code (for sys.exit)."""
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument("--id", type=int, required=True, help="robot id to drive")
    parser.add_argument("--lcm-url", default=DEFAULT_LCM_URL, help="the run's LCM URL")
    parser.add_argument("--run-id", default="",
                        help="join only this run (default: the first announced)")
    parser.add_argument("--silence-timeout", type=float, default=5.0, metavar="S",
                        help="exit when the world is silent this long [s]")
    parser.add_argument("--wait-timeout", type=float, default=60.0, metavar="S",
                        help="exit when no world appears within this [s]")
    parser.add_argument("--auth-key", metavar="FILE",
                        help="the run's key file (tools/fleet keygen): sign and check messages")
    args = parser.parse_args(argv)
    try:
        agent = Agent(args.id, args.lcm_url, args.run_id, silence_timeout_s=args.silence_timeout,
                      wait_timeout_s=args.wait_timeout, auth_key_file=args.auth_key)
        return agent.run(step)
    except auth.KeyFileError as error:
        print(f"fleet_agent: {error}", file=sys.stderr)
        return EXIT_FAILURE
    except messages.TypesNotFound as error:
        print(error, file=sys.stderr)
        return EXIT_FAILURE
    except ImportError as error:
        print(f"fleet_agent: {error} (pip install lcm)", file=sys.stderr)
        return EXIT_FAILURE
    except KeyboardInterrupt:
        return EXIT_DONE
