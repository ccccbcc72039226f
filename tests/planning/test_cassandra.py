"""The .pomdp reader and writer, on hand-written files covering the format."""

from __future__ import annotations

import gzip
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from planning.cassandra import format_pomdp, parse_pomdp, read_pomdp, write_pomdp
from planning.clothes import ClothesModel
from planning.errors import PlanningInputError
from planning.loading import load_model
from planning.model import POMDP

# Names, a named start state, single values, rows, wildcards, cost.
NAMED = """\
# a two-room robot, costs
discount: 0.9
values: cost
states: hall kitchen dock
actions: stay go
observations: dark bright

start: kitchen

T: stay identity
T: go : hall
0.2 0.8 0.0
T: go : kitchen : dock 1.0
T: go : dock : * 0.0   # clear the row first ...
T: go : dock : dock 1.0  # ... then set one cell

O: * uniform
O: go : kitchen : bright 0.7
O: go : kitchen : dark 0.3

R: * : * : * : * 1.0
R: go : hall : * : * 2.5
R: stay : dock : * : * 0.0
R: go : dock : * : * 0.0
"""

# Counts, a start vector, whole matrices, observation-dependent rewards.
COUNTED = """\
discount: 0.5
values: reward
states: 2
actions: 2
observations: 3
start:
0.25 0.75
T: 0
0.9 0.1
0.4 0.6
T: 1 uniform
O: *
0.5 0.25 0.25
0.0 0.5 0.5
R: 0 : 0 : * : 0 10.0
R: 0 : 1 : 1
1.0 2.0 3.0
R: 1 : 1
-1.0 -2.0 -3.0
-4.0 -5.0 -6.0
"""


def test_named_file_reads_names_wildcards_rows_and_cost() -> None:
    model = parse_pomdp(NAMED, "named.pomdp")
    assert model.states == ("hall", "kitchen", "dock")
    assert model.actions == ("stay", "go")
    np.testing.assert_array_equal(model.initial_belief, [0.0, 1.0, 0.0])
    np.testing.assert_array_equal(model.transition[0], np.eye(3))
    np.testing.assert_array_equal(model.transition[1], [[0.2, 0.8, 0], [0, 0, 1], [0, 0, 1]])
    np.testing.assert_array_equal(model.observation[0], np.full((3, 2), 0.5))
    np.testing.assert_array_equal(model.observation[1, 1], [0.3, 0.7])
    # cost: rewards are negated
    np.testing.assert_array_equal(model.reward, [[-1.0, -1.0, 0.0], [-2.5, -1.0, 0.0]])
    # dock is absorbing with zero reward under every action → terminal
    np.testing.assert_array_equal(model.terminal, [False, False, True])
    assert model.discount == 0.9


def test_counted_file_reads_matrices_and_expected_reward() -> None:
    model = parse_pomdp(COUNTED, "counted.pomdp")
    assert model.states == ("0", "1")
    np.testing.assert_array_equal(model.initial_belief, [0.25, 0.75])
    np.testing.assert_array_equal(model.transition[1], np.full((2, 2), 0.5))
    o = np.array([[0.5, 0.25, 0.25], [0.0, 0.5, 0.5]])
    t0 = np.array([[0.9, 0.1], [0.4, 0.6]])
    # R(0, 0, s2, o=0) = 10: expected = sum_s2 T(0,0,s2) O(s2, 0) 10
    assert model.reward[0, 0] == pytest.approx(10 * (0.9 * 0.5 + 0.1 * 0.0))
    # R(0, 1, 1, o) = [1, 2, 3], zero for s2 = 0
    assert model.reward[0, 1] == pytest.approx(t0[1, 1] * (o[1] @ [1.0, 2.0, 3.0]))
    r11 = np.array([[-1.0, -2.0, -3.0], [-4.0, -5.0, -6.0]])
    assert model.reward[1, 1] == pytest.approx(0.5 * (o * r11).sum())
    assert model.reward[1, 0] == 0.0


@pytest.mark.parametrize(
    ("start", "expected"),
    [
        ("start: uniform", [0.25] * 4),
        ("start: 2", [0, 0, 1, 0]),
        ("start: c", [0, 0, 1, 0]),
        ("start include: a 3", [0.5, 0, 0, 0.5]),
        ("start exclude: b", [1 / 3, 0, 1 / 3, 1 / 3]),
        ("start:\n0.1 0.2 0.3 0.4", [0.1, 0.2, 0.3, 0.4]),
        ("", [0.25] * 4),
    ],
)
def test_start_forms(start: str, expected: list[float]) -> None:
    text = (
        f"discount: 0.95\nvalues: reward\nstates: a b c d\nactions: 1\nobservations: 1\n"
        f"{start}\nT: * identity\nO: * uniform\nR: * : * : * : * -1.0\n"
    )
    np.testing.assert_allclose(parse_pomdp(text).initial_belief, expected)


