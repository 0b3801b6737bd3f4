"""The SDK from this source tree, and a fake LCM: instances on one bus, messages queued until the
agent waits (its `wait` is the bus's select), a clock the waits advance."""

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from fleet_agent import messages  # noqa: E402

TYPES = messages.load_types()


class Bus:
    def __init__(self):
        self.now = 0.0
        self.instances = {}
        self.published = []      # (url, channel, bytes) the agent sent
        self.script = []         # (time, url, channel, bytes) delivered once the clock passes time

    def lcm(self, url):
        instance = FakeLcm(self, url, len(self.instances) + 100)
        self.instances[url] = instance
        return instance

    def clock(self):
        return self.now

    def at(self, time_s, url, channel, msg):
        self.script.append((time_s, url, channel, msg.encode() if hasattr(msg, "encode") else msg))
        self.script.sort(key=lambda item: item[0])

    def wait(self, fds, _w, _x, timeout_s):
        self.now += timeout_s
        while self.script and self.script[0][0] <= self.now:
            _, url, channel, data = self.script.pop(0)
            if url in self.instances:
                self.instances[url].queue.append((channel, data))
        return [i.fd for i in self.instances.values() if i.queue and i.fd in fds], [], []

    def sent(self, channel, type_name):
        return [TYPES[type_name].decode(d) for _, c, d in self.published if c == channel]


class FakeLcm:
    def __init__(self, bus, url, fd):
        self.bus, self.url, self.fd = bus, url, fd
        self.handlers = []
        self.queue = []

    def subscribe(self, channel, handler):
        self.handlers.append((channel, handler))

    def publish(self, channel, data):
        self.bus.published.append((self.url, channel, data))

    def fileno(self):
        return self.fd

    def handle(self):
        channel, data = self.queue.pop(0)
        for wanted, handler in self.handlers:
            if wanted == channel:
                handler(channel, data)


@pytest.fixture
def bus():
    return Bus()


@pytest.fixture
def types():
    return TYPES
