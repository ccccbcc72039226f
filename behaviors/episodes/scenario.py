"""Scenario files (YAML): what one episode is set up with.

Example (``scenarios/default.yaml``)::

    name: default
    seed: 7
    garments:                       # one entry per garment, all start on the right
      - {size_m: [0.30, 0.25], colour: [200, 40, 40]}
    occlusion: partial              # partial | total
    model: ../models/paper.yaml     # relative to this file
    policy: ../models/paper.policy
    planner: pomdp                  # pomdp | mdp | pomcp | pouct (diagnostics: oracle |
                                    # random | greedy)
    planning_budget: {simulations: 1000}   # optional, pomcp and pouct only: the search per
                                    # decision (behaviors/episodes/scenario_budget.py)
    step_budget: 40                 # actions before the episode is truncated
    goal_threshold: 0.95            # P(table empty) that ends the episode as goal
    camera_noise: {depth_std_m: 0.002}
    motion_timeout_s: 20.0          # simulated seconds per motion
    paper_row: pomdp-3-partial      # optional: the paper's Table III row it reproduces
    retire_in_basket: false         # optional: garments wholly in the basket leave the
                                    # simulation (faster big piles; twin/config.py)
    park_resting: false             # optional: resting cloth leaves the solve while the
                                    # hand carries other cloth (twin/config.py)
    perception: project             # optional: project | colour-histogram (the paper's
                                    # count; perception/histogram.py)

Every field is checked; a bad one raises :class:`ExecutiveInputError`
"FILE: field: expected ..., found ...".
"""

from __future__ import annotations

import hashlib
import json
import os
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from behaviors.episodes.paper import PAPER_TABLE_III
from behaviors.episodes.scenario_budget import planning_budget
from behaviors.episodes.scenario_deadline import Deadline, deadline
from behaviors.episodes.scenario_world import (
    DEFAULT_WORLD,
    Items,
    camera_for,
    grasps_for,
    mapping_field,
    pattern_items,
    pattern_of,
    plain,
    world_field,
)
from behaviors.errors import ExecutiveInputError
from perception.params import PERCEPTION_MODES, PerceptionMode
from planning.online.settings import SearchSettings
from twin.config import MAX_GARMENTS

#: The repository root: scenario paths are stored relative to it in episode logs.
PROJECT_ROOT = Path(__file__).resolve().parents[2]
SCENARIO_DIR = PROJECT_ROOT / "scenarios"
DEFAULT_SCENARIO = SCENARIO_DIR / "default.yaml"

OCCLUSIONS = ("partial", "total")
#: ``oracle`` (reads ground truth), ``random`` (uniform actions) and ``greedy`` (removes
#: whatever it sees) are diagnostics (behaviors/executive/planners.py); ``pomcp`` and
#: ``pouct`` are pomdp-py's online searches (behaviors/executive/online.py).
PLANNERS = ("pomdp", "mdp", "pomcp", "pouct", "oracle", "random", "greedy")
FIELDS = (
    "name",
    "description",
    "seed",
    "garments",
    "occlusion",
    "model",
    "policy",
    "planner",
    "step_budget",
    "goal_threshold",
    "camera_noise",
    "motion_timeout_s",
    "paper_row",
    "retire_in_basket",
    "park_resting",
    "perception",
    "world",
    "grasps",
    "camera",
    "planning_budget",
    "deadline",
)
REQUIRED = ("seed", "garments", "occlusion", "model", "policy", "planner", "step_budget")


@dataclass(frozen=True)
class Garment:
    """One garment: flat size and colour.

    Attributes:
        width_m: metres.
        length_m: metres.
        colour: ``(r, g, b)``, 0–255.
        mass_kg: kg; None: ``behaviors.episodes.wiring.GARMENT_MASS_KG``.
        pattern: the pattern's fields (behaviors/episodes/scenario_world.py), () for
            a plain garment.
    """

    width_m: float
    length_m: float
    colour: tuple[int, int, int]
    mass_kg: float | None = None
    pattern: Items = ()

    def to_dict(self) -> dict[str, Any]:
        """The garment as scenario data (``mass_kg`` and ``pattern`` only when set)."""
        data: dict[str, Any] = {
            "size_m": [self.width_m, self.length_m],
            "colour": list(self.colour),
        }
        if self.mass_kg is not None:
            data["mass_kg"] = self.mass_kg
        if self.pattern:
            data["pattern"] = plain(self.pattern)
        return data


@dataclass(frozen=True)
class CameraNoise:
    """Noise added to the camera's frames.

    Attributes:
        depth_std_m: standard deviation of Gaussian depth noise, metres.
    """

    depth_std_m: float = 0.0


