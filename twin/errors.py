"""Errors raised for bad input to the twin (scene options, scenario fields)."""


class TwinInputError(ValueError):
    """An option or file given to the twin is invalid.

    The message names the file (or option), the field and what was expected.
    """
