"""The step ledger's bookkeeping (no physics)."""

from __future__ import annotations

import pytest

from twin.step_ledger import IDLE, StepLedger


def test_steps_are_booked_to_the_phase_named_last() -> None:
    ledger = StepLedger()
    ledger.book(0.002, garments=3, at_rest=3)
    ledger.phase = "carry"
    ledger.book(0.004, garments=3, at_rest=1)
    ledger.book(0.006, garments=3, at_rest=0)
    assert ledger.steps == {IDLE: 1, "carry": 2}
    assert ledger.wall_s["carry"] == pytest.approx(0.010)
    assert ledger.garment_steps == 9 and ledger.garment_steps_at_rest == 4
    assert ledger.at_rest_percent() == pytest.approx(100 * 4 / 9)


def test_no_garment_stepped_is_no_garment_at_rest() -> None:
    assert StepLedger().at_rest_percent() == 0.0
