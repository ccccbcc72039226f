"""``clothsep bench startup``: wall time of a command line from start to exit.

Each repeat starts a fresh interpreter for every command in turn (so one
command's page cache or CPU frequency state does not favour another): the
bare interpreter and the interpreter importing numpy (the floor a model
command cannot go under: it builds the model with numpy), then
``clothsep --help`` and ``clothsep model check`` on the bundled paper
model.  Figures are seconds (``time.perf_counter`` around
``subprocess.run``), the median, minimum and maximum over the repeats.
"""

from __future__ import annotations

import statistics
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

#: The issue's target for ``clothsep --help`` and ``clothsep model check``, seconds.
TARGET_S = 0.3
PAPER_MODEL = Path(__file__).resolve().parents[2] / "models" / "paper.yaml"


def _clothsep() -> list[str]:
    """The console script beside this interpreter, or ``python -m behaviors.cli``."""
    script = Path(sys.executable).with_name("clothsep")
    if script.is_file():
        return [str(script)]
    return [sys.executable, "-m", "behaviors.cli"]


def commands() -> dict[str, list[str]]:
    """Figure name → the command line it times."""
    clothsep = _clothsep()
    return {
        "python": [sys.executable, "-c", "pass"],
        "python_numpy": [sys.executable, "-c", "import numpy"],
        "help": [*clothsep, "--help"],
        "model_check": [*clothsep, "model", "check", str(PAPER_MODEL)],
    }


def _seconds(command: list[str]) -> float:
    start = time.perf_counter()
    subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
    return time.perf_counter() - start


def run(repeats: int) -> dict[str, Any]:
    """Time every command ``repeats`` times, interleaved; seconds per figure."""
    timed = commands()
    samples: dict[str, list[float]] = {name: [] for name in timed}
    for _ in range(repeats):
        for name, command in timed.items():
            samples[name].append(_seconds(command))
    figures: dict[str, Any] = {"repeats": repeats}
    for name, values in samples.items():
        figures[f"{name}_median_s"] = statistics.median(values)
        figures[f"{name}_min_s"] = min(values)
        figures[f"{name}_max_s"] = max(values)
    for name in ("help", "model_check"):
        figures[f"{name}_within_target"] = figures[f"{name}_median_s"] <= TARGET_S
    return figures
