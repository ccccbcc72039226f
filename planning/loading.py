"""Load a POMDP from either kind of model file.

- a **statistics file** (``.yaml``, ``.yml``, ``.json``; see
  :mod:`planning.statistics`) → the clothes model built from it;
- a Cassandra **``.pomdp``** file (see :mod:`planning.cassandra`).

Files with another suffix are told apart by content: a ``format:
clothsep-statistics/...`` line, or a JSON object, means a statistics file;
anything else is read as ``.pomdp``.
"""

from __future__ import annotations

import os
import re
from pathlib import Path

from planning.cassandra import read_pomdp
from planning.clothes import ClothesModel, build_clothes_model
from planning.errors import PlanningInputError
from planning.model import POMDP
from planning.statistics import load_data, parse_statistics

STATISTICS_SUFFIXES = (".yaml", ".yml", ".json")
_STATISTICS_LINE = re.compile(r"^\s*[\"']?format[\"']?\s*:\s*[\"']?clothsep-statistics", re.M)


def is_statistics_file(path: str | os.PathLike[str]) -> bool:
    """Whether ``path`` is a statistics file (by suffix, else by content)."""
    suffix = Path(path).suffix.lower()
    if suffix in STATISTICS_SUFFIXES:
        return True
    if suffix == ".pomdp":
        return False
    try:
        head = Path(path).read_text(encoding="utf-8", errors="replace")[:65536]
    except OSError as error:
        raise PlanningInputError(f"{path}: expected a readable model file ({error})") from None
    return bool(_STATISTICS_LINE.search(head)) or head.lstrip().startswith("{")


def load_clothes_or_none(path: str | os.PathLike[str]) -> ClothesModel | None:
    """The clothes model if ``path`` is a statistics file, else ``None``."""
    if not is_statistics_file(path):
        return None
    return build_clothes_model(parse_statistics(load_data(path), source=str(path)))


def load_model(path: str | os.PathLike[str]) -> POMDP:
    """The POMDP in ``path``: a statistics file or a ``.pomdp`` file.

    Raises:
        PlanningInputError: naming the file and what is wrong in it.
    """
    clothes = load_clothes_or_none(path)
    if clothes is not None:
        return clothes.pomdp
    return read_pomdp(path)
