"""Child processes, each in its own process group, torn down on every exit path.

The launcher is single-threaded on purpose: children are forked with a preexec hook that asks the
kernel to SIGTERM them when the launcher dies (even by SIGKILL), and such hooks are only safe
without other threads.
"""

import atexit
import ctypes
import os
import signal
import subprocess
import time

_PR_SET_PDEATHSIG = 1
_POLL_S = 0.05


def _die_with_parent_hook():
    """Returns a preexec_fn that makes the child get SIGTERM when the launcher dies."""
    parent_pid = os.getpid()
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        prctl = libc.prctl
    except (OSError, AttributeError):
        return None

    def hook():
        prctl(_PR_SET_PDEATHSIG, int(signal.SIGTERM), 0, 0, 0)
        if os.getppid() != parent_pid:  # the launcher died before prctl took effect
            os._exit(1)

    return hook


def signal_name(signum):
    try:
        return signal.Signals(signum).name
    except ValueError:
        return f"signal {signum}"


class Child:
    """One started process: its name for messages, its Popen, and what the launcher sent it."""

    def __init__(self, name, argv, popen, log_path):
        self.name = name
        self.argv = argv
        self.popen = popen
        self.log_path = log_path
        self.sent = []  # signal names the launcher sent, in order

    @property
    def pid(self):
        return self.popen.pid

    def running(self):
        return self.popen.poll() is None

    @property
    def returncode(self):
        return self.popen.poll()

    def signal_group(self, signum):
        """Signals the whole process group (the child and anything it started)."""
        was_running = self.running()
        try:
            os.killpg(self.popen.pid, signum)
        except (ProcessLookupError, PermissionError):
            return
        if was_running:
            self.sent.append(signal_name(signum))

    def exited_by_itself(self):
        return self.returncode is not None and not self.sent

    def describe(self):
        """A short phrase: 'exit 0', 'killed by SIGSEGV', 'exit 0 after SIGINT', 'running'."""
        code = self.returncode
        if code is None:
            return "running"
        what = f"exit {code}" if code >= 0 else f"killed by {signal_name(-code)}"
        if self.sent:
            what += " after " + "/".join(self.sent)
        return what


class Supervisor:
    """Starts children and guarantees no child process group outlives the launcher."""

    def __init__(self):
        self.children = []
        atexit.register(self.kill_all)

    def start(self, name, argv, log_path=None, stdout_pipe=False, env=None):
        """Starts argv in a new session. Output goes to log_path, or to a pipe when stdout_pipe,
        else to the launcher's own stdout and stderr."""
        log_file = open(log_path, "wb") if log_path else None
        try:
            popen = subprocess.Popen(
                argv,
                stdin=subprocess.DEVNULL,
                stdout=subprocess.PIPE if stdout_pipe else log_file,
                stderr=subprocess.STDOUT if (stdout_pipe or log_file) else None,
                start_new_session=True,
                preexec_fn=_die_with_parent_hook(),
                env=env,
            )
        except OSError as error:
            raise OSError(f"cannot start {name} ({argv[0]}): {error.strerror}") from error
        finally:
            if log_file:
                log_file.close()
        child = Child(name, argv, popen, log_path)
        self.children.append(child)
        return child

    def running(self, children=None):
        return [c for c in (self.children if children is None else children) if c.running()]

    def wait(self, children, timeout_s, should_abort=lambda: False):
        """Waits until every one of children has exited, timeout_s passed, or should_abort()."""
        deadline = time.monotonic() + timeout_s
        while self.running(children) and time.monotonic() < deadline and not should_abort():
            time.sleep(_POLL_S)
        return not self.running(children)

    def stop(self, children, signum, grace_s, should_abort=lambda: False):
        """Sends signum to the running ones among children and waits up to grace_s for them."""
        for child in self.running(children):
            child.signal_group(signum)
        return self.wait(children, grace_s, should_abort)

    def teardown(self, order, grace_s=5.0, should_abort=lambda: False):
        """Graceful stop: SIGINT group by group in `order` (lists of children), then SIGTERM and
        SIGKILL to whatever is left. `should_abort` (e.g. a second Ctrl-C) skips to SIGKILL."""
        for group in order:
            if should_abort():
                break
            self.stop(group, signal.SIGINT, grace_s, should_abort)
        if not should_abort():
            self.stop(self.children, signal.SIGTERM, 2.0, should_abort)
        self.kill_all()

    def kill_all(self):
        """Last resort on every exit path: SIGKILL every group that still has a process."""
        for child in self.children:
            if child.running():
                child.signal_group(signal.SIGKILL)
            else:
                # The leader is gone; anything it left in its group goes too.
                try:
                    os.killpg(child.pid, signal.SIGKILL)
                except (ProcessLookupError, PermissionError):
                    pass
        for child in self.children:
            try:
                child.popen.wait(timeout=5.0)
            except subprocess.TimeoutExpired:
                pass
