"""Statistics files: units, smoothing, provenance and the error messages."""

from __future__ import annotations

import copy
import json
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml

from planning.clothes_actions import PAPER_ACTIONS
from planning.errors import PlanningInputError
from planning.statistics import parse_statistics, read_statistics
from planning.synthetic import synthetic_statistics

PAPER = Path(__file__).resolve().parents[2] / "models" / "paper.yaml"


def _paper() -> dict[str, Any]:
    data: dict[str, Any] = yaml.safe_load(PAPER.read_text())
    return copy.deepcopy(data)


def _two_actions(grasp: dict[str, Any], observe: dict[str, Any]) -> dict[str, Any]:
    return {
        "format": "clothsep-statistics/1",
        "actions": [
            {"kind": "move", "source": "right", "point": "wrinkle", "depth": "deep", "hand": "c"},
            {"kind": "remove", "source": "left"},
        ],
        "grasp": {"move R->L wrinkle deep/c": grasp, "remove L": grasp},
        "observe": {"left": observe, "right": observe},
    }


COUNTS = {
    "units": "counts",
    "source": "twin calibration run 3",
    "table": [[7, 0, 0, 0, 0], [2, 8, 0, 0, 0], [1, 5, 4, 0, 0], [0, 3, 3, 4, 0], [0, 0, 0, 0, 0]],
}
PERCENT_EYE = {
    "units": "percent",
    "source": "perfect camera",
    "table": (np.eye(5) * 100).tolist(),
}


def test_paper_file_has_table_ii_and_table_i_exactly() -> None:
    stats = read_statistics(PAPER)
    assert stats.actions == PAPER_ACTIONS
    table_ii = np.array(
        [
            [100, 0, 0, 0, 0],
            [0, 79, 26, 10, 3.5],
            [0, 9, 71, 31, 7.5],
            [0, 6, 3, 48, 30.5],
            [0, 6, 0, 11, 58.5],
        ]
    )  # as printed: rows = seen, columns = present
    for area in ("left", "right"):
        np.testing.assert_allclose(stats.observe[area].probabilities, table_ii.T / 100, atol=1e-15)
    table_i = np.array(
        [
            [100, 20, 20, 30, 30],
            [0, 80, 50, 30, 50],
            [0, 0, 30, 30, 20],
            [0, 0, 0, 10, 0],
            [0, 0, 0, 0, 0],
        ]
    )  # as printed: rows = taken, columns = present
    assert stats.actions[9].name == "move R->L wrinkle shallow/config-3"
    np.testing.assert_allclose(stats.grasp[9].probabilities, table_i.T / 100, atol=1e-15)
    assert "Table I" in stats.grasp[9].origin.source
    assert stats.more_than_cap == ((4, 0.5), (5, 0.5))


def test_counts_are_smoothed_over_possible_cells_only() -> None:
    data = _two_actions(COUNTS, PERCENT_EYE)
    data["smoothing"] = {"alpha": 0.5}
    stats = parse_statistics(data, "calib.yaml")
    p = stats.grasp[0].probabilities
    # row 2 present: counts 1, 5, 4 over the 3 possible cells (0, 1, 2 taken)
    np.testing.assert_allclose(p[2], [1.5 / 11.5, 5.5 / 11.5, 4.5 / 11.5, 0, 0])
    # row >3 has no trials: smoothing alone makes it uniform over all 5 cells
    np.testing.assert_allclose(p[4], np.full(5, 0.2))
    assert stats.grasp[0].origin.trials == 37
    assert stats.grasp[0].origin.smoothing_alpha == 0.5
    np.testing.assert_array_equal(stats.observe["left"].probabilities, np.eye(5))


def test_json_is_accepted(tmp_path: Path) -> None:
    path = tmp_path / "calib.json"
    data = _two_actions(COUNTS, PERCENT_EYE)
    data["more_than_three"] = {"4": 0.25, "6": 0.75}
    path.write_text(json.dumps(data))
    stats = read_statistics(path)
    assert [a.name for a in stats.actions] == ["move R->L wrinkle deep/c", "remove L"]
    assert stats.actions[1].grasp_point == "highest" and stats.actions[1].hand == "pinch"
    assert stats.more_than_cap == ((4, 0.25), (6, 0.75))


def _error(data: dict[str, Any]) -> str:
    with pytest.raises(PlanningInputError) as raised:
        parse_statistics(data, "stats.yaml")
    return str(raised.value)


def test_impossible_grasp_cell_names_action_and_cell() -> None:
    data = _paper()
    data["grasp"]["remove L"] = copy.deepcopy(data["grasp"]["remove L"])
    data["grasp"]["remove L"]["table"][1] = [5, 90, 5, 0, 0]
    message = _error(data)
    assert message.startswith("stats.yaml: grasp[remove L].table row 1 (1 present), column 2")
    assert "cannot take 2 of 1" in message


def test_row_not_summing_names_area_and_row() -> None:
    data = _paper()
    data["observe"]["left"] = copy.deepcopy(data["observe"]["left"])
    data["observe"]["left"]["table"][3][1] = 12.0
    message = _error(data)
    assert message.startswith("stats.yaml: observe[left].table row 3 (3 present)")
    assert "summing to 100" in message and "102" in message


