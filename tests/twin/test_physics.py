"""The twin's physics, kept few and small: grasps, untouched cloth, faults, determinism."""

from __future__ import annotations

import dataclasses
import multiprocessing

import numpy as np
import pytest

from twin import layout, pile
from twin._pybullet import pb
from twin.config import Occlusion, make_config
from twin.errors import HandStuckFault, PileFault, ThroughTableFault
from twin.grasp_physics import CLEAN
from twin.motions import GraspDepth, Status, Target
from twin.scene import Twin

pytestmark = pytest.mark.physics


def _top_point(twin: Twin) -> np.ndarray:
    nodes = np.concatenate(twin.node_positions())
    return nodes[int(np.argmax(nodes[:, 2]))]


def _carried(seed: int, depth: GraspDepth) -> int:
    with Twin(make_config(3, seed)) as twin:
        twin.make_pile()
        assert twin.run(twin.grasp(_top_point(twin), depth, "tripod-wide"))
        assert twin.run(twin.lift())
        return len(twin.ground_truth().carried)


@pytest.mark.slow
def test_deep_grasp_carries_more_than_shallow_on_average() -> None:
    seeds = (1, 2, 3)
    deep = [_carried(s, GraspDepth.DEEP) for s in seeds]
    shallow = [_carried(s, GraspDepth.SHALLOW) for s in seeds]
    assert np.mean(deep) > np.mean(shallow), (deep, shallow)


def test_total_occlusion_pile_hides_a_garment_from_the_camera() -> None:
    with Twin(make_config(3, 2, Occlusion.TOTAL)) as twin:
        report = twin.make_pile()
        seg = twin.capture_rgbd().segmentation
        assert seg is not None
        unseen = [g.index for g in twin.garments if not np.any(seg == g.body)]
        assert unseen and report.hidden >= 0
        assert twin.ground_truth().right == (0, 1, 2)


def test_pile_fault_names_why_each_draw_was_rejected(monkeypatch: pytest.MonkeyPatch) -> None:
    # a settle budget no falling garment can meet: every draw is rejected as not at rest
    monkeypatch.setattr(pile, "SETTLE_BUDGET_STEPS", 5)
    monkeypatch.setattr(pile, "MAX_ATTEMPTS", 2)
    monkeypatch.setattr(pile, "FALLBACK_ATTEMPTS", 1)
    with Twin(make_config(1, 4)) as twin, pytest.raises(PileFault) as fault:
        twin.make_pile()
    expected = (
        "no draw accepted in 3 (1: not at rest within 5 steps; 2: not at rest within 5 steps; "
        "3: not at rest within 5 steps (centres below 10 mm/s))"
    )
    assert expected in str(fault.value)


def test_untouched_garment_stays_where_it_was() -> None:
    with Twin(make_config(1, 4)) as twin:
        twin.make_pile()
        before = twin.node_positions()[0]
        empty = layout.area_centre(layout.LEFT_AREA)
        assert twin.run(twin.grasp(empty, GraspDepth.DEEP, "tripod-wide"))
        assert not twin.holds_cloth()
        steps = twin.steps
        # an empty hand's lift and leave move nothing, so no time passes in them
        assert twin.run(twin.lift())
        assert twin.run(twin.leave(Target.RIGHT))
        assert twin.steps == steps
        assert twin.arm is not None
        assert np.linalg.norm(twin.arm.flange() - layout.HOME_FLANGE) < 0.008
        assert twin.ground_truth().carried == ()
        after = twin.node_positions()[0]
        # resting cloth creeps: a fold may relax by a centimetre in the deformable world
        assert np.linalg.norm(after - before, axis=1).max() < 0.02
        assert np.linalg.norm(after.mean(axis=0) - before.mean(axis=0)) < 0.003


def test_remove_grasp_puts_a_lone_garment_in_the_basket() -> None:
    with Twin(make_config(1, 3)) as twin:
        twin.make_pile()
        nodes = twin.node_positions()[0]
        highest = nodes[int(np.argmax(nodes[:, 2]))]  # where the executive grasps
        built = dict(twin.ledger.steps)
        steps = twin.steps
        for motion in (twin.remove_grasp(highest), twin.lift(), twin.leave(Target.BASKET)):
            assert twin.run(motion), motion.status
        assert twin.run(twin.settle())
        truth = twin.ground_truth()
        assert truth.basket == (0,) and truth.right == () and truth.carried == (0,)
        assert twin.garments[0].retired is None  # retire_in_basket is off by default
        # every step of the action is booked to one of its phases (twin/step_ledger.py)
        booked = {k: n - built.get(k, 0) for k, n in twin.ledger.steps.items()}
        booked = {k: n for k, n in booked.items() if n}
        assert sum(booked.values()) == twin.steps - steps
        assert set(booked) == {
            "approach", "close", "peel", "lift", "hold after lift", "carry",
            "hold over basket", "descend", "land", "hold before release", "settle",
        }  # fmt: skip
        assert built.get("pile settle", 0) > 0 and twin.ledger.phase == "idle"
        assert 0.0 < twin.ledger.at_rest_percent() < 100.0


