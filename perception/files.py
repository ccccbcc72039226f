"""Writing files atomically: a reader never sees half a file, a failure leaves none.

Used by perception, the twin and the executive.  ``planning/files.py`` holds
the same two functions for planning, which may import no other package.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path


def write_bytes_atomic(
    path: str | os.PathLike[str], data: bytes, *, make_parents: bool = False
) -> None:
    """Write ``data`` to ``path`` through a temporary file in the same folder and ``os.replace``.

    ``make_parents`` creates missing folders first; otherwise a missing folder
    is an ``OSError``, like any unwritable place.

    The file gets the permissions a plain ``open`` would give (``0o666`` less the
    umask), not ``mkstemp``'s private ``0o600``.
    """
    target = Path(path)
    if make_parents:
        target.parent.mkdir(parents=True, exist_ok=True)
    fd, temporary = tempfile.mkstemp(dir=target.parent, prefix=f".{target.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as stream:
            stream.write(data)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(temporary, 0o666 & ~umask)
        os.replace(temporary, target)
    except BaseException:
        Path(temporary).unlink(missing_ok=True)
        raise


def write_text_atomic(
    path: str | os.PathLike[str], text: str, *, make_parents: bool = False
) -> None:
    """:func:`write_bytes_atomic` for UTF-8 text."""
    write_bytes_atomic(path, text.encode("utf-8"), make_parents=make_parents)
