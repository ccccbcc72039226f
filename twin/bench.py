"""``clothsep bench twin``: medians over seeds of the twin's costs.

Figures (wall-clock, on whatever else the machine is running):

- ``pile{3,5}_build_settle_s_median`` — build the world and settle a pile;
- ``gll{3,5}_s_median`` — one deep grasp–lift–leave (to the left area) of the
  pile's highest point, wall seconds; ``gll{3,5}_real_time_factor_median`` —
  simulated / wall time during it;
- ``frame_640x480_ms_median`` — one camera capture (render + depth + Frame);
- ``classic_pile_outcome`` / ``classic_settle_real_time_factor`` — the same
  3-garment pile in the classic soft-body world (README compares the worlds);
- ``peak_memory_mb`` — the process's peak resident memory.
"""

from __future__ import annotations

import resource
import statistics
import time
from typing import Any

import numpy as np

from twin.config import SoftWorld, make_config
from twin.errors import TwinFault
from twin.motions import GraspDepth, Target
from twin.scene import Twin


def _gll(twin: Twin) -> tuple[float, float]:
    nodes = np.concatenate(twin.node_positions())
    point = nodes[int(np.argmax(nodes[:, 2]))]
    steps0 = twin.steps
    start = time.perf_counter()
    for motion in (twin.grasp(point, GraspDepth.DEEP, "tripod-wide"),):
        twin.run(motion)
    twin.run(twin.lift())
    twin.run(twin.leave(Target.LEFT))
    wall = time.perf_counter() - start
    return wall, (twin.steps - steps0) * twin.dt / wall


def _classic(seed: int) -> tuple[str, float]:
    twin = Twin(make_config(3, seed, world=SoftWorld.CLASSIC))
    start = time.perf_counter()
    try:
        twin.make_pile()
        outcome = "settled"
    except TwinFault as fault:
        outcome = f"{fault.kind} at step {fault.step}"
    wall = time.perf_counter() - start
    rtf = twin.steps * twin.dt / wall
    twin.close()
    return outcome, rtf


def run(repeats: int) -> dict[str, Any]:
    """Measure ``repeats`` seeds; return median figures (units in the names)."""
    figures: dict[str, Any] = {}
    frame_ms: list[float] = []
    for n in (3, 5):
        build, gll, rtf = [], [], []
        for seed in range(repeats):
            start = time.perf_counter()
            twin = Twin(make_config(n, seed))
            twin.make_pile()
            build.append(time.perf_counter() - start)
            t0 = time.perf_counter()
            twin.capture()
            frame_ms.append(1000 * (time.perf_counter() - t0))
            wall, factor = _gll(twin)
            gll.append(wall)
            rtf.append(factor)
            twin.close()
        figures[f"pile{n}_build_settle_s_median"] = statistics.median(build)
        figures[f"gll{n}_s_median"] = statistics.median(gll)
        figures[f"gll{n}_real_time_factor_median"] = statistics.median(rtf)
    figures["frame_640x480_ms_median"] = statistics.median(frame_ms)
    outcome, classic_rtf = _classic(0)
    figures["classic_pile_outcome"] = outcome
    figures["classic_settle_real_time_factor"] = classic_rtf
    figures["peak_memory_mb"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    return figures
