"""The loop tools/fleet compare and stress share: `tools/fleet run` launchers, up to --jobs at
once, each on an LCM port slot of its own while it runs; a signal stops them all (a second one
stops them without waiting for their own teardown). What a run is, and what its row holds, is
the subclass's."""

import signal
import sys
import time
from pathlib import Path

from . import lcm_util, stress
from .display import StatusLine
from .procs import Supervisor, signal_name

LAUNCHER_STOP_GRACE_S = 30.0  # a launcher's own teardown takes up to ~20 s
_POLL_S = 0.1


class Progress:
    """A progress bar on one \\r line on a terminal, else one line per finished run; `command`
    prefixes every line (stress, compare)."""

    def __init__(self, total, stream=None, clock=time.monotonic, command="stress"):
        self.total = total
        self.command = command
        self.clock = clock
        self.start = clock()
        self.line = StatusLine(stream)
        self.tty = self.line.tty

    def text(self, done, failed, running):
        return f"{self.command}: " + stress.progress_text(done, self.total, failed, running,
                                                          self.clock() - self.start)

    def tick(self, done, failed, running):
        if self.tty:
            self.line.update(self.text(done, failed, running))

    def finished(self, row, done, failed, running, name=None):
        """name: the run's name in the line (default: its directory's)."""
        if self.tty:
            return
        name = name or Path(row["run_dir"]).name
        self.line.message(f"{self.command}: {name} {row['outcome']} "
                          f"(exit {row['exit_code']}); " +
                          stress.progress_text(done, self.total, failed, running,
                                               self.clock() - self.start, width=0))

    def message(self, text):
        self.line.message(text)

    def finish(self):
        self.line.finish()


class RunQueue:
    """Subclasses give `command` (the prefix of every line), run_dir(spec),
    launcher_args(spec, run_dir) (the arguments after `tools/fleet run ... --lcm-url URL`) and
    row(spec, child, run_dir) (the result row of a finished launcher, with exit_code)."""

    command = "run"

    def __init__(self, paths, args, out_dir, base_port, port_stride):
        self.paths = paths
        self.args = args
        self.out_dir = out_dir
        self.base_port = base_port
        self.port_stride = port_stride  # a run's port, its world port and its lanes
        self.sup = Supervisor()
        self.stop_signal = None
        self.abort = False
        self.rows = {}  # plan index -> row
        self.progress = None

    def _on_signal(self, signum, _frame):
        if self.stop_signal is None:
            self.stop_signal = signum
        else:
            self.abort = True

    def lcm_url(self, slot):
        # A run owns its port and the lanes above it while it runs; a later run reuses the slot.
        return (f"udpm://{lcm_util.LCM_GROUP}:{self.base_port + slot * self.port_stride}"
                f"?ttl=0&recv_buf_size={lcm_util.RECV_BUF_SIZE}")

    def launcher_argv(self, spec, slot, run_dir):
        return ([sys.executable, str(self.paths.root / "tools" / "fleet"), "run"]
                + self.launcher_args(spec, run_dir) + ["--lcm-url", self.lcm_url(slot)])

    def failed(self):
        return sum(1 for r in self.rows.values() if r["exit_code"] != 0)

    def run_name(self, spec):
        return self.run_dir(spec).name

    def _finish(self, child, index, spec, run_dir, running):
        row = self.row(spec, child, run_dir)
        self.rows[index] = row
        if child.returncode != 0 and self.stop_signal is None:
            self.progress.message(f"{self.command}: {self.run_name(spec)} failed "
                                  f"({child.describe()}), see {run_dir / 'launcher.log'}")
        self.progress.finished(row, len(self.rows), self.failed(), running,
                               name=self.run_name(spec))

    def run(self, plan):
        """Runs every spec of the plan; returns the rows in plan order (those that finished)."""
        for signum in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
            signal.signal(signum, self._on_signal)
        self.progress = Progress(len(plan), command=self.command)
        queue = list(enumerate(plan))
        running = {}  # child -> (index, spec, run_dir, slot)
        free_slots = list(range(self.args.jobs))
        while (queue or running) and self.stop_signal is None:
            while queue and free_slots:
                index, spec = queue.pop(0)
                slot = free_slots.pop(0)
                run_dir = self.run_dir(spec)
                run_dir.mkdir(parents=True, exist_ok=True)
                child = self.sup.start(self.run_name(spec), self.launcher_argv(spec, slot, run_dir),
                                       run_dir / "launcher.log")
                running[child] = (index, spec, run_dir, slot)
            for child in [c for c in running if not c.running()]:
                index, spec, run_dir, slot = running.pop(child)
                free_slots.append(slot)
                self._finish(child, index, spec, run_dir, len(running))
            self.progress.tick(len(self.rows), self.failed(), len(running))
            time.sleep(_POLL_S)
        self.progress.finish()
        if running:
            print(f"{self.command}: {signal_name(self.stop_signal)} received: stopping "
                  f"{len(running)} run(s)", flush=True)
            self.sup.teardown([list(running)], LAUNCHER_STOP_GRACE_S, lambda: self.abort)
            for child, (index, spec, run_dir, _) in running.items():
                self._finish(child, index, spec, run_dir, 0)
            self.progress.finish()
        return [self.rows[i] for i in sorted(self.rows)]
