"""One episode of a scenario whose actions come from another process (the gymnasium twin env).

:func:`main` (arguments ``READ_FD WRITE_FD``; ``behaviors.envs.twin_env`` runs it
in a fresh process per episode) runs the episode exactly as ``clothsep run``
does — :func:`behaviors.episodes.session.run_scenario` with the real parts of
:func:`behaviors.episodes.wiring.build_real`, the scenario's seed streams, the
same tree, leaves and motions — except that the planner port is the other
process: when the tree's Plan leaf asks for an action, the episode sends a
:class:`Turn` (what the planner port was just told, and how the last action
went) and waits for an :class:`Act`.

The planner port keeps no belief (its belief is all zeros, so the tree's goal
guard never ends the episode: the agent decides when to stop); the tree's
budget guard still truncates it.  The twin is closed only at the very end,
so that after a remove that took several garments (the runner ends the
episode there) the scene can be perceived once more for the final
observation.

Protocol (:mod:`behaviors.episodes.channel`): the env sends one
:class:`Start`, then an :class:`Act` per :class:`Turn` it receives until a
turn carries an outcome; closing its end stops the episode.  The episode
sends a :class:`Turn` per action asked for, a :class:`Crashed` on an
exception, or an :class:`Unbuilt` when the scene could not be built.
"""

from __future__ import annotations

import contextlib
import dataclasses
import importlib
import sys
import traceback
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from behaviors.episodes.channel import Channel
from behaviors.episodes.episode import StepRecord, Summary
from behaviors.episodes.scenario import Scenario
from behaviors.episodes.session import Builder, Components, SeedStreams, run_scenario
from behaviors.executive.leaves import told_to_planner
from behaviors.executive.ports import (
    BeliefStep,
    FloatArray,
    GroundTruth,
    MotionRequest,
    Percept,
    PerceptionPort,
    TwinPort,
)
from behaviors.executive.task import TaskModel

#: The builder ``clothsep run`` uses, as ``module:function``.
REAL_BUILDER = "behaviors.episodes.wiring:build_real"


@dataclass(frozen=True)
class Start:
    """Run ``scenario`` (its seed included), sending frames when ``frames``.

    ``builder`` (``module:function``, a :data:`behaviors.episodes.session.Builder`)
    makes the parts: the real ones unless a test says otherwise.
    """

    scenario: Scenario
    frames: bool = False
    builder: str = REAL_BUILDER


@dataclass(frozen=True)
class Act:
    """The agent's next action (an index of the model's actions)."""

    action: int


@dataclass(frozen=True)
class Turn:
    """What the agent is told before each action, and at the end.

    Attributes:
        observation: the observation index the planner port was given,
            ``(K + 2) * left_bucket + right_bucket``.
        frame: ``(color (H, W, 3) uint8, depth (H, W) float32 metres, 0 = no
            return)`` of that perception when frames were asked for, else None.
        step: the planning step that carried out the last action (None before
            the first): its reward, ground truth, grasp point, physics steps.
        truth: ground truth now (the scene as built before the first action).
        outcome: the runner's outcome when the episode has ended (``truncated``,
            ``failed`` or ``aborted``), else None.
        reason: why it ended ("" otherwise).
        perceived: ``observation`` was perceived after ``step``; False only after
            a physics fault, which leaves the last observation standing.
    """

    observation: int
    frame: tuple[NDArray[np.uint8], NDArray[np.float32]] | None
    step: StepRecord | None
    truth: GroundTruth
    outcome: str | None = None
    reason: str = ""
    perceived: bool = True


@dataclass(frozen=True)
class Unbuilt:
    """The scene could not be built (a physics fault while the pile settled)."""

    reason: str


@dataclass(frozen=True)
class Crashed:
    """The episode raised; ``error`` is its traceback."""

    error: str


class Stopped(Exception):
    """The agent's end closed: the episode stops where it is."""


class _KeptOpen:
    """The twin, whose ``close`` waits for :meth:`close_now` (see the module docstring)."""

    def __init__(self, inner: TwinPort) -> None:
        self.inner = inner

    @property
    def time_step_s(self) -> float:
        return self.inner.time_step_s

    @property
    def steps(self) -> int:
        return self.inner.steps

    def capture(self) -> object:
        return self.inner.capture()

    def start(self, request: MotionRequest) -> Any:
        return self.inner.start(request)

    def step_idle(self) -> None:
        self.inner.step_idle()

    def ground_truth(self) -> GroundTruth:
        return self.inner.ground_truth()

    def close(self) -> None:
        """Not yet: the episode may perceive the scene once more."""

    def close_now(self) -> None:
        self.inner.close()


