"""The one place ``pybullet`` is imported: without its build-time banner.

The C extension prints ``pybullet build time: <date>`` when it is first
imported, with C stdio, not through :data:`sys.stdout`, so no Python
redirection holds it back.  This module imports it with file descriptors 1
and 2 pointed at ``/dev/null`` (C stdio flushed before they are put back),
so no command's output or log carries it — worker processes import the twin
through here too.  Every twin module takes ``pb`` from here::

    from twin._pybullet import pb
"""

from __future__ import annotations

import contextlib
import ctypes
import os
import sys
from collections.abc import Iterator


@contextlib.contextmanager
def _silenced_fds() -> Iterator[None]:
    """File descriptors 1 and 2 to ``/dev/null`` for the block (as they were without a
    descriptor to redirect, e.g. closed)."""
    for stream in (sys.stdout, sys.stderr):
        if stream is not None:
            stream.flush()
    try:
        saved = [os.dup(1), os.dup(2)]
    except OSError:
        yield
        return
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, 1)
        os.dup2(devnull, 2)
        yield
    finally:
        with contextlib.suppress(OSError, AttributeError):
            ctypes.CDLL(None).fflush(None)  # what C stdio still buffers goes to /dev/null
        os.dup2(saved[0], 1)
        os.dup2(saved[1], 2)
        for fd in (*saved, devnull):
            os.close(fd)


with _silenced_fds():
    import pybullet as pb

__all__ = ["pb"]
