"""Learning from logs: known frequencies back, model checks, same logs same file, set apart."""

from __future__ import annotations

import dataclasses
from collections import Counter
from pathlib import Path

import numpy as np
import pytest
import yaml

from behaviors.errors import ExecutiveInputError
from behaviors.lab import learning
from behaviors.lab.learner import learn
from planning.checks import check_model
from planning.clothes import load_clothes_model
from planning.statistics import read_statistics
from tests.behaviors.lab.learning_logs import calibration, episode, trial, zero_base

ROOT = Path(__file__).resolve().parents[3]
SHALLOW = "move L->R highest shallow/config-3"  # the action whose outcomes are scripted
DEEP = "move R->L highest deep/config-1"  # brings everything back to the left
#: Scripted outcomes of SHALLOW on 3 garments: 10 take none, 60 one, 30 two.
OUTCOMES = [0] * 10 + [1] * 60 + [2] * 30


def _shuttle_logs(folder: Path) -> tuple[list[Path], dict[str, np.ndarray]]:
    """Four episode logs holding the 100 scripted outcomes; the counts they should give."""
    folder.mkdir()
    order = np.random.default_rng(0).permutation(OUTCOMES)
    expected = {name: np.zeros((5, 5), dtype=np.int64) for name in (SHALLOW, DEEP, "left", "right")}
    paths = []
    for log in range(4):
        steps: list[tuple[str, tuple[int, int], list[str]]] = [
            (DEEP, (0, 3), ["left"] * 3)  # the first step: set apart (no truth before it)
        ]
        for j, k in enumerate(order[log * 25 : (log + 1) * 25]):
            k = int(k)
            seen_left = 3 if j % 2 == 0 else 2  # half the time one hidden
            steps.append((SHALLOW, (seen_left, 0), ["right"] * k + ["left"] * (3 - k)))
            expected[SHALLOW][3, k] += 1
            expected["left"][3, seen_left] += 1
            expected["right"][0, 0] += 1
            steps.append((DEEP, (3 - k, k), ["left"] * 3))  # seen exactly
            expected[DEEP][k, k] += 1
            expected["left"][3 - k, 3 - k] += 1
            expected["right"][k, k] += 1
        steps.append(("", (3, 0), ["left"] * 3))  # the last step: no action
        expected["left"][3, 3] += 1
        expected["right"][0, 0] += 1
        paths.append(episode(folder / f"episode-{log}.jsonl", steps))
    (folder / "episodes.jsonl").write_text('{"seed": 1}\n')  # an experiment's index: skipped
    return paths, expected


def test_known_outcome_frequencies_are_recovered_within_the_smoothing(tmp_path: Path) -> None:
    base = zero_base(tmp_path / "zero.yaml", alpha=1.0)
    _, expected = _shuttle_logs(tmp_path / "logs")
    result = learn([tmp_path / "logs"], base, tmp_path / "learned.yaml")
    assert [p.name for p in result.skipped] == ["episodes.jsonl"]
    assert len(result.logs) == 4
    stats = read_statistics(tmp_path / "learned.yaml")
    raw = yaml.safe_load((tmp_path / "learned.yaml").read_text())
    for name in (SHALLOW, DEEP):
        assert raw["grasp"][name]["table"] == expected[name].tolist()
    for area in ("left", "right"):
        assert raw["observe"][area]["table"] == expected[area].tolist()
    # untouched actions keep the base's (zero) counts
    assert raw["grasp"]["remove L"]["table"] == [[0] * 5] * 5
    shallow = stats.grasp[[a.name for a in stats.actions].index(SHALLOW)].probabilities
    frequencies = np.array([10, 60, 30, 0]) / 100
    bound = 1.0 * 4 / (100 + 1.0 * 4)  # alpha * possible cells / (N + alpha * possible)
    assert np.abs(shallow[3, :4] - frequencies).max() <= bound
    assert shallow[3, 1] == pytest.approx((60 + 1) / (100 + 4))
    seen = stats.observe["left"].probabilities[3]
    row = expected["left"][3]
    assert row[2] == 48  # 13 of each log's 25 shallow moves saw all three, 12 saw two
    assert seen.tolist() == pytest.approx(((row + 1) / (row.sum() + 5)).tolist())
    assert result.total.grasp_apart == Counter({learning.FIRST_STEP: 4, learning.NO_ACTION: 4})
    assert result.total.observe_apart == Counter({learning.FIRST_STEP: 8})


