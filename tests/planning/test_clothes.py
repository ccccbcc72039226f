"""The clothes POMDP built from statistics: states, transitions, rewards, observations."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from planning.buckets import CountBuckets
from planning.cassandra import format_pomdp, parse_pomdp
from planning.checks import terminal_states
from planning.clothes import (
    EMPTY,
    OTHERWISE,
    OUTCOMES,
    REMOVE_LAST,
    REMOVE_ONE,
    REMOVE_SEVERAL,
    ClothesModel,
    build_clothes_model,
    load_clothes_model,
    outcome_rewards,
    outcome_table,
)
from planning.statistics import read_statistics

PAPER = Path(__file__).resolve().parents[2] / "models" / "paper.yaml"
# the paper's K = 3: state and observation indices are 5 * left + right
state_index = observation_index = CountBuckets(3).index


@pytest.fixture(scope="module")
def paper() -> ClothesModel:
    return load_clothes_model(PAPER)


def test_shape_names_and_start(paper: ClothesModel) -> None:
    m = paper.pomdp
    assert (m.n_states, m.n_actions, m.n_observations) == (25, 22, 25)
    assert m.discount == 0.95
    assert m.states[state_index(2, 4)] == "L2-Rgt3"
    assert m.observations[observation_index(4, 0)] == "seen-Lgt3-R0"
    assert sum(a.kind == "move" for a in paper.actions) == 20
    assert [a.name for a in paper.actions[20:]] == ["remove L", "remove R"]
    assert paper.actions[9].name == "move R->L wrinkle shallow/config-3"
    assert paper.actions[9].destination == "left"
    expected = np.zeros(25)
    expected[[state_index(0, n) for n in (1, 2, 3, 4)]] = 0.25
    np.testing.assert_array_equal(m.initial_belief, expected)
    np.testing.assert_array_equal(m.terminal, np.arange(25) == 0)


def test_empty_table_is_terminal_and_the_only_such_state(paper: ClothesModel) -> None:
    np.testing.assert_array_equal(terminal_states(paper.pomdp), paper.pomdp.terminal)


def test_move_takes_k_from_source_to_other_area(paper: ClothesModel) -> None:
    a = paper.action_index("move R->L wrinkle shallow/config-3")
    row = paper.pomdp.transition[a, state_index(1, 3)]
    g = paper.grasp[a][3]  # 3 present on the right
    for k in range(4):
        assert row[state_index(1 + k, 3 - k)] == pytest.approx(g[k])
    assert row.sum() == pytest.approx(1.0)


def test_taking_from_more_than_three_uses_its_distribution(paper: ClothesModel) -> None:
    # paper.yaml: >3 is 4 or 5 garments with probability 1/2 each
    a = paper.action_index("move R->L wrinkle shallow/config-3")
    row = paper.pomdp.transition[a, state_index(0, 4)]
    g = paper.grasp[a][4]
    assert row[state_index(0, 4)] == pytest.approx(g[0])
    assert row[state_index(1, 3)] == pytest.approx(g[1] / 2)  # 4 - 1
    assert row[state_index(1, 4)] == pytest.approx(g[1] / 2)  # 5 - 1
    assert row[state_index(2, 2)] == pytest.approx(g[2] / 2)  # 4 - 2
    assert row[state_index(2, 3)] == pytest.approx(g[2] / 2)  # 5 - 2


def test_adding_to_more_than_three_stays_there(paper: ClothesModel) -> None:
    a = paper.action_index("move L->R highest deep/config-4")
    row = paper.pomdp.transition[a, state_index(2, 4)]
    g = paper.grasp[a][2]
    assert row[state_index(0, 4)] == pytest.approx(g[2])
    assert row[state_index(1, 4)] == pytest.approx(g[1])
    assert row[state_index(2, 4)] == pytest.approx(g[0])


def test_rewards(paper: ClothesModel) -> None:
    r = paper.pomdp.reward
    rem_r, rem_l = paper.action_index("remove R"), paper.action_index("remove L")
    g = paper.grasp[rem_r]
    # the last garment on the table: +5 if taken, -1 if the grasp fails
    assert r[rem_r, state_index(0, 1)] == pytest.approx(5 * g[1, 1] - g[1, 0])
    # one of two garments (the other on the left): +1
    assert r[rem_r, state_index(1, 1)] == pytest.approx(g[1, 1] - g[1, 0])
    # two on the right: taking both is -100
    assert r[rem_r, state_index(0, 2)] == pytest.approx(-g[2, 0] + g[2, 1] - 100 * g[2, 2])
    # removing from an empty area takes nothing: -1
    assert r[rem_l, state_index(0, 3)] == -1.0
    moves = [i for i, a in enumerate(paper.actions) if a.kind == "move"]
    assert np.all(r[moves, 1:] == -1.0)
    assert np.all(r[:, 0] == 0.0)


def test_observation_is_product_of_areas(paper: ClothesModel) -> None:
    o = paper.pomdp.observation[5, state_index(3, 1)]
    left, right = paper.observe["left"][3], paper.observe["right"][1]
    for i in range(5):
        for j in range(5):
            assert o[observation_index(i, j)] == pytest.approx(left[i] * right[j])


def test_export_import_keeps_digest_and_names(paper: ClothesModel) -> None:
    again = parse_pomdp(format_pomdp(paper.pomdp))
    assert again.digest() == paper.pomdp.digest()
    assert again.actions == paper.pomdp.actions


def test_sampling_exact_counts(paper: ClothesModel) -> None:
    rng = np.random.default_rng(3)
    a = paper.action_index("move R->L highest deep/config-4")
    taken = [paper.sample_taken(a, 5, rng) for _ in range(400)]
    assert set(taken) <= {0, 1, 2, 3, 4}
    assert np.mean(np.array(taken) == 4) == pytest.approx(paper.grasp[a][4, 4], abs=0.05)
    assert all(paper.sample_taken(a, 1, rng) <= 1 for _ in range(50))
    seen = [paper.sample_seen("left", 0, rng) for _ in range(20)]
    assert seen == [0] * 20  # Table II: nothing present is always seen as nothing


def test_initial_belief_table_form(tmp_path: Path) -> None:
    text = PAPER.read_text().replace(
        "initial_belief:\n  left: [1.0, 0.0, 0.0, 0.0, 0.0]\n"
        "  right: [0.0, 0.25, 0.25, 0.25, 0.25]",
        "initial_belief:\n  table: [[0, 0, 0, 0, 0], [0, 0, 0, 0, 0], [0, 0, 0, 1, 0],"
        " [0, 0, 0, 0, 0], [0, 0, 0, 0, 0]]",
    )
    path = tmp_path / "start.yaml"
    path.write_text(text)
    model = build_clothes_model(read_statistics(path)).pomdp
    assert model.initial_belief[state_index(2, 3)] == 1.0


# -- count cap 8 (the synthetic file of conftest.py): 10 buckets, 100 states ----------


def test_cap_eight_shape_names_start_and_checks(k8: ClothesModel) -> None:
    m, b = k8.pomdp, k8.buckets
    assert b.cap == 8 and (m.n_states, m.n_actions, m.n_observations) == (100, 22, 100)
    assert m.states[b.index(2, 9)] == "L2-Rgt8" and m.states[b.index(9, 9)] == "Lgt8-Rgt8"
    assert m.observations[b.index(9, 0)] == "seen-Lgt8-R0"
    assert k8.grasp[0].shape == (10, 10) and k8.observe["left"].shape == (10, 10)
    np.testing.assert_array_equal(m.terminal, np.arange(100) == 0)
    np.testing.assert_array_equal(terminal_states(m), m.terminal)
    expected = np.zeros(100)
    expected[[b.index(0, n) for n in range(1, 10)]] = 1 / 9
    np.testing.assert_allclose(m.initial_belief, expected)


def test_cap_eight_moves_take_from_and_add_to_the_catch_all(k8: ClothesModel) -> None:
    b = k8.buckets
    a = k8.action_index("move R->L highest deep/config-4")
    # >8 on the right is 9 or 10 garments, 1/2 each (synthetic more_than_cap)
    row, g = k8.pomdp.transition[a, b.index(0, 9)], k8.grasp[a][9]
    assert row[b.index(0, 9)] == pytest.approx(g[0])
    assert row[b.index(1, 8)] == pytest.approx(g[1] / 2)  # 9 - 1
    assert row[b.index(1, 9)] == pytest.approx(g[1] / 2)  # 10 - 1
    assert row[b.index(9, 0)] == pytest.approx(g[9] / 2)  # 9 - 9: the column >8 is 9 taken
    assert row[b.index(9, 1)] == pytest.approx(g[9] / 2)  # 10 - 9
    # adding to >8 keeps it there
    back = k8.action_index("move L->R highest deep/config-4")
    row, g = k8.pomdp.transition[back, b.index(3, 9)], k8.grasp[back][3]
    for k in range(4):
        assert row[b.index(3 - k, 9)] == pytest.approx(g[k])


def test_cap_eight_observation_is_product_of_areas(k8: ClothesModel) -> None:
    b = k8.buckets
    o = k8.pomdp.observation[3, b.index(8, 9)]
    left, right = k8.observe["left"][8], k8.observe["right"][9]
    np.testing.assert_allclose(o.reshape(10, 10), np.outer(left, right))


def test_cap_eight_samples_exact_counts_above_the_cap(k8: ClothesModel) -> None:
    rng = np.random.default_rng(4)
    a = k8.action_index("move R->L wrinkle deep/config-4")
    taken = [k8.sample_taken(a, 12, rng) for _ in range(300)]
    assert set(taken) <= set(range(10)) and max(taken) >= 3
    assert {k8.sample_seen("right", 12, rng) for _ in range(100)} <= {8, 9}


def test_outcome_table_is_the_joint_behind_transition_and_reward(paper: ClothesModel) -> None:
    table = outcome_table(paper)
    pomdp = paper.pomdp
    assert table.shape == (22, 25, 25, len(OUTCOMES))
    assert np.all(table[:, EMPTY] == 0.0)  # terminal: nothing is drawn from it
    live = np.arange(25) != EMPTY
    np.testing.assert_array_equal(table.sum(axis=3)[:, live], pomdp.transition[:, live])
    expected = (table * np.array(outcome_rewards(paper.rewards))).sum(axis=(2, 3))
    np.testing.assert_allclose(expected[:, live], pomdp.reward[:, live], rtol=0, atol=1e-12)


def test_outcome_table_tells_what_a_grasp_did(paper: ClothesModel) -> None:
    table = outcome_table(paper)
    rem_r = paper.action_index("remove R")
    g = paper.grasp[rem_r]
    moves = [i for i, a in enumerate(paper.actions) if a.kind == "move"]
    assert np.all(table[moves][..., OTHERWISE + 1 :] == 0.0)  # a move is always "otherwise"
    # one garment on the right, one on the left: taking it is one, not the last
    s = state_index(1, 1)
    assert table[rem_r, s, state_index(1, 0), REMOVE_ONE] == pytest.approx(g[1, 1])
    assert table[rem_r, s, :, REMOVE_LAST].sum() == 0.0
    # the last garment: its taking empties the table
    assert table[rem_r, state_index(0, 1), EMPTY, REMOVE_LAST] == pytest.approx(g[1, 1])
    # two on the right: both taken is "several", landing on the empty table
    assert table[rem_r, state_index(0, 2), EMPTY, REMOVE_SEVERAL] == pytest.approx(g[2, 2])
    # >3 on the right (4 or 5): taking 2 of 4 leaves 2, of 5 leaves 3
    several = table[rem_r, state_index(0, 4), :, REMOVE_SEVERAL]
    assert several[state_index(0, 3)] == pytest.approx(0.5 * g[4, 2])
    assert several[state_index(0, 2)] == pytest.approx(0.5 * g[4, 2] + 0.5 * g[4, 3])