class _LastFrame:
    """The perception, keeping the last frame it was given."""

    def __init__(self, inner: PerceptionPort) -> None:
        self.inner = inner
        self.frame: object = None

    def perceive(self, frame: object) -> Percept:
        self.frame = frame
        return self.inner.perceive(frame)


class AgentPort:
    """The planner port whose actions come over ``channel``, and the episode's builder.

    Args:
        channel: to the agent's process.
        build: the builder of the parts (its planner is replaced by this port).
        frames: send each perception's colour and depth images.
    """

    name = "agent (gymnasium)"

    def __init__(self, channel: Channel, build: Builder, frames: bool) -> None:
        self.channel = channel
        self.inner_build = build
        self.frames = frames
        self.twin: _KeptOpen | None = None
        self.perception: _LastFrame | None = None
        self.model: TaskModel | None = None
        self.truth: GroundTruth | None = None
        self.observation = -1
        self.acted: StepRecord | None = None  # the planning step of the last action

    def build(self, scenario: Scenario, seeds: SeedStreams) -> Components:
        """The parts of ``build``, with the twin kept open, frames kept and this planner."""
        parts = self.inner_build(scenario, seeds)
        self.twin, self.perception = _KeptOpen(parts.twin), _LastFrame(parts.perception)
        self.model = parts.model
        self.truth = parts.twin.ground_truth()
        return dataclasses.replace(parts, twin=self.twin, perception=self.perception, planner=self)

    def initial_belief(self) -> FloatArray:
        """All zeros: P(empty table) is 0, so the goal guard never ends the episode."""
        assert self.model is not None
        return np.zeros(self.model.n_states)

    def update(self, belief: FloatArray, action: int | None, observation: int) -> BeliefStep:
        """Keep the observation for the agent; the belief stays all zeros."""
        self.observation = int(observation)
        return BeliefStep(belief)

    def action(self, belief: FloatArray) -> int:
        """Tell the agent what was seen and how its last action went; wait for its action."""
        self.channel.send(self.turn())
        message = self.channel.receive()
        if message is None:
            raise Stopped
        assert isinstance(message, Act), message
        return int(message.action)

    def on_step(self, record: StepRecord) -> None:
        """Keep the planning step that carried out the agent's action, and the truth."""
        self.truth = record.truth
        if record.action is not None:
            self.acted = record

    def turn(self, outcome: str | None = None, reason: str = "", perceived: bool = True) -> Turn:
        """The turn for the agent: the last observation, its frame, the last action's step."""
        assert self.truth is not None
        frame = None
        if self.frames and self.perception is not None:
            captured: Any = self.perception.frame  # a perception.frame.Frame
            frame = (captured.color, captured.depth)
        return Turn(self.observation, frame, self.acted, self.truth, outcome, reason, perceived)

    def finish(self, summary: Summary) -> None:
        """After the runner ended the episode: its last turn (or why there was none)."""
        if self.twin is None:
            self.channel.send(Unbuilt(summary.reason))
            return
        assert summary.outcome != "goal", "the agent port's belief never reaches the goal"
        if summary.outcome == "failed":
            self._perceive_again()
        perceived = summary.outcome != "aborted"
        self.channel.send(self.turn(summary.outcome, summary.reason, perceived))

    def _perceive_again(self) -> None:
        """Perceive the scene as the Perceive leaf does: the observation told to a planner."""
        assert self.twin is not None and self.perception is not None and self.model is not None
        percept = self.perception.perceive(self.twin.capture())
        (left, right), _, _ = told_to_planner(percept)
        self.observation = self.model.observation_index(left, right)

    def close(self) -> None:
        """Close the twin (if it was built)."""
        if self.twin is not None:
            self.twin.close_now()


def _builder(name: str) -> Builder:
    module, function = name.split(":")
    build: Builder = getattr(importlib.import_module(module), function)
    return build


def serve(channel: Channel) -> None:
    """Receive a :class:`Start` and run its episode, the agent at the other end of ``channel``."""
    start = channel.receive()
    if start is None:
        return
    assert isinstance(start, Start), start
    port = AgentPort(channel, _builder(start.builder), start.frames)
    try:
        summary = run_scenario(start.scenario, port.build, on_step=port.on_step)
        port.finish(summary)
    finally:
        port.close()


def main(argv: Sequence[str] | None = None) -> int:
    """Serve one episode over the pipes named by their file descriptors; the exit status."""
    read_fd, write_fd = (int(fd) for fd in (sys.argv[1:] if argv is None else argv))
    channel = Channel(read_fd, write_fd)
    try:
        serve(channel)
    except (Stopped, BrokenPipeError):
        return 0
    except BaseException:
        with contextlib.suppress(OSError):  # the agent's end has gone
            channel.send(Crashed(traceback.format_exc()))
        return 1
    finally:
        channel.close()
    return 0
