"""The watchdog on hand-made node arrays (no physics): which garment a fault names,
and the speeds it reports."""

from __future__ import annotations

import numpy as np
import pytest

from twin import layout
from twin.errors import ExplodingNodesFault, ThroughTableFault
from twin.watchdog import FELL_THROUGH_M, SUNK_FOR_S, THROUGH_TABLE_M, Watchdog

DT = 1.0 / 240.0
BODIES = [11, 12, 13]


def _garments() -> list[np.ndarray]:
    """Three flat 4-node garments resting on the table, in the right area."""
    base = np.array(
        [[0.5, -0.2, 0.01], [0.55, -0.2, 0.01], [0.5, -0.15, 0.01], [0.55, -0.15, 0.01]]
    )
    return [base + np.array([0.05 * k, 0.0, 0.0]) for k in range(3)]


def test_a_garment_through_the_table_is_named_with_its_sunk_nodes() -> None:
    nodes = _garments()
    nodes[1][2:, 2] = layout.TABLE_TOP_Z - FELL_THROUGH_M - 0.01
    with pytest.raises(ThroughTableFault) as raised:
        Watchdog(DT).check(7, BODIES, nodes)
    assert raised.value.body == 12 and raised.value.step == 7
    assert "2 nodes below the table top" in str(raised.value)


def _dip(dog: Watchdog, steps: int, depth_m: float) -> None:
    """Garment 2's first node ``depth_m`` under the table top for ``steps`` steps, then back."""
    nodes = _garments()
    for step in range(steps):
        nodes[2][0, 2] = layout.TABLE_TOP_Z - depth_m
        dog.check(step, BODIES, nodes)
    nodes[2][0, 2] = 0.01
    dog.check(steps, BODIES, nodes)


def test_a_short_dip_into_the_table_is_counted_not_raised() -> None:
    dog = Watchdog(DT)
    short = int(SUNK_FOR_S / DT) - 1
    _dip(dog, short, THROUGH_TABLE_M + 0.02)
    _dip(dog, 3, THROUGH_TABLE_M + 0.01)
    assert dog.dips == 2
    assert dog.deepest_sink_m == pytest.approx(THROUGH_TABLE_M + 0.02)


def test_a_dip_that_lasts_is_a_fault_after_its_time() -> None:
    dog = Watchdog(DT)
    limit = round(SUNK_FOR_S / DT)
    with pytest.raises(ThroughTableFault, match=r"for 0\.25 s") as raised:
        _dip(dog, limit + 5, THROUGH_TABLE_M + 0.005)
    assert raised.value.step == limit  # the (limit + 1)-th sunk step
    assert raised.value.body == 13 and dog.dips == 0


def test_nodes_pressed_in_less_than_the_dip_depth_are_no_dip() -> None:
    dog = Watchdog(DT)
    _dip(dog, 500, THROUGH_TABLE_M - 0.005)
    assert dog.dips == 0 and dog.deepest_sink_m == 0.0


def test_nodes_off_the_table_may_lie_low() -> None:
    nodes = _garments()
    nodes[0][:, :2] = [1.5, 1.5]  # fallen beside the table, on the floor
    nodes[0][:, 2] = -0.5
    Watchdog(DT).check(1, BODIES, nodes)


@pytest.mark.parametrize("broken", [0, 2])
def test_a_nan_node_names_its_garment(broken: int) -> None:
    nodes = _garments()
    nodes[broken][3, 0] = np.nan
    with pytest.raises(ExplodingNodesFault, match="NaN") as raised:
        Watchdog(DT).check(3, BODIES, nodes)
    assert raised.value.body == BODIES[broken]


def test_a_node_too_fast_names_its_garment() -> None:
    dog = Watchdog(DT)
    nodes = _garments()
    dog.check(1, BODIES, nodes)
    moved = [p.copy() for p in nodes]
    moved[2][0, 2] += 0.2  # 0.2 m in one step = 48 m/s
    with pytest.raises(ExplodingNodesFault, match="moved at") as raised:
        dog.check(2, BODIES, moved)
    assert raised.value.body == 13


def test_speeds_fastest_node_95th_percentile_and_fastest_centre() -> None:
    dog = Watchdog(DT)
    nodes = _garments()
    dog.check(1, BODIES, nodes)
    assert dog.p95_speed_m_s == 0.0 and dog.centroid_speed_m_s == 0.0  # no previous step
    moved = [p.copy() for p in nodes]
    moved[0][:, 0] += 0.001  # garment 0 slides 1 mm: every node and its centre 0.24 m/s
    moved[1][0, 1] += 0.004  # one node of garment 1 moves 4 mm (0.96 m/s), its centre 1 mm
    dog.check(2, BODIES, moved)
    speeds = np.array([0.24] * 4 + [0.96] + [0.0] * 7)
    assert dog.max_speed_m_s == pytest.approx(0.96)
    assert dog.p95_speed_m_s == pytest.approx(float(np.percentile(speeds, 95)))
    assert dog.centroid_speed_m_s == pytest.approx(0.24)


def test_a_garment_added_or_removed_resets_the_speeds() -> None:
    dog = Watchdog(DT)
    nodes = _garments()
    dog.check(1, BODIES, nodes)
    shifted = [p + 0.001 for p in nodes[:2]]
    dog.check(2, BODIES[:2], shifted)
    assert dog.max_speed_m_s == 0.0 and dog.p95_speed_m_s == 0.0
    dog.check(3, BODIES[:2], [p + 0.001 for p in shifted])
    assert dog.max_speed_m_s > 0.0


def test_garments_whose_fastest_node_is_slow_count_as_at_rest() -> None:
    dog = Watchdog(DT, at_rest_speed_m_s=0.03)
    nodes = _garments()
    dog.check(1, BODIES, nodes)
    assert dog.garments_at_rest == 0  # no previous step to compare with
    moved = [n.copy() for n in nodes]
    moved[0][0, 0] += 0.02 * DT  # 0.02 m/s: at rest
    moved[2][3, 2] += 0.05 * DT  # 0.05 m/s: moving
    dog.check(2, BODIES, moved)
    assert dog.garments_at_rest == 2
