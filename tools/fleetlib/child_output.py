"""Children's output through pipes: copied to their log files, split into lines for a handler,
the last lines kept for messages. A log file that cannot be written (a full disk) is noted, not
raised: the lines still reach the launcher, which says why a child died."""

import collections
import os
import selectors
import time


class ChildOutput:
    """One child's stdout and stderr (one pipe)."""

    def __init__(self, child, log_path, on_line=None, keep=5):
        self.child = child
        self.log_path = log_path
        self.on_line = on_line  # called with each line; returning False keeps it out of recent
        self.recent = collections.deque(maxlen=keep)
        self.log_error = None  # the first OSError writing log_path
        self.buffer = b""
        self.stream = child.popen.stdout
        os.set_blocking(self.stream.fileno(), False)
        try:
            self.log = open(log_path, "wb")
        except OSError as error:
            self.log, self.log_error = None, error

    def read(self):
        """Takes what is in the pipe; returns False at end of output."""
        try:
            chunk = os.read(self.stream.fileno(), 65536)
        except BlockingIOError:
            return True
        if not chunk:
            self._line(self.buffer)
            self.buffer = b""
            self.close()
            return False
        self._write(chunk)
        *lines, self.buffer = (self.buffer + chunk).split(b"\n")
        for line in lines:
            self._line(line)
        return True

    def close(self):
        self.stream.close()
        if self.log is not None:
            try:
                self.log.close()
            except OSError as error:
                self.log_error = self.log_error or error
            self.log = None

    def _write(self, chunk):
        if self.log is None:
            return
        try:
            self.log.write(chunk)
            self.log.flush()
        except OSError as error:
            self.log_error = self.log_error or error
            try:
                self.log.close()
            except OSError:
                pass
            self.log = None

    def _line(self, raw):
        line = raw.decode("utf-8", errors="replace").strip()
        if not line:
            return
        keep = self.on_line(line) if self.on_line else True
        if keep is not False:
            self.recent.append(line)


class OutputPump:
    """Waits on every child's pipe at once."""

    def __init__(self):
        self.selector = selectors.DefaultSelector()
        self.open = []

    def add(self, output):
        self.selector.register(output.stream, selectors.EVENT_READ, output)
        self.open.append(output)

    def pump(self, timeout_s):
        """Reads whatever arrives within timeout_s (sleeps it when no pipe is open). Returns
        whether a pipe is still open."""
        if not self.open:
            time.sleep(timeout_s)
            return False
        for key, _ in self.selector.select(timeout_s):
            output = key.data
            if not output.read():
                self.selector.unregister(key.fileobj)
                self.open.remove(output)
        return bool(self.open)

    def drain(self, timeout_s, outputs=None):
        """Reads until the pipes of `outputs` (default: every pipe) are closed (their children
        exited) or timeout_s passed."""
        deadline = time.monotonic() + timeout_s
        waiting = lambda: [o for o in (self.open if outputs is None else outputs)  # noqa: E731
                           if o in self.open]
        while time.monotonic() < deadline and waiting():
            self.pump(0.05)
