"""Reading the bounds out of C++ SARSOP's ``pomdpsol`` standard output.

``pomdpsol`` (APPL / SARSOP, built by the user; the project neither ships nor
links it) prints a progress table while it solves and the same table's last
row again after ``SARSOP finishing ...``::

     Time   |#Trial |#Backup |LBound    |UBound    |Precision  |#Alphas |#Beliefs
    -------------------------------------------------------------------------------
     0       0       0        -20        92.8205    112.821     3        1
     0.01    2       51       17.1519    20.8405    3.68863     8        17

Time is seconds since the solver started initialising (the file's parsing
excluded); LBound and UBound are the bounds at b0 in the model's reward
units, printed to 6 significant digits; Precision is their difference,
computed before rounding (so it is the gap to read).  After the finishing
line comes why it stopped (``target precision reached``, ``Preset timeout
reached``).  :func:`parse_pomdpsol_output` reads every row, the loading and
initialisation times and that reason, and takes the last row as the result.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from planning.errors import PlanningInputError

#: The table's column names, in order, as ``pomdpsol`` prints them.
COLUMNS = ("Time", "#Trial", "#Backup", "LBound", "UBound", "Precision", "#Alphas", "#Beliefs")

_INIT = re.compile(r"initialization time\s*:\s*([0-9.eE+-]+)\s*s")
_LOAD = re.compile(r"loading time\s*:\s*([0-9.eE+-]+)\s*s")
_NUMBER = r"[-+]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][-+]?[0-9]+)?"
_ROW = re.compile(r"^\s*" + r"\s+".join([f"({_NUMBER})"] * len(COLUMNS)) + r"\s*$")


@dataclass(frozen=True)
class PomdpsolRow:
    """One row of the progress table.

    Attributes:
        seconds: time since the solver started initialising, seconds.
        trials: trials run so far.
        backups: belief backups so far.
        lower: lower bound at b0 (reward units).
        upper: upper bound at b0 (reward units).
        precision: ``upper − lower`` as printed.
        alphas: alpha vectors held.
        beliefs: beliefs expanded.
    """

    seconds: float
    trials: int
    backups: int
    lower: float
    upper: float
    precision: float
    alphas: int
    beliefs: int

    @property
    def gap(self) -> float:
        """``upper − lower`` at b0 (reward units): the Precision column, unrounded bounds'."""
        return self.precision


@dataclass(frozen=True)
class PomdpsolReport:
    """What one ``pomdpsol`` run printed.

    Attributes:
        rows: every progress-table row, in print order (the final row last).
        load_seconds: the file's loading time it printed, seconds (NaN if absent).
        init_seconds: the initialisation time it printed, seconds (NaN if absent).
        finished: True if the ``SARSOP finishing`` block was printed.
        reason: why it stopped, as printed after that block's first line ("" if absent).
    """

    rows: tuple[PomdpsolRow, ...]
    load_seconds: float
    init_seconds: float
    finished: bool
    reason: str

    @property
    def final(self) -> PomdpsolRow:
        """The last row printed: the bounds the run ended with."""
        return self.rows[-1]


def _row(match: re.Match[str]) -> PomdpsolRow:
    v = match.groups()
    return PomdpsolRow(
        seconds=float(v[0]),
        trials=int(float(v[1])),
        backups=int(float(v[2])),
        lower=float(v[3]),
        upper=float(v[4]),
        precision=float(v[5]),
        alphas=int(float(v[6])),
        beliefs=int(float(v[7])),
    )


def parse_pomdpsol_output(text: str, source: str = "pomdpsol") -> PomdpsolReport:
    """Every progress row, the initialisation time and whether the run finished.

    Lines that are not table rows (headers, dividers, messages) are skipped.

    Raises:
        PlanningInputError: no table row in ``text`` (names ``source``).
    """
    rows = []
    load = init = float("nan")
    finished = False
    reason = ""
    for line in text.splitlines():
        if (match := _ROW.match(line)) is not None:
            rows.append(_row(match))
        elif (found := _INIT.search(line)) is not None:
            init = float(found.group(1))
        elif (found := _LOAD.search(line)) is not None:
            load = float(found.group(1))
        elif "SARSOP finishing" in line:
            finished = True
        elif finished and not reason and line.strip() and not line.startswith("-"):
            reason = line.strip()
    if not rows:
        raise PlanningInputError(
            f"{source}: no progress-table row ({' | '.join(COLUMNS)}) in its output"
        )
    return PomdpsolReport(
        rows=tuple(rows), load_seconds=load, init_seconds=init, finished=finished, reason=reason
    )
