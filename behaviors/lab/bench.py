"""``clothsep bench episode``: wall time of whole episodes and where a tick's time goes.

Each repeat runs the bundled 3-garment default scenario with the real twin,
perception and planner, timing every call through the ports
(``time.perf_counter``; measuring only — the loop itself runs on simulated
time).  The twin's time is split: *physics steps* (motion steps and idle
steps, one per tick) and its other calls (camera captures, motion starts,
ground truth).  The tree's share is what remains of the episode's wall time
after every port call (it includes the runner, the blackboard and the
timing wrappers' own overhead); the goal compares tree + planner with the
physics step.  Figures are medians over the repeats.  Each repeat of the real
episode runs in a fresh process: PyBullet carries state from one physics client
to the next within a process (a second pile built in the same process settles
differently), and only a fresh process gives the seed's logged episode.
"""

from __future__ import annotations

import multiprocessing
import statistics
import time
from collections.abc import Callable
from typing import TYPE_CHECKING, Any, TypeVar

from behaviors.episodes.scenario import DEFAULT_SCENARIO, Scenario, load_scenario
from behaviors.episodes.session import Builder, Components, SeedStreams, run_scenario, seed_streams
from behaviors.executive.ports import (
    BeliefStep,
    FloatArray,
    GroundTruth,
    MotionRequest,
    MotionStatus,
    Percept,
    PerceptionPort,
    PlannerPort,
    TwinPort,
)

if TYPE_CHECKING:
    from twin.step_ledger import StepLedger

T = TypeVar("T")


class _Stopwatch:
    def __init__(self) -> None:
        self.seconds = {"physics": 0.0, "twin": 0.0, "perception": 0.0, "planner": 0.0}

    def time(self, part: str, call: Callable[[], T]) -> T:
        start = time.perf_counter()
        try:
            return call()
        finally:
            self.seconds[part] += time.perf_counter() - start


class _TimedMotion:
    def __init__(self, inner: Any, watch: _Stopwatch) -> None:
        self.inner = inner
        self.watch = watch

    def step(self) -> MotionStatus:
        # inlined (no lambda, no helper call): this runs once per tick, and what
        # the timing itself costs outside the timed span is booked to the tree
        seconds = self.watch.seconds
        start = time.perf_counter()
        try:
            result: MotionStatus = self.inner.step()
        finally:
            seconds["physics"] += time.perf_counter() - start
        return result

    def cancel(self) -> None:
        self.inner.cancel()


class _TimedTwin:
    def __init__(self, inner: TwinPort, watch: _Stopwatch) -> None:
        self.inner = inner
        self.watch = watch

    @property
    def time_step_s(self) -> float:
        return self.inner.time_step_s

    @property
    def steps(self) -> int:
        return self.inner.steps

    def capture(self) -> object:
        return self.watch.time("twin", self.inner.capture)

    def start(self, request: MotionRequest) -> _TimedMotion:
        motion = self.watch.time("twin", lambda: self.inner.start(request))
        return _TimedMotion(motion, self.watch)

    def step_idle(self) -> None:
        self.watch.time("physics", self.inner.step_idle)

    def ground_truth(self) -> GroundTruth:
        return self.watch.time("twin", self.inner.ground_truth)

    def close(self) -> None:
        self.inner.close()


class _TimedPerception:
    def __init__(self, inner: PerceptionPort, watch: _Stopwatch) -> None:
        self.inner = inner
        self.watch = watch

    def perceive(self, frame: object) -> Percept:
        return self.watch.time("perception", lambda: self.inner.perceive(frame))


class _TimedPlanner:
    def __init__(self, inner: PlannerPort, watch: _Stopwatch) -> None:
        self.inner = inner
        self.watch = watch
        self.name = inner.name

    def initial_belief(self) -> FloatArray:
        return self.inner.initial_belief()

    def update(self, belief: FloatArray, action: int | None, observation: int) -> BeliefStep:
        return self.watch.time("planner", lambda: self.inner.update(belief, action, observation))

    def action(self, belief: FloatArray) -> int:
        return self.watch.time("planner", lambda: self.inner.action(belief))


def measure_episode(scenario: Scenario, build: Builder) -> dict[str, float]:
    """One episode's wall and CPU time (s; CPU time is this process's, a fairer figure on
    a busy machine) and per-part times (µs per tick, perception also ms per step)."""
    from behaviors.episodes.wiring import TwinAdapter

    watch = _Stopwatch()
    # the build (the twin's pile settling) is not part of the episode: built first, untimed
    parts = build(scenario, seed_streams(scenario.seed))
    ledger = parts.twin.twin.ledger if isinstance(parts.twin, TwinAdapter) else None
    before = _ledger_totals(ledger)
    timed = Components(
        twin=_TimedTwin(parts.twin, watch),
        perception=_TimedPerception(parts.perception, watch),
        planner=_TimedPlanner(parts.planner, watch),
        model=parts.model,
    )

    def prebuilt(s: Scenario, seeds: SeedStreams) -> Components:
        return timed

    start, cpu_start = time.perf_counter(), time.process_time()
    summary = run_scenario(scenario, prebuilt)
    wall = time.perf_counter() - start
    cpu = time.process_time() - cpu_start
    ticks = max(summary.sim_steps, 1)
    tree = wall - sum(watch.seconds.values())
    return {
        "episode_wall_s": wall,
        "episode_cpu_s": cpu,
        "real_time_factor": summary.sim_time_s / wall,
        **_phase_figures(before, _ledger_totals(ledger)),
        "ticks": float(summary.sim_steps),
        "planning_steps": float(summary.planning_steps),
        "tree_us_per_tick": 1e6 * tree / ticks,
        "planner_us_per_tick": 1e6 * watch.seconds["planner"] / ticks,
        "perception_us_per_tick": 1e6 * watch.seconds["perception"] / ticks,
        "perception_ms_per_planning_step": 1e3
        * watch.seconds["perception"]
        / max(summary.planning_steps, 1),
        "physics_step_us_per_tick": 1e6 * watch.seconds["physics"] / ticks,
        "twin_other_us_per_tick": 1e6 * watch.seconds["twin"] / ticks,
        "tree_and_planner_percent_of_step": 100.0
        * (tree + watch.seconds["planner"])
        / max(watch.seconds["physics"], 1e-12),
    }


