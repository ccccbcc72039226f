"""Messages between two of our own processes over a pair of pipes: each a pickle after its length.

Both ends are this package (``behaviors.envs.twin_env`` and the episode it
runs in ``behaviors.episodes.remote``), so pickles are trusted.  A closed
other end reads as ``None`` (end of file) and writes as ``BrokenPipeError``.
"""

from __future__ import annotations

import contextlib
import os
import pickle
import struct

_LENGTH = struct.Struct("<Q")


class Channel:
    """One end: messages are received from ``read_fd`` and sent to ``write_fd`` (both owned)."""

    def __init__(self, read_fd: int, write_fd: int) -> None:
        self._reader = os.fdopen(read_fd, "rb")
        self._writer = os.fdopen(write_fd, "wb")

    def send(self, message: object) -> None:
        """Send one message (any picklable object); blocks until the pipe takes it."""
        data = pickle.dumps(message, protocol=pickle.HIGHEST_PROTOCOL)
        self._writer.write(_LENGTH.pack(len(data)))
        self._writer.write(data)
        self._writer.flush()

    def receive(self) -> object | None:
        """The next message, or ``None`` once the other end has closed."""
        header = self._reader.read(_LENGTH.size)
        if len(header) < _LENGTH.size:
            return None
        (length,) = _LENGTH.unpack(header)
        data = self._reader.read(length)
        if len(data) < length:
            return None
        return pickle.loads(data)

    def close(self) -> None:
        """Close both pipes (the other end then reads end of file)."""
        for stream in (self._writer, self._reader):
            with contextlib.suppress(OSError):  # a write end whose reader has gone: its flush
                stream.close()
