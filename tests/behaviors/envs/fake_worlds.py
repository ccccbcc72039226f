"""Builders of scripted worlds for ``clothsep/Twin-v0``'s episode process (no physics).

Each is a :data:`behaviors.episodes.session.Builder` named ``module:function`` by a
test's :class:`behaviors.envs.twin_env.TwinEnv` subclass; the episode process
imports it.  The world is ``tests/behaviors/fakes.py``'s (counts per area,
scripted grasps, perception that sees the truth) with the scenario model's
actions, so the env's action space is the real one.
"""

from __future__ import annotations

from behaviors.episodes.scenario import Scenario
from behaviors.episodes.session import Components, SeedStreams
from behaviors.executive.ports import PhysicsFault
from behaviors.executive.task import TaskAction, TaskModel
from planning.clothes import load_clothes_model
from tests.behaviors.fakes import FakePerception, FakeTwin, ScriptedPlanner


def _parts(scenario: Scenario, twin: FakeTwin) -> Components:
    clothes = load_clothes_model(scenario.model)
    model = TaskModel(
        actions=tuple(
            TaskAction(a.name, a.kind, a.source, a.grasp_point, a.depth, a.hand)
            for a in clothes.actions
        ),
        buckets=clothes.buckets,
    )
    # the planner is replaced by the agent's port; this one must never be asked
    return Components(twin, FakePerception(), ScriptedPlanner([], model.n_states), model)


def one_at_a_time(scenario: Scenario, seeds: SeedStreams) -> Components:
    """Every garment on the right; every grasp takes exactly one."""
    return _parts(scenario, FakeTwin(right=scenario.garment_count, grasps=[1] * 40))


def takes_two(scenario: Scenario, seeds: SeedStreams) -> Components:
    """Every garment on the right; the first grasp takes two."""
    return _parts(scenario, FakeTwin(right=scenario.garment_count, grasps=[2]))


def faults(scenario: Scenario, seeds: SeedStreams) -> Components:
    """The physics faults on its first step."""
    return _parts(scenario, FakeTwin(right=scenario.garment_count, fault_at_step=1))


def seeded(scenario: Scenario, seeds: SeedStreams) -> Components:
    """Grasps take 0, 1 or 2 garments, drawn from the episode's twin stream."""
    return _parts(scenario, FakeTwin(right=scenario.garment_count, rng=seeds.twin))


def unbuildable(scenario: Scenario, seeds: SeedStreams) -> Components:
    """The pile never settles."""
    raise PhysicsFault("fake_watchdog", "the pile did not settle")


def crashes(scenario: Scenario, seeds: SeedStreams) -> Components:
    """A bug."""
    raise RuntimeError("a scripted bug")
