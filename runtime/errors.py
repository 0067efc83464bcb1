"""The error an adjustment stops with: its message is the one line the user reads
(the command line prints it and exits with status 2)."""


class AdjustmentError(Exception):
    pass
