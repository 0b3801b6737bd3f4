"""The one live status line: overwritten in place on a terminal, printed now and then otherwise."""

import shutil
import sys
import time


class StatusLine:
    """Shows the latest status; other messages print above it without garbling it."""

    def __init__(self, stream=None, interval_s=5.0, clock=time.monotonic):
        self.stream = stream or sys.stdout
        self.tty = self.stream.isatty()
        self.interval_s = interval_s
        self.clock = clock
        self.latest = None
        self.shown = False  # a live line is on screen (tty only)
        self.last_print = None
        self.printed_latest = True

    def update(self, text):
        self.latest = text
        self.printed_latest = False
        if self.tty:
            width = shutil.get_terminal_size((100, 24)).columns - 1
            self.stream.write("\r" + text[:width] + "\x1b[K")
            self.stream.flush()
            self.shown = True
            self.printed_latest = True
        elif self.last_print is None or self.clock() - self.last_print >= self.interval_s:
            self._print_latest()

    def _print_latest(self):
        self.stream.write(self.latest + "\n")
        self.stream.flush()
        self.last_print = self.clock()
        self.printed_latest = True

    def message(self, text):
        """Prints a line of its own, then redraws the live line under it."""
        if self.shown:
            self.stream.write("\r\x1b[K")
        self.stream.write(text + "\n")
        self.stream.flush()
        if self.shown and self.latest:
            self.update(self.latest)

    def finish(self):
        """Leaves the final status visible and the cursor on a fresh line."""
        if self.shown:
            self.stream.write("\n")
            self.stream.flush()
            self.shown = False
        elif self.latest and not self.printed_latest:
            self._print_latest()