@dataclass(frozen=True)
class Scenario:
    """A validated scenario.

    Attributes:
        name: short name.
        description: free text.
        seed: the run's one seed (``numpy.random.SeedSequence``).
        garments: the garments, all starting in the right area.
        occlusion: ``partial`` (garments overlap) or ``total`` (some hidden under others).
        model: statistics file (planning's clothes model), absolute path.
        policy: policy file, absolute path (need not exist for the ``mdp`` planner).
        planner: ``pomdp`` (alpha-vector policy) or ``mdp`` (baseline, perceptions as truth),
            ``pomcp`` or ``pouct`` (pomdp-py's online searches); or a diagnostic:
            ``oracle``, ``random`` or ``greedy``.
        step_budget: actions before truncation.
        goal_threshold: P(table empty) ending the episode as *goal*, in (0, 1].
        camera_noise: frame noise.
        motion_timeout_s: simulated seconds a motion may run.
        source: where it was read from (for messages).
        paper_row: the key of the paper's Table III row it reproduces
            (:data:`behaviors.episodes.paper.PAPER_TABLE_III`), "" for none.
        retire_in_basket: the twin takes garments lying wholly in the basket out of
            the simulation (``twin.config.TwinConfig``); written to a log header only
            when set, so the headers of scenarios without it stay as they were.
        park_resting: the twin takes resting cloth out of the solve while the hand
            carries other cloth (``twin.config.TwinConfig``); in a header only when set.
        perception: how perception counts garments (``perception.params.PerceptionMode``):
            ``project`` (the default) or ``colour-histogram`` (the paper's count);
            written to a log header only when not the default, likewise.
        garment_draw: with ``garments: {draw: N}``, N garments drawn for the world from
            each episode's twin seed (``twin.world.World.config``; ``garments`` is
            then empty); 0: the listed ``garments``.
        world: ``clean`` (the default) or ``laundry`` (twin/world.py); ``grasps`` and
            ``camera``: its overrides (behaviors/episodes/scenario_world.py); each
            written to a log header only when not the default.
        planning_budget: the online planners' search per decision
            (behaviors/episodes/scenario_budget.py); None for the other planners (and
            then not in a log header).
        deadline: the POMDP planner counts the actions it has left
            (behaviors/episodes/scenario_deadline.py); None: the policy alone (and then
            not in a log header).
    """

    name: str
    description: str
    seed: int
    garments: tuple[Garment, ...]
    occlusion: str
    model: Path
    policy: Path
    planner: str
    step_budget: int
    goal_threshold: float
    camera_noise: CameraNoise
    motion_timeout_s: float
    source: str
    paper_row: str = ""
    retire_in_basket: bool = False
    park_resting: bool = False
    perception: PerceptionMode = "project"
    world: str = DEFAULT_WORLD
    garment_draw: int = 0
    grasps: Items = ()
    camera: Items = ()
    planning_budget: SearchSettings | None = None
    deadline: Deadline | None = None

    @property
    def garment_count(self) -> int:
        """Garments in the pile (listed or drawn)."""
        return self.garment_draw or len(self.garments)

    def pile_recipe(self) -> str:
        """sha256 (hex) of what draws the pile: the seed, the garments and the occlusion.

        Two scenarios with the same recipe start from the same pile on the same
        machine and twin code, whatever their model, planner or budgets (the twin's
        seed is drawn from ``seed`` alone); ``clothsep compare`` checks it.
        """
        recipe = {
            "seed": self.seed,
            "garments": {"draw": self.garment_draw, "world": self.world}
            if self.garment_draw
            else [
                [g.width_m, g.length_m, *g.colour]
                + ([g.mass_kg] if g.mass_kg is not None else [])
                + ([plain(g.pattern)] if g.pattern else [])
                for g in self.garments
            ],
            "occlusion": self.occlusion,
        }
        text = json.dumps(recipe, sort_keys=True, separators=(",", ":"))
        return hashlib.sha256(text.encode("utf-8")).hexdigest()

    def to_dict(self) -> dict[str, Any]:
        """The scenario as plain data (for the log header): paths relative to the project root.

        Loading it back with :func:`scenario_from_dict` (``base=PROJECT_ROOT``)
        gives an equal scenario.
        """
        data: dict[str, Any] = {
            "name": self.name,
            "description": self.description,
            "seed": self.seed,
            "garments": {"draw": self.garment_draw}
            if self.garment_draw
            else [g.to_dict() for g in self.garments],
            "occlusion": self.occlusion,
            "model": portable_path(self.model),
            "policy": portable_path(self.policy),
            "planner": self.planner,
            "step_budget": self.step_budget,
            "goal_threshold": self.goal_threshold,
            "camera_noise": {"depth_std_m": self.camera_noise.depth_std_m},
            "motion_timeout_s": self.motion_timeout_s,
            "paper_row": self.paper_row,
        }
        if self.retire_in_basket:
            data["retire_in_basket"] = True
        if self.park_resting:
            data["park_resting"] = True
        if self.perception != PERCEPTION_MODES[0]:
            data["perception"] = self.perception
        if self.world != DEFAULT_WORLD:
            data["world"] = self.world
        if self.grasps:
            data["grasps"] = plain(self.grasps)
        if self.camera:
            data["camera"] = plain(self.camera)
        if self.planning_budget is not None:
            data["planning_budget"] = self.planning_budget.to_dict()
        if self.deadline is not None:
            data["deadline"] = self.deadline.to_dict()
        return data


