"""One run of a scenario: seeds, the components, the tree, the log.

The executive never constructs a twin, perception or planner itself: a
*builder* (``behaviors.episodes.wiring.build_real`` for the real parts, a fake in the
tests) turns a scenario and its seed streams into :class:`Components`.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import IO, Any

import numpy as np

from behaviors.episodes.episode import StepRecord, Summary, run_episode
from behaviors.episodes.episode_log import (
    FORMAT,
    EpisodeLogWriter,
    file_sha256,
    package_version,
    start_line,
    step_line,
    summary_line,
)
from behaviors.episodes.scenario import Scenario
from behaviors.executive.ports import PerceptionPort, PhysicsFault, PlannerPort, TwinPort
from behaviors.executive.task import TaskModel
from behaviors.executive.tree import TreeConfig, build_tree

#: Names of the ``SeedSequence(seed).spawn(3)`` children, in spawn order.
SEED_STREAMS = ("twin", "perception", "planner")


@dataclass(frozen=True)
class Components:
    """What an episode runs on."""

    twin: TwinPort
    perception: PerceptionPort
    planner: PlannerPort
    model: TaskModel


@dataclass(frozen=True)
class SeedStreams:
    """One Generator per consumer, spawned from the scenario's seed."""

    twin: np.random.Generator
    perception: np.random.Generator
    planner: np.random.Generator


Builder = Callable[[Scenario, SeedStreams], Components]


def seed_streams(seed: int) -> SeedStreams:
    """``SeedSequence(seed).spawn`` one child per name in :data:`SEED_STREAMS`."""
    children = np.random.SeedSequence(seed).spawn(len(SEED_STREAMS))
    gens = {name: np.random.default_rng(c) for name, c in zip(SEED_STREAMS, children, strict=True)}
    return SeedStreams(**gens)


def tree_config(scenario: Scenario) -> TreeConfig:
    """The tree's settings from a scenario."""
    return TreeConfig(
        goal_threshold=scenario.goal_threshold,
        step_budget=scenario.step_budget,
        motion_timeout_s=scenario.motion_timeout_s,
    )


def header(scenario: Scenario) -> dict[str, Any]:
    """The log's first line."""
    return {
        "type": "header",
        "format": FORMAT,
        "package_version": package_version(),
        "scenario": scenario.to_dict(),
        "seed": scenario.seed,
        "seed_streams": list(SEED_STREAMS),
        "model_sha256": file_sha256(scenario.model),
        "policy_sha256": file_sha256(scenario.policy),
        "planner": scenario.planner,
    }


def aborted_before_start(scenario: Scenario, reason: str) -> Summary:
    """The summary of an episode whose scene could not be built."""
    return Summary(
        outcome="aborted",
        reason=reason,
        actions=0,
        distinct_actions=0,
        first_removal_action=None,
        garments_removed=0,
        garments_total=scenario.garment_count,
        separated=False,
        total_reward=0.0,
        planning_steps=0,
        sim_steps=0,
        sim_time_s=0.0,
    )


def run_scenario(
    scenario: Scenario,
    build: Builder,
    *,
    log: IO[str] | None = None,
    on_step: Callable[[StepRecord], None] | None = None,
    on_tick: Callable[[], None] | None = None,
    on_start: Callable[[], None] | None = None,
) -> Summary:
    """Build the components, run one episode, write the log (if given) as it goes;
    ``on_start`` is called once the pile is built, before the first tick."""
    writer = EpisodeLogWriter(log) if log is not None else None
    if writer is not None:
        writer.write(header(scenario))
    try:
        parts = build(scenario, seed_streams(scenario.seed))
    except PhysicsFault as fault:
        summary = aborted_before_start(scenario, f"physics fault while building the scene: {fault}")
        if writer is not None:
            writer.write(summary_line(summary))
        return summary

    if writer is not None:
        writer.write(start_line(parts.twin.ground_truth()))
    if on_start is not None:
        on_start()

    def each_step(record: StepRecord) -> None:
        if writer is not None:
            writer.write(step_line(record))
        if on_step is not None:
            on_step(record)

    try:
        summary = run_episode(
            build_tree(tree_config(scenario)),
            twin=parts.twin,
            perception=parts.perception,
            planner=parts.planner,
            model=parts.model,
            on_step=each_step,
            on_tick=on_tick,
        )
    finally:
        parts.twin.close()
    if writer is not None:
        writer.write(summary_line(summary))
    return summary