def test_a_start_line_makes_the_first_step_count(tmp_path: Path) -> None:
    """The scene's truth before step 0 (the log's ``start`` line): its grasp and view count."""
    steps = [
        (DEEP, (0, 3), ["left", "left", "right"]),  # took two of the three on the right
        ("", (2, 1), ["left", "left", "right"]),
    ]
    folder = tmp_path / "logs"
    folder.mkdir()
    new = episode(folder / "new.jsonl", steps, start=["right"] * 3)
    old = episode(tmp_path / "old.jsonl", steps)
    base = zero_base(tmp_path / "zero.yaml")
    learn([new], base, tmp_path / "new.yaml")
    raw = yaml.safe_load((tmp_path / "new.yaml").read_text())
    assert np.array(raw["grasp"][DEEP]["table"])[3].tolist() == [0, 0, 1, 0, 0]
    assert np.array(raw["observe"]["right"]["table"])[3].tolist() == [0, 0, 0, 1, 0]
    assert np.array(raw["observe"]["left"]["table"])[0].tolist() == [1, 0, 0, 0, 0]
    result = learn([old], base, tmp_path / "old.yaml")
    assert result.total.grasp_apart[learning.FIRST_STEP] == 1
    raw = yaml.safe_load((tmp_path / "old.yaml").read_text())
    assert raw["grasp"][DEEP]["table"] == [[0] * 5] * 5


def test_the_learned_file_passes_the_model_checks(tmp_path: Path) -> None:
    paths, _ = _shuttle_logs(tmp_path / "logs")
    out = tmp_path / "learned.yaml"
    learn(paths, ROOT / "models" / "twin.yaml", out)
    model = load_clothes_model(out)
    check_model(model.pomdp, source=str(out))
    assert len(model.actions) == 22


def test_learning_from_the_same_logs_twice_gives_the_same_bytes(tmp_path: Path) -> None:
    paths, _ = _shuttle_logs(tmp_path / "logs")
    base = ROOT / "models" / "twin.yaml"
    first = learn([tmp_path / "logs"], base, tmp_path / "one.yaml")
    second = learn([tmp_path / "logs"], base, tmp_path / "two.yaml")
    assert (tmp_path / "one.yaml").read_bytes() == (tmp_path / "two.yaml").read_bytes()
    assert first.out_sha256 == second.out_sha256
    # a log named twice (a file and its folder) counts once
    third = learn([*paths, tmp_path / "logs"], base, tmp_path / "three.yaml")
    assert (tmp_path / "three.yaml").read_bytes() == (tmp_path / "one.yaml").read_bytes()
    assert len(third.logs) == 4


def test_the_base_counts_are_the_prior_and_the_rest_of_the_base_is_kept(tmp_path: Path) -> None:
    paths, expected = _shuttle_logs(tmp_path / "logs")
    base_path = ROOT / "models" / "twin.yaml"
    learn(paths, base_path, tmp_path / "learned.yaml")
    base = yaml.safe_load(base_path.read_text())
    learned = yaml.safe_load((tmp_path / "learned.yaml").read_text())
    for key in ("format", "discount", "rewards", "initial_belief", "more_than_three", "actions"):
        assert learned[key] == base[key]
    for name in (SHALLOW, DEEP):
        total = np.array(base["grasp"][name]["table"]) + expected[name]
        assert learned["grasp"][name]["table"] == total.tolist()
        assert learned["grasp"][name]["trials"] == int(total.sum())
    # per direction: the L->R twin of DEEP learned nothing, DEEP did
    twin_of_deep = DEEP.replace("R->L", "L->R")
    assert learned["grasp"][twin_of_deep]["table"] == base["grasp"][twin_of_deep]["table"]
    # per area: both areas started from the same shared table, now they differ
    assert base["observe"]["left"]["table"] == base["observe"]["right"]["table"]
    for area in ("left", "right"):
        total = np.array(base["observe"][area]["table"]) + expected[area]
        assert learned["observe"][area]["table"] == total.tolist()
    assert learned["provenance"].startswith(base["provenance"])
    for path in paths:
        digest = learning.hashlib.sha256(path.read_bytes()).hexdigest()
        assert f"log sha256 {digest} {path.name} (episode)" in learned["provenance"]
        assert str(path.parent) not in learned["provenance"]
    assert f"added grasp[{SHALLOW}]: {expected[SHALLOW].tolist()}" in learned["provenance"]


