import pytest

from behaviors.errors import ExecutiveInputError
from behaviors.lab.grasp_overrides import parse_grasp_overrides
from twin.errors import TwinInputError


def test_overrides_read_numbers_and_switches() -> None:
    assert parse_grasp_overrides("remove_below_m=0.02,shallow_sweeps_table=true", "x") == {
        "remove_below_m": 0.02,
        "shallow_sweeps_table": True,
    }
    assert parse_grasp_overrides(None, "x") == {}


def test_bad_overrides_are_named() -> None:
    with pytest.raises(ExecutiveInputError, match="--grasps: remove_below_m: expected a number"):
        parse_grasp_overrides("remove_below_m=deep", "bench fidelity: --grasps")
    with pytest.raises(TwinInputError, match=r"grasps\.finger_length_m: expected one of"):
        parse_grasp_overrides("finger_length_m=0.1", "calibrate: --grasps")
    with pytest.raises(TwinInputError, match=r"remove_below_m: expected a number in 0\.0\.\.0\.05"):
        parse_grasp_overrides("remove_below_m=0.5", "calibrate: --grasps")
