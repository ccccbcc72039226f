"""Measuring PyBullet's two soft-body worlds on this scene (docs/twin.md).

For each world (:class:`twin.config.SoftWorld`) :func:`measure_world` runs:

- **pile**: the twin's scene with a seeded 3-garment pile, stepped
  ``PILE_STEPS`` times with no watchdog; wall time → real-time factor, the
  deepest any node sank below the table top, the final 95th-percentile node
  speed (at rest if below ``pile.REST_SPEED_M_S``);
- **release**: one flat garment; four nodes anchored to a small
  maximal-coordinate sphere (the only body kind the classic world anchors
  to), the sphere moved up 0.3 m, the anchors removed with
  ``removeConstraint``, one second stepped: released if the nodes fell back
  below 0.1 m;
- **stiffness**: one garment pinned in the air at two opposite corners,
  loaded with ``springElasticStiffness`` 5 and 200 N/m; honoured if its
  centre sags differently (by more than 5 mm).
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from twin import layout, pile
from twin._pybullet import pb
from twin.config import SoftWorld, make_config
from twin.garments import load_garment
from twin.scene import Twin

PILE_STEPS = 720


@dataclass(frozen=True)
class WorldReport:
    """What one soft-body world did on this scene.

    Attributes:
        world: which world.
        pile_real_time_factor: simulated / wall time while the pile falls and settles.
        pile_max_penetration_m: deepest node below the table top over the run, metres.
        pile_final_p95_speed_m_s: 95th-percentile node speed at the end, m/s.
        pile_fell_through: a garment ended more than 0.1 m below the table top.
        release_works: removeConstraint let an anchored, lifted garment fall.
        stiffness_sag_m: centre sag of a corner-pinned garment at 5 and at 200 N/m.
    """

    world: SoftWorld
    pile_real_time_factor: float
    pile_max_penetration_m: float
    pile_final_p95_speed_m_s: float
    pile_fell_through: bool
    release_works: bool
    stiffness_sag_m: tuple[float, float]

    @property
    def stiffness_honoured(self) -> bool:
        """Did the two stiffnesses sag differently?"""
        return abs(self.stiffness_sag_m[0] - self.stiffness_sag_m[1]) > 0.005


def _reset(client: int, world: SoftWorld) -> None:
    if world is SoftWorld.DEFORMABLE:
        pb.resetSimulation(pb.RESET_USE_DEFORMABLE_WORLD, physicsClientId=client)
    else:
        pb.resetSimulation(physicsClientId=client)
    pb.setGravity(0, 0, -9.81, physicsClientId=client)
    pb.setTimeStep(1.0 / 240.0, physicsClientId=client)


def _pile(world: SoftWorld, seed: int) -> tuple[float, float, float, bool]:
    config = make_config(3, seed, world=world)
    with Twin(config) as twin:
        plan = pile.plan_pile(
            config.garments, config.occlusion, np.random.default_rng(seed), config.nodes_per_side
        )
        garments = [
            load_garment(
                twin.client,
                i,
                spec,
                config.nodes_per_side,
                config.spring_stiffness,
                pose.position,
                pose.orientation,
                pose.heights,
            )
            for i, (spec, pose) in enumerate(zip(config.garments, plan.poses, strict=True))
        ]
        deepest = 0.0
        previous = np.concatenate([g.nodes() for g in garments])
        speed = np.zeros(len(previous))
        start = time.perf_counter()
        for _ in range(PILE_STEPS):
            pb.stepSimulation(physicsClientId=twin.client)
            nodes = np.concatenate([g.nodes() for g in garments])
            deepest = max(deepest, layout.TABLE_TOP_Z - float(nodes[:, 2].min()))
            speed = np.linalg.norm(nodes - previous, axis=1) / config.time_step_s
            previous = nodes
        wall = time.perf_counter() - start
        fell = bool(float(previous[:, 2].min()) < layout.TABLE_TOP_Z - 0.1)
        return (
            PILE_STEPS * config.time_step_s / wall,
            deepest,
            float(np.percentile(speed, 95)),
            fell,
        )


def _flat_garment(client: int, z: float, stiffness: float) -> int:
    spec = make_config(1, 0).garments[0]
    return load_garment(client, 0, spec, 8, stiffness, np.array([0.5, 0.0, z]), (0, 0, 0, 1)).body


def _table(client: int) -> None:
    col = pb.createCollisionShape(pb.GEOM_BOX, halfExtents=[0.5, 0.5, 0.15], physicsClientId=client)
    pb.createMultiBody(0, col, basePosition=[0.5, 0, -0.15], physicsClientId=client)


def _nodes(client: int, body: int) -> np.ndarray:
    _, pos = pb.getMeshData(body, -1, flags=pb.MESH_DATA_SIMULATION_MESH, physicsClientId=client)
    return np.asarray(pos, dtype=np.float64)


def release_works(world: SoftWorld) -> bool:
    """Does removeConstraint let a lifted, anchored garment fall in ``world``?"""
    client = pb.connect(pb.DIRECT)
    try:
        _reset(client, world)
        _table(client)
        body = _flat_garment(client, 0.02, 30.0)
        for _ in range(120):
            pb.stepSimulation(physicsClientId=client)
        nodes = _nodes(client, body)
        held = [27, 28, 35, 36]  # the four central nodes of the 8x8 grid
        sphere = pb.createCollisionShape(pb.GEOM_SPHERE, radius=0.005, physicsClientId=client)
        start = nodes[held].mean(axis=0)
        proxy = pb.createMultiBody(
            0,
            sphere,
            basePosition=start.tolist(),
            useMaximalCoordinates=True,
            physicsClientId=client,
        )
        pb.setCollisionFilterGroupMask(proxy, -1, 0, 0, physicsClientId=client)
        anchors = [
            pb.createSoftBodyAnchor(body, n, proxy, -1, physicsClientId=client) for n in held
        ]
        for k in range(240):
            position = start + np.array([0.0, 0.0, 0.3 * min(1.0, k / 120)])
            pb.resetBasePositionAndOrientation(
                proxy, position.tolist(), [0, 0, 0, 1], physicsClientId=client
            )
            pb.stepSimulation(physicsClientId=client)
        lifted = float(_nodes(client, body)[held, 2].mean()) > 0.2
        for anchor in anchors:
            pb.removeConstraint(anchor, physicsClientId=client)
        for _ in range(240):
            pb.stepSimulation(physicsClientId=client)
        return lifted and float(_nodes(client, body)[held, 2].mean()) < 0.1
    finally:
        pb.disconnect(client)


def centre_sag(world: SoftWorld, stiffness: float) -> float:
    """Centre sag (m) of a garment pinned at two opposite corners in ``world``."""
    client = pb.connect(pb.DIRECT)
    try:
        _reset(client, world)
        body = _flat_garment(client, 0.5, stiffness)
        for corner in (0, 63):  # opposite corners of the 8x8 grid
            pb.createSoftBodyAnchor(body, corner, -1, -1, physicsClientId=client)
        for _ in range(480):
            pb.stepSimulation(physicsClientId=client)
        nodes = _nodes(client, body)
        return float(nodes[[0, 63], 2].mean() - nodes[[27, 28, 35, 36], 2].mean())
    finally:
        pb.disconnect(client)


def measure_world(world: SoftWorld, seed: int = 0) -> WorldReport:
    """Run the three measurements in ``world``."""
    rtf, deepest, p95, fell = _pile(world, seed)
    return WorldReport(
        world=world,
        pile_real_time_factor=rtf,
        pile_max_penetration_m=deepest,
        pile_final_p95_speed_m_s=p95,
        pile_fell_through=fell,
        release_works=release_works(world),
        stiffness_sag_m=(centre_sag(world, 5.0), centre_sag(world, 200.0)),
    )
