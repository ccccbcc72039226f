"""The grip rule's physics: a pinch holds every layer its fingertips reach (hard world)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from twin._pybullet import pb
from twin.config import Occlusion, make_config
from twin.errors import TwinInputError
from twin.grasp_physics import CLEAN, LAUNDRY, GraspPhysics, grasp_physics_from_mapping
from twin.scene import Twin


def _pinch_over_the_hidden_garment(grasps: GraspPhysics) -> tuple[int, ...]:
    """Build a 2-garment total-occlusion pile (garment 0 lies wholly under garment 1),
    close the remove grasp over the hidden garment's centre, return the garments held."""
    config = dataclasses.replace(make_config(2, 1, Occlusion.TOTAL), grasps=grasps)
    with Twin(config) as twin:
        twin.make_pile()
        lower, upper = twin.node_positions()
        centre = lower.mean(axis=0)
        near = upper[np.linalg.norm(upper[:, :2] - centre[:2], axis=1) < 0.03]
        top_z = float(near[:, 2].max())
        # the layers lie about two collision margins (12 mm) apart
        assert 0.008 < top_z - float(lower[:, 2].mean()) < 0.02
        assert twin.run(twin.remove_grasp([float(centre[0]), float(centre[1]), top_z]))
        return twin.held


def test_a_pinch_reaching_the_lower_garment_holds_both() -> None:
    assert _pinch_over_the_hidden_garment(dataclasses.replace(LAUNDRY, remove_below_m=0.02)) == (
        0,
        1,
    )


def test_a_pinch_stopping_in_the_upper_garment_holds_it_alone() -> None:
    assert _pinch_over_the_hidden_garment(dataclasses.replace(LAUNDRY, remove_below_m=0.004)) == (
        1,
    )


def test_the_clean_world_singulates_even_when_the_fingertips_reach_both() -> None:
    assert _pinch_over_the_hidden_garment(dataclasses.replace(CLEAN, remove_below_m=0.02)) == (1,)


def test_grasp_physics_from_a_scenario_mapping_names_a_bad_field() -> None:
    physics = grasp_physics_from_mapping({"shallow_below_m": 0.015}, "s.yaml")
    assert physics.shallow_below_m == 0.015
    assert physics.remove_below_m == LAUNDRY.remove_below_m
    with pytest.raises(TwinInputError, match=r"s.yaml: grasps.depth: expected one of"):
        grasp_physics_from_mapping({"depth": 1}, "s.yaml")
    with pytest.raises(TwinInputError, match=r"s.yaml: grasps.remove_below_m: expected a number"):
        grasp_physics_from_mapping({"remove_below_m": 0.5}, "s.yaml")


def test_cloth_friction_keeps_cloth_on_rigid_bodies_as_it_was() -> None:
    """The solver multiplies the two coefficients: the rigid bodies' are scaled against
    the cloth's, so cloth on the table and on the hand stays at 0.6 x 0.5 = 0.30."""
    assert LAUNDRY.cloth_friction < CLEAN.cloth_friction == 0.6
    for grasps in (CLEAN, LAUNDRY):
        config = dataclasses.replace(make_config(1, 1, Occlusion.PARTIAL), grasps=grasps)
        with Twin(config) as twin:
            for body in (twin.table, twin.arm.hand):
                rigid = pb.getDynamicsInfo(body, -1, physicsClientId=twin.client)[1]
                assert rigid * grasps.cloth_friction == pytest.approx(0.30)
    with pytest.raises(TwinInputError, match=r"s.yaml: grasps.cloth_friction: expected a number"):
        grasp_physics_from_mapping({"cloth_friction": 0.05}, "s.yaml")


def test_the_transit_ramp_is_a_grasps_field_read_from_a_scenario() -> None:
    assert (LAUNDRY.transit_accel_m_s2, CLEAN.transit_accel_m_s2) == (1.5, 4.0)
    assert (
        grasp_physics_from_mapping({"transit_accel_m_s2": 3.0}, "s.yaml").transit_accel_m_s2 == 3.0
    )
    for bad in (0.1, "fast", True):
        with pytest.raises(TwinInputError, match=r"s.yaml: grasps.transit_accel_m_s2: expected a"):
            grasp_physics_from_mapping({"transit_accel_m_s2": bad}, "s.yaml")
