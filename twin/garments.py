"""Soft-body garments: loading, reading node positions, gripping and letting go.

Each garment is one PyBullet soft body made from a generated grid mesh
(twin/cloth_mesh.py).  Physics caveats, measured on this machine:

- ``collisionMargin`` 0.006 m: with 0.004 m, cloth passes through cloth in
  the deformable world (no pile forms); with 0.01 m, layers push each other
  through the table.
- ``springElasticStiffness`` is honoured only by the deformable world; the
  classic world ignores stiffness, damping and friction arguments.
- A soft-body anchor (``createSoftBodyAnchor``) to a multibody link holds a
  node at its current offset from the link; in the deformable world
  ``removeConstraint`` releases it.  (The classic world attaches anchors
  only to maximal-coordinate bodies and never releases them.)
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from twin._pybullet import pb
from twin.appearance import texture_file
from twin.cloth_mesh import grid_obj_file
from twin.config import GarmentSpec

COLLISION_MARGIN_M = 0.006
#: The soft bodies' default friction coefficient (``GraspPhysics.cloth_friction`` sets a
#: world's): cloth on cloth 0.6² = 0.36, cloth on a rigid body at PyBullet's default
#: lateral friction 0.6 × 0.5 = 0.30 (the solver multiplies the two).
FRICTION = 0.6
#: Spring damping (deformable world).  With 0.1, and still with 0.4, a heap of five
#: garments carried by one grasp and dropped keeps jittering (95th-percentile node
#: speed 0.045 m/s after 10 s) and pushes nodes 2-5 cm into the table; with 1.0 it
#: rests after ~400 steps, nodes at most ~1.2 cm deep.
SPRING_DAMPING = 0.4
BENDING_STIFFNESS = 0.5
#: Self-collision (one garment's cloth against its own) is off.  With it on, a small
#: garment (0.12 x 0.10 m: nodes 1.4-1.7 cm apart, close to twice the margin) that a
#: drop left crumpled pushed itself across the table, 0.12 m and 0.59 m within 5 s of
#: the drop on two seeds (0.013 m with it off), in episodes over the rim and along the
#: floor until a node was 5 m away (ExplodingNodesFault).  Garment-garment contact does
#: not depend on it: a pile of three settles to the same node positions either way.
SELF_COLLISION = 0


@dataclass
class Garment:
    """A garment in the scene.

    Attributes:
        index: position in the config's garment list.
        body: PyBullet body id of the soft body.
        spec: its size, mass, colour.
        anchors: constraint ids currently holding its nodes to the arm.
        anchored: the node ids those constraints hold (the same order).
        retired: its (N, 3) node positions when it was taken out of the simulation
            (``retire``), else None.
        parked: its (N, 3) node positions while it is out of the solve for a while
            (``park``; ``unpark`` puts it back), else None.
        remake: makes a new soft body like the first (its mesh, rest shape, mass,
            springs, friction and look) and returns its id; ``unpark`` uses it.
    """

    index: int
    body: int
    spec: GarmentSpec
    client: int
    anchors: list[int] = field(default_factory=list)
    anchored: list[int] = field(default_factory=list)
    retired: NDArray[np.float64] | None = None
    parked: NDArray[np.float64] | None = None
    remake: Callable[[], int] | None = field(default=None, repr=False, compare=False)

    def nodes(self) -> NDArray[np.float64]:
        """(N, 3) node positions, world metres (where it was retired, if it was)."""
        if self.retired is not None:
            return self.retired
        if self.parked is not None:
            return self.parked
        _, positions = pb.getMeshData(
            self.body, -1, flags=pb.MESH_DATA_SIMULATION_MESH, physicsClientId=self.client
        )
        return np.asarray(positions, dtype=np.float64)

    def move_nodes(self, positions: NDArray[np.float64]) -> None:
        """Put the nodes at ``positions`` ((N, 3), world metres); velocities are kept."""
        pb.resetMeshData(self.body, vertices=positions.tolist(), physicsClientId=self.client)

    def wake(self) -> None:
        """Wake the soft body up if the solver put it to sleep.

        A soft body at rest is deactivated, and the deformable solver skips the
        anchors of an inactive body: a garment gripped while asleep stays on
        the table however the hand moves (seen: six removes in a row of a lone
        garment, each holding anchored nodes, none lifting it).
        """
        pb.changeDynamics(
            self.body, -1, activationState=pb.ACTIVATION_STATE_WAKE_UP, physicsClientId=self.client
        )

    def anchor(self, node_ids: NDArray[np.int64], arm_body: int, link: int) -> None:
        """Hold the given nodes to ``link`` of ``arm_body`` at their current offsets
        (wake the body first: ``Twin.grip`` does)."""
        for node in node_ids:
            self.anchors.append(
                pb.createSoftBodyAnchor(
                    self.body, int(node), arm_body, link, physicsClientId=self.client
                )
            )
            self.anchored.append(int(node))

    def retire(self) -> None:
        """Take the garment out of the simulation, keeping its node positions (it must
        hold no anchors)."""
        assert not self.anchors, "a held garment cannot be retired"
        self.retired = self._leave_solve()

    def park(self) -> None:
        """Take the garment out of the solve, keeping its node positions (it must hold
        no anchors): it lies exactly where it lay until :meth:`unpark`."""
        assert not self.anchors and self.remake is not None, "a held garment cannot park"
        self.parked = self._leave_solve()

    def _leave_solve(self) -> NDArray[np.float64]:
        """Remove the soft body; its (N, 3) node positions as it left."""
        kept = self.nodes().copy()
        pb.removeBody(self.body, physicsClientId=self.client)
        return kept

    def unpark(self) -> None:
        """Put a parked garment back in the solve: a new soft body of the same mesh, its
        nodes where they lay, at rest."""
        assert self.parked is not None and self.remake is not None
        body = self.remake()
        pb.resetMeshData(body, vertices=self.parked.tolist(), physicsClientId=self.client)
        self.body, self.parked = body, None

    def release(self) -> None:
        """Let go of every anchored node."""
        for constraint in self.anchors:
            pb.removeConstraint(constraint, physicsClientId=self.client)
        self.anchors.clear()
        self.anchored.clear()


def load_garment(
    client: int,
    index: int,
    spec: GarmentSpec,
    nodes_per_side: int,
    stiffness: float,
    position: NDArray[np.float64],
    orientation: tuple[float, float, float, float],
    heights: NDArray[np.float64] | None = None,
    friction: float = FRICTION,
) -> Garment:
    """Create the soft body for ``spec`` at a pose (``heights``: rest-shape wrinkles); colour it
    (``spec.color``), or texture it with ``spec.pattern`` (white tint, so the texture's
    colours are drawn as they are: the tiny renderer's light makes a flat cloth facing
    the camera about 0.94 times as bright).  ``friction``: the soft body's coefficient."""
    mesh = grid_obj_file(nodes_per_side, spec.width_m, spec.length_m, heights)

    def make() -> int:
        body = pb.loadSoftBody(
            str(mesh),
            basePosition=[float(v) for v in position],
            baseOrientation=list(orientation),
            scale=1.0,
            mass=spec.mass_kg,
            useNeoHookean=0,
            useBendingSprings=1,
            useMassSpring=1,
            springElasticStiffness=stiffness,
            springDampingStiffness=SPRING_DAMPING,
            springBendingStiffness=BENDING_STIFFNESS,
            springDampingAllDirections=1,
            useSelfCollision=SELF_COLLISION,
            frictionCoeff=friction,
            useFaceContact=1,
            collisionMargin=COLLISION_MARGIN_M,
            physicsClientId=client,
        )
        if spec.pattern is None:
            pb.changeVisualShape(
                body,
                -1,
                rgbaColor=list(spec.color),
                flags=pb.VISUAL_SHAPE_DOUBLE_SIDED,
                physicsClientId=client,
            )
        else:
            texture = texture_file(spec.pattern, spec.width_m, spec.length_m)
            pb.changeVisualShape(
                body,
                -1,
                textureUniqueId=pb.loadTexture(str(texture), physicsClientId=client),
                rgbaColor=[1.0, 1.0, 1.0, 1.0],
                flags=pb.VISUAL_SHAPE_DOUBLE_SIDED,
                physicsClientId=client,
            )
        return body

    return Garment(index=index, body=make(), spec=spec, client=client, remake=make)