def test_a_log_already_in_the_base_is_refused(tmp_path: Path) -> None:
    paths, _ = _shuttle_logs(tmp_path / "logs")
    learn(paths[:2], ROOT / "models" / "twin.yaml", tmp_path / "once.yaml")
    with pytest.raises(ExecutiveInputError, match="already learned into"):
        learn(paths[1:], tmp_path / "once.yaml", tmp_path / "twice.yaml")
    assert not (tmp_path / "twice.yaml").exists()
    learn(paths[2:], tmp_path / "once.yaml", tmp_path / "more.yaml")  # the others are new


def test_unattributable_steps_are_counted_apart(tmp_path: Path) -> None:
    base = zero_base(tmp_path / "zero.yaml")
    first = (DEEP, (0, 3), ["left", "left", "right"])
    logs = [
        episode(tmp_path / "aborted.jsonl", [first, (SHALLOW, (2, 1), ["right"] * 3)], "aborted"),
        episode(tmp_path / "cut.jsonl", [first, (SHALLOW, (2, 1), ["right"] * 3)], None),
        episode(
            tmp_path / "astray.jsonl",
            [
                first,
                (SHALLOW, (2, 1), ["stray", "left", "right"]),  # one went stray
                (DEEP, (1, 1), ["left", "right", "right"]),  # seen with one stray; came back
                (DEEP, (1, 2), ["right", "right", "right"]),  # a R->L move took left to right
                (SHALLOW, (0, 3), ["right", "right", "right"]),  # 0 of 0 taken: counted
                ("", (0, 3), ["right"] * 3),
            ],
        ),
        episode(  # an older log without places: counts only
            tmp_path / "old.jsonl",
            [
                first,
                (SHALLOW, (2, 1), ["elsewhere", "left", "right"]),
                (SHALLOW, (1, 1), ["elsewhere", "right", "right"]),  # the lost one stays lost
                ("", (0, 2), ["elsewhere", "right", "right"]),
            ],
            with_places=False,
        ),
        calibration(
            tmp_path / "calibration.jsonl",
            [
                trial("highest deep/config-1", "right", 3, None, (-1, -1), "discarded: pile"),
                trial("highest deep/config-1", "right", 3, 3, (0, 2), "ended stray or lost: [1]"),
            ],
        ),
    ]
    result = learn(logs, base, tmp_path / "learned.yaml")
    t = result.total
    assert t.grasp_apart == Counter(
        {
            learning.ABORTED: 2,
            learning.CUT_SHORT: 2,
            learning.FIRST_STEP: 2,
            learning.WENT_ASTRAY: 3,  # astray steps 1 (went) and 2 (came back), old step 1
            learning.AGAINST_ACTION: 1,
            learning.NO_ACTION: 2,
            learning.DISCARDED: 1,
            learning.TRIAL_ASTRAY: 1,
        }
    )
    assert t.observe_apart == Counter(
        {
            learning.ABORTED: 4,
            learning.CUT_SHORT: 4,
            learning.FIRST_STEP: 4,
            learning.STRAY_WHEN_SEEN: 2,
            learning.DISCARDED: 2,
        }
    )
    # counted: astray's 0-of-0 shallow move, old's shallow move taking 1 of 1
    assert {k: v.tolist() for k, v in t.grasp.items()} == {
        SHALLOW: [[1, 0, 0, 0, 0], [0, 1, 0, 0, 0], [0] * 5, [0] * 5, [0] * 5]
    }
    # the stray calibration trial's observations still count (seen before the grasp),
    # beside astray's last two steps seeing all three on the right
    assert t.observe["right"][3].tolist() == [0, 0, 1, 2, 0]
    assert t.observation_samples == 2 * 4 + 2 * 3 + 2  # astray, old, the calibration trial
    load_clothes_model(tmp_path / "learned.yaml")