def portable_path(path: Path) -> str:
    """``path`` relative to the project root if inside it (POSIX form), else absolute."""
    try:
        return path.resolve().relative_to(PROJECT_ROOT).as_posix()
    except ValueError:
        return str(path.resolve())


class _Checker:
    def __init__(self, source: str) -> None:
        self.source = source

    def fail(self, field: str, expected: str, found: Any) -> ExecutiveInputError:
        return ExecutiveInputError(f"{self.source}: {field}: expected {expected}, found {found!r}")

    def flag(self, data: Mapping[str, Any], field: str) -> bool:
        value = data.get(field, False)
        if not isinstance(value, bool):
            raise self.fail(field, "true or false", value)
        return value

    def integer(self, data: Mapping[str, Any], field: str, low: int, high: int) -> int:
        value = data[field]
        if isinstance(value, bool) or not isinstance(value, int) or not low <= value <= high:
            raise self.fail(field, f"an integer in [{low}, {high}]", value)
        return value

    def number(
        self, value: Any, field: str, low: float, high: float, low_open: bool = False
    ) -> float:
        ok = isinstance(value, int | float) and not isinstance(value, bool)
        if ok:
            ok = (low < value if low_open else low <= value) and value <= high
        if not ok:
            bracket = "(" if low_open else "["
            raise self.fail(field, f"a number in {bracket}{low:g}, {high:g}]", value)
        return float(value)

    def choice(self, data: Mapping[str, Any], field: str, options: tuple[str, ...]) -> str:
        value = data[field]
        if value not in options:
            raise self.fail(field, " or ".join(options), value)
        return str(value)

    def garment(self, index: int, item: Any) -> Garment:
        field = f"garments[{index}]"
        if (
            not isinstance(item, Mapping)
            or not {"size_m", "colour"} <= set(item)
            or set(item) - {"size_m", "colour", "mass_kg", "pattern"}
        ):
            raise self.fail(field, "a mapping with size_m, colour (and mass_kg, pattern)", item)
        size = item["size_m"]
        if not isinstance(size, list) or len(size) != 2:
            raise self.fail(f"{field}.size_m", "[width, length] in metres", size)
        width, length = (self.number(v, f"{field}.size_m", 0.05, 2.0) for v in size)
        colour = item["colour"]
        if (
            not isinstance(colour, list)
            or len(colour) != 3
            or not all(isinstance(c, int) and not isinstance(c, bool) for c in colour)
            or not all(0 <= c <= 255 for c in colour)
        ):
            raise self.fail(f"{field}.colour", "[r, g, b] integers 0-255", colour)
        rgb = (colour[0], colour[1], colour[2])
        mass = item.get("mass_kg")
        if mass is not None:
            mass = self.number(mass, f"{field}.mass_kg", 0.01, 1.0)
        pattern = (
            pattern_items(item["pattern"], f"{field}.pattern", self.source)
            if ("pattern" in item)
            else ()
        )
        garment = Garment(width, length, rgb, mass, pattern)
        found = pattern_of(pattern, rgb)
        if found is not None:
            found.validate(self.source, index, (width, length))
        return garment

    def path(self, data: Mapping[str, Any], field: str, base: Path, must_exist: bool) -> Path:
        value = data[field]
        if not isinstance(value, str) or not value:
            raise self.fail(field, "a file path", value)
        path = Path(value) if os.path.isabs(value) else base / value
        if must_exist and not path.is_file():
            raise self.fail(field, "an existing file", value)
        return path.resolve()