def _ledger_totals(ledger: StepLedger | None) -> dict[str, float]:
    """The ledger's running totals, flat: ``steps:PHASE``, ``wall:PHASE``, garment-steps."""
    if ledger is None:
        return {}
    totals: dict[str, float] = {f"steps:{k}": float(n) for k, n in ledger.steps.items()}
    totals.update({f"wall:{k}": t for k, t in ledger.wall_s.items()})
    totals["garment_steps"] = float(ledger.garment_steps)
    totals["garment_steps_at_rest"] = float(ledger.garment_steps_at_rest)
    return totals


def _phase_figures(before: dict[str, float], after: dict[str, float]) -> dict[str, float]:
    """Per phase of the episode (``after`` less ``before``, the pile's build): its steps
    (``steps_PHASE``) and the wall ms per step they took (``step_ms_PHASE``), and the
    percent of garment-steps spent on garments at rest."""
    done = {k: v - before.get(k, 0.0) for k, v in after.items()}
    figures: dict[str, float] = {}
    for key, steps in sorted(done.items()):
        if key.startswith("steps:") and steps > 0:
            phase = key.removeprefix("steps:")
            name = phase.replace(" ", "_")
            figures[f"steps_{name}"] = steps
            figures[f"step_ms_{name}"] = 1e3 * done[f"wall:{phase}"] / steps
    if done.get("garment_steps"):
        figures["garments_at_rest_percent"] = (
            100.0 * done["garment_steps_at_rest"] / done["garment_steps"]
        )
    return figures


def medians(runs: list[dict[str, float]], scenario: Scenario) -> dict[str, Any]:
    """The repeat count, the scenario's name and the median of every figure (a figure
    missing from a run, a phase it never entered, counts as 0 there)."""
    figures: dict[str, Any] = {"repeats": len(runs), "scenario": scenario.name}
    keys = sorted({key for r in runs for key in r}, key=lambda k: (k not in runs[0], k))
    for key in keys:
        figures[f"{key}_median"] = statistics.median(r.get(key, 0.0) for r in runs)
    return figures


def run_with(repeats: int, scenario: Scenario, build: Builder) -> dict[str, Any]:
    """Medians of :func:`measure_episode` over ``repeats`` episodes, in this process."""
    return medians([measure_episode(scenario, build) for _ in range(max(repeats, 1))], scenario)


#: The default scenario with its speed options off: what its episode is measured beside.
BASELINE_OVERRIDES: dict[str, Any] = {"retire_in_basket": False}
#: The figures given for the baseline too (``baseline_<key>_median``).
BASELINE_KEYS = ("episode_wall_s", "episode_cpu_s", "real_time_factor", "ticks")


def _measure_default(overrides: dict[str, Any]) -> dict[str, float]:
    from behaviors.episodes.wiring import build_real

    return measure_episode(load_scenario(DEFAULT_SCENARIO, overrides), build_real)


def run(repeats: int) -> dict[str, Any]:
    """Benchmark whole episodes of the default scenario with the real parts, one
    fresh process per repeat, one at a time (so that they do not share the CPU).

    Where the default turns a speed option on (:data:`BASELINE_OVERRIDES`), each
    repeat also runs it with the option off, right after, in the same run: its
    figures are ``baseline_*`` and ``speedup_wall`` is the baseline's median wall
    time over the default's."""
    default = load_scenario(DEFAULT_SCENARIO)
    options = [key for key, off in BASELINE_OVERRIDES.items() if getattr(default, key) != off]
    variants: list[dict[str, Any]] = [{}, BASELINE_OVERRIDES] if options else [{}]
    jobs = [variant for _ in range(max(repeats, 1)) for variant in variants]
    with multiprocessing.get_context("spawn").Pool(1, maxtasksperchild=1) as pool:
        runs = pool.map(_measure_default, jobs)
    figures = medians(runs[:: len(variants)], default)
    if options:
        baseline = runs[1 :: len(variants)]
        for key in BASELINE_KEYS:
            figures[f"baseline_{key}_median"] = statistics.median(r[key] for r in baseline)
        figures["baseline_options_off"] = ", ".join(options)
        figures["speedup_wall"] = (
            figures["baseline_episode_wall_s_median"] / figures["episode_wall_s_median"]
        )
    return figures
