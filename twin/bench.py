"""``clothsep bench twin``: medians over seeds of the twin's costs.

Figures (wall-clock, on whatever else the machine is running):

- ``pile{3,5}_build_settle_s_median`` — build the world and settle a pile;
- ``gll{3,5}_s_median`` — one deep grasp–lift–leave (to the left area) of the
  pile's highest point, wall seconds (``_cpu_s``: this process's CPU seconds,
  less disturbed by other load); ``gll{3,5}_real_time_factor_median`` —
  simulated / wall time during it;
- ``frame_640x480_ms_median`` — one camera capture (render + depth + Frame),
  wall and (``_cpu_ms``) CPU;
- ``action{3,5}_cpu_s_median`` — a frame and a grasp–lift–leave, CPU seconds;
- ``{deformable,classic}_*`` — the two soft-body worlds measured on this
  scene by :func:`twin.worlds.measure_world` (speed, penetration, rest,
  whether anchors release, whether stiffness is honoured), seed 0;
- ``laundry_*`` — the same figures in the hard world (its garments, grasps and
  Kinect camera), measured in the same run pile by pile alternating with the
  clean world's, ``laundry_*_ratio`` each over the clean world's, and the
  per-pile ratios of an action's cost (``laundry_action_cpu_ratio_*``);
- ``peak_memory_mb`` — the process's peak resident memory.
"""

from __future__ import annotations

import resource
import statistics
import time
from typing import Any

import numpy as np

from twin.config import Occlusion, SoftWorld
from twin.motions import GraspDepth, Target
from twin.scene import Twin
from twin.world import world_named
from twin.worlds import measure_world


def _gll(twin: Twin) -> tuple[float, float, float]:
    """(wall s, CPU s, real-time factor) of one deep grasp–lift–leave."""
    nodes = np.concatenate(twin.node_positions())
    point = nodes[int(np.argmax(nodes[:, 2]))]
    steps0 = twin.steps
    start, cpu = time.perf_counter(), time.process_time()
    twin.run(twin.grasp(point, GraspDepth.DEEP, "tripod-wide"))
    twin.run(twin.lift())
    twin.run(twin.leave(Target.LEFT))
    wall, cpu = time.perf_counter() - start, time.process_time() - cpu
    return wall, cpu, (twin.steps - steps0) * twin.dt / wall


def run(repeats: int) -> dict[str, Any]:
    """Measure ``repeats`` seeds; return median figures (units in the names).

    The clean world's figures carry no prefix; the hard world's (``laundry_``, its
    garments, grasps and Kinect camera, :mod:`twin.world`) are measured in the same
    run, pile by pile alternating with the clean world's (so a change of load on the
    machine falls on both), with their ratio to the clean world's (``laundry_*_ratio``).
    An *action* is what an episode pays per grasp: one frame, then one grasp–lift–leave
    (``action{3,5}_cpu_s_median``, CPU); ``laundry_action_cpu_ratio_*`` are the median,
    least and greatest of the per-pile ratios (laundry over clean, same seed and pile
    size) and ``laundry_action_slower_pairs`` how many of those pairs the laundry
    world's action cost more.
    """
    samples: dict[str, dict[str, list[float]]] = {"clean": {}, "laundry": {}}
    for n in (3, 5):
        for seed in range(repeats):
            for world, lists in samples.items():
                for key, value in _one_pile(world, n, seed).items():
                    lists.setdefault(key, []).append(value)
    figures: dict[str, Any] = _medians(samples["clean"])
    for key, value in _medians(samples["laundry"]).items():
        figures[f"laundry_{key}"] = value
        if key.endswith("_median") and "real_time" not in key:
            figures[f"laundry_{key[: -len('_median')]}_ratio"] = value / figures[key]
    clean, laundry = samples["clean"], samples["laundry"]
    ratios = [
        b / a
        for n in (3, 5)
        for a, b in zip(clean[f"action{n}_cpu_s"], laundry[f"action{n}_cpu_s"], strict=True)
    ]
    figures["laundry_action_cpu_ratio_median"] = statistics.median(ratios)
    figures["laundry_action_cpu_ratio_least"] = min(ratios)
    figures["laundry_action_cpu_ratio_greatest"] = max(ratios)
    figures["laundry_action_slower_pairs"] = f"{sum(r > 1 for r in ratios)} of {len(ratios)}"
    figures.update(_soft_worlds())
    figures["peak_memory_mb"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    return figures


def _one_pile(world: str, n: int, seed: int) -> dict[str, float]:
    """Build and settle one pile of ``n`` in ``world``, take a frame, one grasp–lift–leave."""
    start = time.perf_counter()
    twin = Twin(world_named(world).config(n, seed, Occlusion.PARTIAL))
    twin.make_pile()
    build = time.perf_counter() - start
    t0, c0 = time.perf_counter(), time.process_time()
    twin.capture()
    frame_ms, frame_cpu_ms = 1000 * (time.perf_counter() - t0), 1000 * (time.process_time() - c0)
    wall, cpu, factor = _gll(twin)
    twin.close()
    return {
        f"pile{n}_build_settle_s": build,
        f"gll{n}_s": wall,
        f"gll{n}_cpu_s": cpu,
        f"gll{n}_real_time_factor": factor,
        f"action{n}_cpu_s": cpu + frame_cpu_ms / 1000,
        "frame_640x480_ms": frame_ms,
        "frame_640x480_cpu_ms": frame_cpu_ms,
    }


def _medians(samples: dict[str, list[float]]) -> dict[str, float]:
    """``<key>_median`` of every figure."""
    return {f"{k}_median": statistics.median(v) for k, v in samples.items()}


def _soft_worlds() -> dict[str, Any]:
    """PyBullet's two soft-body worlds measured on this scene (twin/worlds.py)."""
    figures: dict[str, Any] = {}
    for world in SoftWorld:
        report = measure_world(world)
        name = world.value
        figures[f"{name}_pile_real_time_factor"] = report.pile_real_time_factor
        figures[f"{name}_pile_max_penetration_m"] = report.pile_max_penetration_m
        figures[f"{name}_pile_final_p95_speed_m_s"] = report.pile_final_p95_speed_m_s
        figures[f"{name}_pile_fell_through"] = report.pile_fell_through
        figures[f"{name}_release_works"] = report.release_works
        figures[f"{name}_sag_at_5_N_per_m_m"] = report.stiffness_sag_m[0]
        figures[f"{name}_sag_at_200_N_per_m_m"] = report.stiffness_sag_m[1]
        figures[f"{name}_stiffness_honoured"] = report.stiffness_honoured
    return figures