def scenario_from_dict(data: Any, *, source: str, base: Path) -> Scenario:
    """Validate plain data as a scenario; relative paths are resolved against ``base``."""
    check = _Checker(source)
    if not isinstance(data, Mapping):
        raise ExecutiveInputError(f"{source}: (top level): expected a mapping of fields")
    for name in data:
        if name not in FIELDS:
            raise check.fail(str(name), f"one of the fields {', '.join(FIELDS)}", name)
    for name in REQUIRED:
        if name not in data:
            raise ExecutiveInputError(f"{source}: {name}: missing (required)")
    garments = data["garments"]
    draw = 0
    if isinstance(garments, Mapping):
        count = garments.get("draw") if set(garments) == {"draw"} else None
        if isinstance(count, bool) or not isinstance(count, int) or not 1 <= count <= MAX_GARMENTS:
            raise check.fail(
                "garments", f"a list of garments or {{draw: 1..{MAX_GARMENTS}}}", garments
            )
        draw, garments = count, []
    elif not isinstance(garments, list) or not 1 <= len(garments) <= MAX_GARMENTS:
        raise check.fail("garments", f"a list of 1 to {MAX_GARMENTS} garments", garments)
    noise = data.get("camera_noise", {"depth_std_m": 0.0})
    if not isinstance(noise, Mapping) or set(noise) - {"depth_std_m"}:
        raise check.fail("camera_noise", "a mapping with depth_std_m", noise)
    planner = check.choice(data, "planner", PLANNERS)
    name = data.get("name", Path(source).stem)
    description = data.get("description", "")
    if not isinstance(name, str) or not name:
        raise check.fail("name", "a non-empty text", name)
    if not isinstance(description, str):
        raise check.fail("description", "text", description)
    step_budget = check.integer(data, "step_budget", 1, 10_000)
    return Scenario(
        name=name,
        description=description,
        seed=check.integer(data, "seed", 0, 2**63 - 1),
        garments=tuple(check.garment(i, g) for i, g in enumerate(garments)),
        garment_draw=draw,
        occlusion=check.choice(data, "occlusion", OCCLUSIONS),
        model=check.path(data, "model", base, must_exist=True),
        policy=check.path(data, "policy", base, must_exist=planner == "pomdp"),
        planner=planner,
        step_budget=step_budget,
        goal_threshold=check.number(
            data.get("goal_threshold", 0.95), "goal_threshold", 0.0, 1.0, low_open=True
        ),
        camera_noise=CameraNoise(
            check.number(noise.get("depth_std_m", 0.0), "camera_noise.depth_std_m", 0.0, 0.1)
        ),
        motion_timeout_s=check.number(
            data.get("motion_timeout_s", 20.0), "motion_timeout_s", 0.0, 3600.0, low_open=True
        ),
        source=source,
        paper_row=_paper_row(check, data),
        retire_in_basket=check.flag(data, "retire_in_basket"),
        park_resting=check.flag(data, "park_resting"),
        perception=_perception(check, data),
        planning_budget=planning_budget(data, planner, source),
        deadline=deadline(data, planner, step_budget, source),
        **_world(data, source, noise.get("depth_std_m", 0.0)),
    )


def _world(data: Mapping[str, Any], source: str, depth_std_m: Any) -> dict[str, Any]:
    """The world, grasps and camera fields (each checked against the twin's records)."""
    world = world_field(data, source)
    grasps = mapping_field(data, "grasps", source)
    camera = mapping_field(data, "camera", source)
    grasps_for(world, grasps, source)
    if isinstance(depth_std_m, int | float):
        camera_for(world, camera, float(depth_std_m), source)
    return {"world": world, "grasps": grasps, "camera": camera}


def _perception(check: _Checker, data: Mapping[str, Any]) -> PerceptionMode:
    """The optional ``perception`` field (default the project's count)."""
    value = data.get("perception", PERCEPTION_MODES[0])
    for mode in PERCEPTION_MODES:
        if value == mode:
            return mode
    raise check.fail("perception", " or ".join(PERCEPTION_MODES), value)


def _paper_row(check: _Checker, data: Mapping[str, Any]) -> str:
    value = data.get("paper_row", "")
    if value != "" and value not in PAPER_TABLE_III:
        raise check.fail("paper_row", "one of " + ", ".join(PAPER_TABLE_III), value)
    return str(value)


def load_scenario(
    path: str | os.PathLike[str], overrides: Mapping[str, Any] | None = None
) -> Scenario:
    """Read and validate a scenario file, with ``overrides`` (field → value) applied first.

    An override of ``planner`` to one that is not the POMDP's drops the file's
    ``deadline`` (the POMDP planner's own; ``run default.yaml --planner mdp`` is the
    MDP on the same piles) unless the overrides set a ``deadline`` too; a file that
    names both itself is refused.
    """
    source = Path(path)
    try:
        text = source.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise ExecutiveInputError(f"{source}: no such scenario file") from None
    except (OSError, UnicodeDecodeError) as error:
        raise ExecutiveInputError(f"{source}: cannot read the scenario ({error})") from None
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as error:
        where = getattr(error, "problem_mark", None)
        line = f"line {where.line + 1}" if where is not None else "(parse)"
        raise ExecutiveInputError(f"{source}: {line}: not valid YAML") from None
    if overrides and isinstance(data, dict):
        planner = overrides.get("planner", "pomdp")
        if planner != "pomdp" and "deadline" not in overrides:
            data = {key: value for key, value in data.items() if key != "deadline"}
        data = {**data, **overrides}
    return scenario_from_dict(data, source=str(source), base=source.resolve().parent)
