"""Errors raised for bad input to the executive (scenario files, episode logs)."""


class ExecutiveInputError(ValueError):
    """A scenario file, episode log or argument given to the executive is invalid.

    The message names the file, the field and what was expected;
    ``behaviors.cli`` prints it as one line and exits 2.
    """


class ReplayMismatchError(Exception):
    """A re-run did not reproduce its episode log; the message names the first differing step."""