def _carry_steps(transit_accel_m_s2: float) -> int:
    config = make_config(1, 3)
    grasps = dataclasses.replace(config.grasps, transit_accel_m_s2=transit_accel_m_s2)
    with Twin(dataclasses.replace(config, grasps=grasps)) as twin:
        twin.make_pile()
        nodes = twin.node_positions()[0]
        for motion in (
            twin.remove_grasp(nodes[int(np.argmax(nodes[:, 2]))]), twin.lift(),
            twin.leave(Target.LEFT),
        ):  # fmt: skip
            assert twin.run(motion), motion.status
        assert twin.ground_truth().carried == (0,)
        return twin.ledger.steps["carry"]


def test_a_gentler_transit_ramp_makes_the_loaded_carry_longer() -> None:
    default, gentle = _carry_steps(CLEAN.transit_accel_m_s2), _carry_steps(1.0)
    # 0.42 m across: at 4 m/s² the ramps take ~0.65 s, at 1 m/s² ~1.3 s (240 steps per s)
    assert 100 < default < gentle < 2 * default + 40


def _remove_grasp_and_lift(twin: Twin) -> None:
    """The remove grasp at the pile's top point, then the lift, each run to success."""
    for motion in (twin.remove_grasp(_top_point(twin)), twin.lift()):
        assert twin.run(motion), motion.status


def test_a_garment_leaves_the_simulation_once_it_lies_wholly_in_the_basket() -> None:
    config = dataclasses.replace(make_config(2, 3), retire_in_basket=True)
    with Twin(config) as twin:
        twin.make_pile()
        bodies = pb.getNumBodies(physicsClientId=twin.client)
        _remove_grasp_and_lift(twin)
        leave = twin.leave(Target.BASKET)
        assert twin.run(leave), leave.status
        before = twin.steps
        assert twin.run(twin.settle())
        # the settle waits for the table's cloth only, not for the garment creeping in
        # the basket (which took 330-720 steps to come to rest in the laundry world)
        assert twin.steps - before < pile.REST_STEPS + 80
        truth = twin.ground_truth()
        retired = [g.index for g in twin.garments if g.retired is not None]
        assert retired and set(retired) <= set(truth.basket)  # wholly inside, so in it
        assert pb.getNumBodies(physicsClientId=twin.client) == bodies - len(retired)
        assert [g.index for g in twin.simulated()] == [i for i in (0, 1) if i not in retired]
        kept = twin.garments[retired[0]].nodes().copy()
        for _ in range(20):  # the rest steps on; the retired garment stays where it lay
            twin.step()
        assert np.array_equal(twin.garments[retired[0]].nodes(), kept)
        assert twin.ground_truth().basket == truth.basket


def test_unreachable_target_fails_with_a_reason_without_moving() -> None:
    with Twin(make_config(1, 5)) as twin:
        motion = twin.grasp([2.0, 0.0, 0.0], GraspDepth.DEEP, "pinch")
        status = motion.step()
        assert status.state is Status.FAILURE and "unreachable" in status.reason
        assert twin.steps == 0


def test_watchdog_names_the_fault_step_and_body() -> None:
    with Twin(make_config(1, 6)) as twin:
        twin.make_pile()
        body = twin.garments[0].body
        pb.resetBasePositionAndOrientation(
            body, [0.5, -0.2, -0.15], [0, 0, 0, 1], physicsClientId=twin.client
        )
        with pytest.raises(ThroughTableFault) as fault:
            twin.step()
        assert fault.value.body == body and fault.value.step == twin.steps
    with Twin(make_config(1, 6)) as twin:  # no garments dropped: only the hand can fault
        motion = twin.grasp(layout.area_centre(layout.LEFT_AREA), GraspDepth.DEEP, "pinch")
        motion.budget = 5
        with pytest.raises(HandStuckFault, match="grasp"):
            twin.run(motion)


def _after_grasp_lift_leave(seed: int) -> list[np.ndarray]:
    with Twin(make_config(3, seed)) as twin:
        twin.make_pile()
        point = _top_point(twin)
        assert twin.run(twin.grasp(point, GraspDepth.DEEP, "tripod-narrow"))
        assert twin.run(twin.lift())
        assert twin.run(twin.leave(Target.LEFT))
        return twin.node_positions()