@pytest.mark.parametrize(
    ("edit", "fragment"),
    [
        (lambda d: d.pop("observe"), "observe: expected a mapping"),
        (lambda d: d["observe"].pop("right"), "observe[right]: expected a table"),
        (lambda d: d["grasp"].pop("remove R"), "grasp[remove R]: expected a table"),
        (lambda d: d["grasp"].update({"fly": {}}), "grasp: expected only fields"),
        (lambda d: d.update(format="x/2"), "format: expected 'clothsep-statistics/1'"),
        (lambda d: d.update(discount=1.0), "discount: expected a number in (0, 1)"),
        (lambda d: d.update(more_than_three={3: 1.0}), "more_than_three: expected counts of 4"),
        (lambda d: d.update(initial_belief={"left": [1, 0, 0, 0, 0]}), "initial_belief"),
        (lambda d: d["rewards"].update(remove_one="x"), "rewards.remove_one: expected a number"),
        (lambda d: d.update(grsp=1), "top level: expected only fields"),
    ],
)
def test_bad_fields_are_named(edit: Any, fragment: str) -> None:
    data = _paper()
    edit(data)
    message = _error(data)
    assert message.startswith("stats.yaml: ")
    assert fragment in message, message


def test_cell_of_wrong_type_is_named() -> None:
    data = _two_actions(copy.deepcopy(COUNTS), PERCENT_EYE)
    data["grasp"]["remove L"] = copy.deepcopy(COUNTS)
    data["grasp"]["remove L"]["table"][2][1] = 2.5
    assert "grasp[remove L].table row 2 (2 present), column 1 (1 taken)" in _error(data)


def test_counts_with_no_trials_and_no_smoothing_is_an_error() -> None:
    data = _two_actions(COUNTS, PERCENT_EYE)
    data["smoothing"] = {"alpha": 0}
    assert "row 4 (>3 present): expected at least one trial" in _error(data)


def test_yaml_syntax_error_names_line(tmp_path: Path) -> None:
    path = tmp_path / "broken.yaml"
    path.write_text("format: clothsep-statistics/1\ngrasp: [\n  1, 2\nobserve: {\n")
    with pytest.raises(PlanningInputError, match=r"broken\.yaml: line \d+: expected valid YAML"):
        read_statistics(path)


# -- the count cap K ---------------------------------------------------------------------


def _k8() -> dict[str, Any]:
    return synthetic_statistics(8)


def test_count_cap_sizes_tables_and_defaults() -> None:
    data = _k8()
    del data["more_than_cap"]
    stats = parse_statistics(data, "k8.yaml")
    assert stats.count_cap == 8 and stats.buckets.size == 10
    assert all(t.probabilities.shape == (10, 10) for t in stats.grasp)
    assert stats.observe["left"].probabilities.shape == (10, 10)
    assert stats.more_than_cap == ((9, 1.0),)  # default: exactly K + 1
    # default start: all on the right, uniform over 1..>8
    np.testing.assert_allclose(stats.initial_belief[0, 1:], np.full(9, 1 / 9))
    assert stats.initial_belief[1:].sum() == 0.0 and stats.initial_belief[0, 0] == 0.0


def test_absent_count_cap_is_the_papers_three() -> None:
    stats = read_statistics(PAPER)
    assert stats.count_cap == 3 and stats.more_than_cap == ((4, 0.5), (5, 0.5))


def test_more_than_cap_is_the_new_name_of_more_than_three() -> None:
    old = _paper()
    new = _paper()
    new["more_than_cap"] = new.pop("more_than_three")
    new["count_cap"] = 3
    a, b = parse_statistics(old, "old.yaml"), parse_statistics(new, "new.yaml")
    assert a.more_than_cap == b.more_than_cap and a.count_cap == b.count_cap == 3


@pytest.mark.parametrize("cap", [0, -2, 2.5, 8.0, "8", True, None, 21])
def test_bad_count_cap_is_named(cap: object) -> None:
    data = _k8()
    data["count_cap"] = cap
    message = _error(data)
    assert message == f"stats.yaml: count_cap: expected an integer from 1 to 20, found {cap!r}"


@pytest.mark.parametrize(
    ("edit", "fragment"),
    [
        (
            lambda d: d["observe"].update(left=PERCENT_EYE),
            "stats.yaml: observe[left].table: expected 10 rows (garments present 0..8, >8; "
            "count_cap 8), found 5 rows",
        ),
        (
            lambda d: d["grasp"]["remove L"]["table"][3].pop(),
            "stats.yaml: grasp[remove L].table row 3 (3 present): expected 10 numbers "
            "(garments taken 0..8, >8; count_cap 8)",
        ),
        (
            lambda d: d.update(more_than_three=d.pop("more_than_cap")),
            "stats.yaml: more_than_three: expected only with count_cap 3 (here 8): "
            "use more_than_cap",
        ),
        (
            lambda d: d.update(more_than_three={9: 1.0}),
            "stats.yaml: more_than_cap: expected either more_than_cap or more_than_three",
        ),
        (
            lambda d: d.update(more_than_cap={8: 1.0}),
            "stats.yaml: more_than_cap: expected counts of 9 or more, found 8",
        ),
        (
            lambda d: d.update(initial_belief={"left": [1, 0, 0, 0, 0], "right": [0] * 10}),
            "stats.yaml: initial_belief.left: expected a list of 10 probabilities",
        ),
    ],
)
def test_tables_of_the_wrong_size_for_the_cap_are_named(edit: Any, fragment: str) -> None:
    data = _k8()
    data["grasp"]["remove L"] = copy.deepcopy(data["grasp"]["remove L"])
    edit(data)
    assert _error(data).startswith(fragment)


def test_a_paper_table_in_a_cap_eight_file_names_file_field_and_size(tmp_path: Path) -> None:
    data = _paper()
    data["count_cap"] = 8
    path = tmp_path / "mixed.yaml"
    path.write_text(yaml.safe_dump(data))
    with pytest.raises(PlanningInputError) as raised:
        read_statistics(path)
    assert str(raised.value).startswith(f"{path}: ")
    assert "expected 10 rows" in str(raised.value) and "count_cap 8" in str(raised.value)
