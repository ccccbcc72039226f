"""Errors raised for bad input to perception (frame files, parameters)."""


class PerceptionInputError(ValueError):
    """A frame file or parameter given to perception is invalid.

    The message names the file, the field and what was expected.
    """
