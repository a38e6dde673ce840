"""The error the sweep runner reports as a one-line message (exit status 2), never a traceback."""


class SweepError(Exception):
    pass