@pytest.mark.slow
def test_same_config_and_seed_give_the_same_nodes_bit_for_bit() -> None:
    # Each run in a fresh process: PyBullet keeps process-wide soft-body state, so a
    # second world built in the same process differs (docs/twin.md).
    with multiprocessing.get_context("spawn").Pool(2, maxtasksperchild=1) as pool:
        a, b = pool.map(_after_grasp_lift_leave, [7, 7])
    for x, y in zip(a, b, strict=True):
        assert x.tobytes() == y.tobytes()


def test_a_lone_garment_left_on_an_area_lies_wholly_inside_it() -> None:
    from twin.separation import run_trial

    result = run_trial("move_lone", 1000)
    assert result.faults == 0, result.detail
    assert result.success, result.detail  # every node inside the left area


def test_a_small_crumpled_garment_stays_where_it_was_dropped() -> None:
    # with self-collision on, this garment crept 0.59 m across the table within 5 s
    import dataclasses

    from twin.config import GarmentSpec
    from twin.separation import highest_in

    config = make_config(1, 2, Occlusion.PARTIAL)
    spec = config.garments[0]
    small = GarmentSpec(0.12, 0.10, spec.mass_kg, spec.color)
    with Twin(dataclasses.replace(config, garments=(small,))) as twin:
        twin.make_pile()
        point = highest_in(twin, "right").tolist()
        assert twin.run(twin.remove_grasp(point)) and twin.run(twin.lift())
        assert twin.run(twin.leave(Target.LEFT))
        before = twin.node_positions()[0].mean(axis=0)
        for _ in range(1200):  # 5 s
            twin.step()
        drift = np.linalg.norm((twin.node_positions()[0].mean(axis=0) - before)[:2])
    assert drift < 0.03, f"the garment moved {drift:.3f} m by itself"


def test_a_free_garment_pushed_through_a_held_one_is_put_back_on_its_side() -> None:
    from twin.arm import EE_LINK
    from twin.penetration import crossing_depth

    with Twin(make_config(2, 7)) as twin:
        twin.make_pile()
        held, free = twin.garments
        n = twin.config.nodes_per_side
        cloth = held.nodes()
        # the free garment laid 8 mm over the held one, a block of its nodes through it
        pushed = cloth + np.array([0.007, 0.007, 0.008])
        block = np.zeros((n, n), dtype=bool)
        block[5:7, 5:7] = True
        pushed[block.ravel(), 2] -= 0.020
        free.move_nodes(pushed)
        assert crossing_depth(free.nodes(), cloth, n) > 0.005
        assert twin.arm is not None
        held.anchor(np.array([0]), twin.arm.body, EE_LINK)
        assert twin.untangle_held() > 0
        # at most 1 cm per node per call: the 12 mm deep block needs two calls
        assert crossing_depth(free.nodes(), held.nodes(), n) > 0.0
        twin.untangle_held()
        assert crossing_depth(free.nodes(), held.nodes(), n) == 0.0
        assert twin.untangle_held() == 0
        np.testing.assert_array_equal(held.nodes()[0], cloth[0])
        twin.release()
        assert held.anchored == []


def test_resting_cloth_leaves_the_solve_during_a_carry_and_comes_back_where_it_lay() -> None:
    config = dataclasses.replace(make_config(3, 3), park_resting=True)
    with Twin(config) as twin:
        twin.make_pile()
        bodies = pb.getNumBodies(physicsClientId=twin.client)
        _remove_grasp_and_lift(twin)
        held = {g.index for g in twin.garments if g.anchors}
        parked: dict[int, np.ndarray] = {}
        leave = twin.leave(Target.BASKET)
        while (status := leave.step()).state is Status.RUNNING:
            for g in twin.garments:
                if g.parked is not None and g.index not in parked:
                    parked[g.index] = g.parked.copy()
                    assert pb.getNumBodies(physicsClientId=twin.client) < bodies
        assert status.state is Status.SUCCESS, status.reason
        assert parked and not held & set(parked)  # cloth the hand held stayed in the solve
        # every garment is back in the solve, each where it lay when it left
        assert pb.getNumBodies(physicsClientId=twin.client) == bodies
        assert all(g.parked is None for g in twin.garments)
        for index, kept in parked.items():
            assert np.allclose(twin.garments[index].nodes(), kept, atol=1e-9)
        assert twin.run(twin.settle())
        assert held <= set(twin.ground_truth().basket)
