"""The one exception type commands raise: a one-line message and the exit code to use."""

EXIT_OK = 0
EXIT_FAILED = 1  # the run or the step failed
EXIT_USAGE = 2  # bad input: nothing was started


class FleetError(Exception):
    """A clear one-line error for the user; `code` is the process exit status."""

    def __init__(self, message, code=EXIT_FAILED):
        super().__init__(message)
        self.code = code