def test_preamble_in_any_order_and_colons_without_spaces() -> None:
    text = (
        "observations: 2\nstates: 2\nvalues: reward\nactions: 1\ndiscount: 0.95\n"
        "T:0:0:1 1.0\nT:0:1:0 1.0\nO:0 uniform\nR:0:*:*:* 3\n"
    )
    model = parse_pomdp(text)
    np.testing.assert_array_equal(model.transition[0], [[0, 1], [1, 0]])
    np.testing.assert_array_equal(model.reward, [[3.0, 3.0]])


HEAD = "discount: 0.95\nstates: 2\nactions: 1\nobservations: 1\n"


@pytest.mark.parametrize(
    ("text", "line", "fragment"),
    [
        (HEAD + "T: 0\n1.0 0.0\n0.0", 6, "4"),
        (HEAD + "T: 0 : 5 : 0 1.0", 5, "below 2"),
        (
            "discount: 0.95\nstates: a b\nactions: 1\nobservations: 1\nT: 0 : zz uniform",
            5,
            "states",
        ),
        (HEAD + "Q: 0", 5, "T:"),
        (
            "discount: 1.5\nstates: 2\nactions: 1\nobservations: 1\nT: 0 identity\nO: 0 uniform",
            1,
            "(0, 1)",
        ),
        (
            HEAD + "start: 0.5",
            5,
            "2 probabilities",
        ),
        ("discount: 0.95\nstates: 2\nactions: 1\nT: 0 identity", 4, "observations"),
        ("discount: 0.95\nvalues: money\nstates: 2", 2, "'reward' or 'cost'"),
        ("discount: 0.95\nstates: a uniform\nactions: 1", 2, "keyword"),
    ],
)
def test_invalid_files_name_line_and_expectation(text: str, line: int, fragment: str) -> None:
    with pytest.raises(PlanningInputError) as raised:
        parse_pomdp(text, "bad.pomdp")
    message = str(raised.value)
    assert message.startswith(f"bad.pomdp: line {line}:"), message
    assert "expected" in message and fragment in message


def test_rows_that_do_not_sum_to_one_are_rejected() -> None:
    text = HEAD + "T: 0 : 0 : 0 0.5\nO: 0 uniform\n"
    with pytest.raises(PlanningInputError, match=r"bad.pomdp: transition\[0, 0, :\]"):
        parse_pomdp(text, "bad.pomdp")


def _assert_same(a: POMDP, b: POMDP) -> None:
    assert (a.states, a.actions, a.observations) == (b.states, b.actions, b.observations)
    for name in ("transition", "observation", "reward", "initial_belief", "terminal"):
        assert np.array_equal(getattr(a, name), getattr(b, name)), name
    assert a.discount == b.discount
    assert a.digest() == b.digest()


@pytest.mark.parametrize("text", [NAMED, COUNTED])
def test_export_then_import_is_bit_exact(text: str) -> None:
    model = parse_pomdp(text)
    _assert_same(model, parse_pomdp(format_pomdp(model)))


def test_round_trip_of_awkward_numbers_and_names(tmp_path: Path) -> None:
    rng = np.random.default_rng(7)
    s, a, o = 4, 3, 2
    t = rng.dirichlet(np.ones(s), size=(a, s))
    obs = rng.dirichlet(np.ones(o), size=(a, s))
    t[0, 0] = [1e-300, 1.0 - 1e-300, 0.0, 0.0]
    reward = rng.normal(size=(a, s)) * 1e7
    reward[1, 2] = -0.0
    model = POMDP(
        states=("L0-R>3", "start", "x y", "9lives"),
        actions=("move R->L wrinkle shallow/config-3", "T", "remove L"),
        observations=("seen 0", "seen 1"),
        transition=t,
        observation=obs,
        reward=reward,
        discount=0.123456789012345,
        initial_belief=np.array([0.1, 0.2, 0.3, 0.4]),
    )
    path = tmp_path / "m.pomdp"
    write_pomdp(model, path)
    _assert_same(model, read_pomdp(path))
    assert list(tmp_path.iterdir()) == [path]  # no temp file left behind


def test_benchmark_files_round_trip() -> None:
    bundled = Path(__file__).resolve().parents[2] / "models" / "benchmarks"
    files = sorted(bundled.glob("*.pomdp"))
    assert [f.name for f in files] == ["Hallway.pomdp", "Tiger.pomdp"]
    for path in files:
        model = read_pomdp(path)
        _assert_same(model, parse_pomdp(format_pomdp(model)))


def test_missing_file_is_an_input_error(tmp_path: Path) -> None:
    with pytest.raises(PlanningInputError, match=r"nope\.pomdp"):
        read_pomdp(tmp_path / "nope.pomdp")


