"""Errors raised for bad input to planning (statistics files, .pomdp, policies)."""


class PlanningInputError(ValueError):
    """A file or argument given to planning is invalid.

    The message names the file, the field (or line) and what was expected;
    the command line prints it as one line and exits non-zero.
    """
