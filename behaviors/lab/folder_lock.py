"""One batch per output folder: an exclusive lock held while a batch writes to it.

Two batches writing the same folder interleave their episode logs and
``episodes.jsonl`` (seen once: a resumed batch and a new one on the same
``--out`` left torn logs).  :func:`hold_folder` takes a non-blocking
``fcntl.flock`` on ``FOLDER/.lock``; the operating system drops it when the
process ends, so a killed batch never leaves a stale lock behind.
"""

from __future__ import annotations

import fcntl
import os
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from behaviors.errors import ExecutiveInputError

LOCK_NAME = ".lock"


class FolderBusyError(ExecutiveInputError):
    """Another process holds the folder's lock."""


@contextmanager
def hold_folder(folder: Path) -> Iterator[None]:
    """Hold ``folder``'s lock for the ``with`` block (creating the folder if needed).

    Raises:
        FolderBusyError: another batch is writing to ``folder``.
    """
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / LOCK_NAME
    fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o644)
    try:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            raise FolderBusyError(
                f"{folder}: another batch is writing to this folder (it holds {path}); "
                "wait for it to end or choose another --out"
            ) from None
        yield
    finally:
        os.close(fd)