def test_calibration_trials_learn_per_direction(tmp_path: Path) -> None:
    log = calibration(
        tmp_path / "calibration.jsonl",
        [
            trial("highest shallow/config-3", "right", 2, 1, (0, 2)),
            trial("highest shallow/config-3", "left", 2, 2, (1, 0)),
            trial("remove", "left", 5, 1, (4, 0)),
        ],
    )
    result = learn([log], zero_base(tmp_path / "zero.yaml"), tmp_path / "learned.yaml")
    grasp = {k: v.tolist() for k, v in result.total.grasp.items()}
    assert grasp["move R->L highest shallow/config-3"][2] == [0, 1, 0, 0, 0]
    assert grasp["move L->R highest shallow/config-3"][2] == [0, 0, 1, 0, 0]
    assert grasp["remove L"][4] == [0, 1, 0, 0, 0]
    assert result.total.observe["left"].tolist()[4] == [0, 0, 0, 0, 1]
    assert result.total.observe["left"].tolist()[2] == [0, 1, 0, 0, 0]
    assert result.total.observe["left"].tolist()[0] == [1, 0, 0, 0, 0]
    assert result.total.observe["right"].tolist()[0] == [2, 0, 0, 0, 0]
    assert result.total.observe["right"].tolist()[2] == [0, 0, 1, 0, 0]


def test_a_real_episode_log_written_by_the_executive_is_learned(tmp_path: Path) -> None:
    """The fakes' episodes (seeded grasps catching 0, 1, 2 with p 0.2, 0.6, 0.2)."""
    from behaviors.episodes.scenario import load_scenario
    from behaviors.episodes.session import run_scenario
    from tests.behaviors.conftest import write_scenario
    from tests.behaviors.fakes import FAKE_MODEL, fake_builder

    scenario = load_scenario(write_scenario(tmp_path, step_budget=20))
    logs = []
    for seed in range(60):
        path = tmp_path / f"fake-seed{seed}.jsonl"
        with path.open("w") as stream:
            run_scenario(dataclasses.replace(scenario, seed=seed), fake_builder, log=stream)
        logs.append(path)
    actions = [
        {"name": a.name, "kind": a.kind, "source": a.source, "point": a.grasp_point,
         "depth": a.depth, "hand": a.hand}
        for a in FAKE_MODEL.actions
    ]  # fmt: skip
    base = zero_base(tmp_path / "zero.yaml", alpha=0.0, actions=actions)
    with pytest.raises(Exception, match="expected at least one trial"):
        learn(logs, base, tmp_path / "learned.yaml")  # alpha 0 and rows never seen: refused
    assert not (tmp_path / "learned.yaml").exists()
    base = zero_base(tmp_path / "zero.yaml", alpha=1.0, actions=actions)
    result = learn(logs, base, tmp_path / "learned.yaml")
    move = result.total.grasp["move R->L highest deep"]
    rows = move[2:].sum(axis=0)[:3]  # from 2 or more garments: taken 0, 1, 2
    assert rows.sum() >= 40
    assert np.abs(rows / rows.sum() - [0.2, 0.6, 0.2]).max() < 0.15
    # the fakes' perception sees the truth: observation tables are diagonal
    for table in result.total.observe.values():
        assert table.sum() > 0 and (table == np.diag(np.diag(table))).all()
    load_clothes_model(tmp_path / "learned.yaml")