def test_layout_freedom_crlf_tabs_exponents_and_comments_inside_matrices() -> None:
    text = (
        "# header\r\ndiscount:\t9.5e-1\r\nvalues: reward\r\n"
        "states: s.one s.two\r\nactions: a\r\nobservations: x y\r\n"
        "start exclude: s.two # all on s.one\r\n"
        "T: a\r\n  1.0 0.0   # row s.one\r\n  0.5e0\t5E-1 # row s.two\r\n"
        "O: a : * : * 0.0\r\nO: a : * : y 1.\r\n"
        "R: a : s.two : * : * +4\r\n"
    )
    model = parse_pomdp(text)
    assert model.discount == 0.95
    assert model.states == ("s.one", "s.two")
    np.testing.assert_array_equal(model.initial_belief, [1.0, 0.0])
    np.testing.assert_array_equal(model.transition[0], [[1.0, 0.0], [0.5, 0.5]])
    np.testing.assert_array_equal(model.observation[0], [[0.0, 1.0], [0.0, 1.0]])
    np.testing.assert_array_equal(model.reward, [[0.0, 4.0]])
    np.testing.assert_array_equal(model.terminal, [True, False])


def test_later_entries_overwrite_earlier_ones() -> None:
    text = (
        "discount: 0.9\nstates: 3\nactions: 2\nobservations: 1\n"
        "T: * uniform\nT: 1 : 2 identity_is_not_a_row\n"
    )
    with pytest.raises(PlanningInputError, match="line 6"):
        parse_pomdp(text)
    text = (
        "discount: 0.9\nstates: 3\nactions: 2\nobservations: 1\n"
        "T: * uniform\nT: 1 : 2\n0.0 0.0 1.0\nO: * uniform\n"
        "R: * : * : * : * 1.0\nR: 1 : * : 2 : * 7.0\nR: 1 : 0 : * : * -2.0\n"
    )
    model = parse_pomdp(text)
    np.testing.assert_array_equal(model.transition[0], np.full((3, 3), 1 / 3))
    np.testing.assert_array_equal(model.transition[1, 2], [0.0, 0.0, 1.0])
    # R(1, s, 2, .) = 7, else 1, except R(1, 0, ., .) = -2 set last
    assert model.reward[1, 0] == -2.0
    assert model.reward[1, 1] == pytest.approx(1 / 3 * 7 + 2 / 3 * 1)
    assert model.reward[1, 2] == 7.0
    assert list(model.reward[0]) == [1.0, 1.0, 1.0]


@settings(max_examples=40, deadline=None)
@given(
    seed=st.integers(0, 2**32 - 1),
    names=st.lists(st.text(min_size=0, max_size=6), min_size=2, max_size=5, unique=True),
    scale=st.sampled_from([1e-300, 1e-9, 1.0, 3.3e5, 1e300]),
)
def test_round_trip_property(seed: int, names: list[str], scale: float) -> None:
    rng = np.random.default_rng(seed)
    n = len(names)
    t = rng.dirichlet(np.full(n, 0.3), size=(2, n))
    o = rng.dirichlet(np.full(3, 0.3), size=(2, n))
    model = POMDP(
        states=tuple(names),
        actions=tuple(dict.fromkeys([names[0], "b", "c"]))[:2],  # distinct names
        observations=tuple(dict.fromkeys([names[-1], "o1", "o2", "o3"]))[:3],
        transition=t,
        observation=o,
        reward=rng.normal(size=(2, n)) * scale,
        discount=float(rng.uniform(0.01, 0.99)),
        initial_belief=rng.dirichlet(np.ones(n)),
    )
    again = parse_pomdp(format_pomdp(model))
    _assert_same(model, again)


# -- clothes models: any count cap; the bundled models unchanged by it -------------------

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.parametrize(
    ("source", "expected_export"),
    [
        ("models/paper.yaml", "paper.pomdp.gz"),
        # the twin model as it was then (models/twin.yaml is re-calibrated since)
        ("tests/planning/data/twin-before-k.yaml", "twin-before-k.pomdp.gz"),
    ],
)
def test_bundled_models_export_byte_for_byte_as_before_the_count_cap(
    source: str, expected_export: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    # tests/planning/data/*.pomdp.gz: written from ``source``, run from the repository
    # root, by the code before K was a parameter (commit 38f8881)
    monkeypatch.chdir(ROOT)  # the export's provenance comment names the file as given
    out = tmp_path / "model.pomdp"
    write_pomdp(load_model(source), out)
    expected = gzip.decompress((ROOT / "tests/planning/data" / expected_export).read_bytes())
    assert out.read_bytes() == expected


def test_cap_eight_model_round_trips_bit_exact(k8: ClothesModel, tmp_path: Path) -> None:
    path = tmp_path / "k8.pomdp"
    write_pomdp(k8.pomdp, path)
    again = read_pomdp(path)
    _assert_same(k8.pomdp, again)
    assert again.digest() == k8.pomdp.digest()
    assert again.states[-1] == "Lgt8-Rgt8" and again.n_observations == 100
