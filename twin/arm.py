"""The arm (KUKA iiwa from ``pybullet_data``) carrying the three-fingered hand.

The arm is a fixed-base multibody driven by position-controlled joint motors;
every step the motion code asks :meth:`Arm.track` for the joint targets that
put the hand's flange at a Cartesian waypoint (PyBullet's damped-least-squares
IK, seeded with the current joints).  The hand (``assets/three_finger_hand.urdf``)
is a separate multibody with no collision shapes that is placed on the flange
after every step and whose finger joints move at a bounded speed towards
their targets.  Cloth that the hand grips is anchored to the arm's last link
(twin/garments.py), so the garment's weight acts on the arm's motors.

Reachability is checked before a motion starts in a private kinematics-only
physics client (the arm alone): IK to the target, forward kinematics back,
and the residual compared with ``REACH_TOLERANCE_M``.
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path

import numpy as np
import pybullet_data
from numpy.typing import NDArray

from twin import layout
from twin._pybullet import pb
from twin.hand import HandConfiguration

ARM_URDF = "kuka_iiwa/model.urdf"
#: The iiwa is loaded this much larger than life (``globalScaling``): at scale 1 it
#: reaches, hand down, only an annulus 0.41-0.76 m around its base, too narrow
#: for two areas that each hold a pile of five garments (twin/layout.py).
ARM_SCALE = 1.4
EE_LINK = 6
N_JOINTS = 7
#: Flange face beyond the last link's frame, metres (along the link's z).
FLANGE_OFFSET_M = 0.045 * ARM_SCALE
#: A target the IK cannot bring the flange closer to than this is unreachable, metres.
#: Kept below the motions' arrival tolerance (8 mm), so a reachable goal is arrived at.
REACH_TOLERANCE_M = 0.005
#: Motor limits: force (N m) and position gain of the arm joints.
MOTOR_FORCE_NM = 300.0
MOTOR_POSITION_GAIN = 0.4
#: Finger joint speed, rad/s.
FINGER_SPEED_RAD_S = 10.0
#: Hand pointing straight down (hand +z along world -z), turned so that hand x is
#: world -x: with this yaw the iiwa's wrist joint stays mid-range over the whole
#: table and the basket (with yaw 0 it runs into its -3.05 rad limit on the right).
DOWN = (float(np.pi), 0.0, float(np.pi))


def hand_urdf_path() -> Path:
    """Path of the hand's URDF shipped in twin/assets."""
    return Path(str(resources.files("twin") / "assets" / "three_finger_hand.urdf"))


def _down_orientation() -> tuple[float, float, float, float]:
    q = pb.getQuaternionFromEuler(DOWN)
    return (float(q[0]), float(q[1]), float(q[2]), float(q[3]))


class _ArmModel:
    """Load helpers shared by the simulated arm and the kinematics copy."""

    def __init__(self, client: int) -> None:
        self.client = client
        self.body = pb.loadURDF(
            str(Path(pybullet_data.getDataPath()) / ARM_URDF),
            basePosition=layout.ROBOT_BASE,
            useFixedBase=True,
            globalScaling=ARM_SCALE,
            physicsClientId=client,
        )
        lower, upper = [], []
        for j in range(N_JOINTS):
            info = pb.getJointInfo(self.body, j, physicsClientId=client)
            lower.append(float(info[8]))
            upper.append(float(info[9]))
        self.lower = lower
        self.upper = upper
        self.ranges = [u - lo for lo, u in zip(lower, upper, strict=True)]
        self.rest = [0.0, 0.5, 0.0, -1.4, 0.0, 1.2, 0.0]

    def ik(self, flange_target: NDArray[np.float64], iterations: int = 60) -> list[float]:
        """Joint positions that bring the link-6 frame near ``flange_target`` pointing down."""
        link_target = flange_target + np.array([0.0, 0.0, FLANGE_OFFSET_M])  # hand points down
        # null-space rest pose with the base turned towards the target, so that
        # solutions stay in one branch
        rest = list(self.rest)
        rest[0] = float(np.arctan2(flange_target[1], flange_target[0]))
        q = pb.calculateInverseKinematics(
            self.body,
            EE_LINK,
            [float(v) for v in link_target],
            _down_orientation(),
            lowerLimits=self.lower,
            upperLimits=self.upper,
            jointRanges=self.ranges,
            restPoses=rest,
            maxNumIterations=iterations,
            residualThreshold=1e-5,
            physicsClientId=self.client,
        )
        return [float(v) for v in q[:N_JOINTS]]

    def flange_pose(self) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """(3,) flange position and (4,) xyzw orientation of the hand frame, world."""
        state = pb.getLinkState(
            self.body, EE_LINK, computeForwardKinematics=True, physicsClientId=self.client
        )
        pos = np.array(state[4], dtype=np.float64)
        orn = np.array(state[5], dtype=np.float64)
        rot = np.array(pb.getMatrixFromQuaternion(orn.tolist())).reshape(3, 3)
        return pos + rot[:, 2] * FLANGE_OFFSET_M, orn


class Kinematics:
    """A private physics client holding only the arm, for reachability checks."""

    def __init__(self) -> None:
        self.client = pb.connect(pb.DIRECT)
        self.model = _ArmModel(self.client)

    def residual(self, flange_target: NDArray[np.float64], seed: list[float]) -> float:
        """Distance (metres, plus 0.1 m per radian of tilt) the best IK solution leaves.

        PyBullet's IK finds local solutions, so it is tried from the current
        joints and from the rest pose turned towards the target; the best counts.
        """
        facing = list(self.model.rest)
        facing[0] = float(np.arctan2(flange_target[1], flange_target[0]))
        return min(self._residual_from(flange_target, start) for start in (seed, facing))

    def _residual_from(self, flange_target: NDArray[np.float64], start: list[float]) -> float:
        for j, q in enumerate(start):
            pb.resetJointState(self.model.body, j, q, physicsClientId=self.client)
        for _ in range(4):  # PyBullet's IK improves when re-seeded with its own answer
            q_sol = self.model.ik(flange_target, iterations=100)
            for j, q in enumerate(q_sol):
                pb.resetJointState(self.model.body, j, q, physicsClientId=self.client)
        pos, orn = self.model.flange_pose()
        rot = np.array(pb.getMatrixFromQuaternion(orn.tolist())).reshape(3, 3)
        tilt = float(np.arccos(np.clip(-rot[2, 2], -1.0, 1.0)))  # hand z vs world -z
        return float(np.linalg.norm(pos - flange_target)) + 0.1 * tilt

    def close(self) -> None:
        """Disconnect the private client."""
        if pb.isConnected(self.client):
            pb.disconnect(self.client)


class Arm:
    """The simulated arm and hand in the twin's physics client."""

    def __init__(self, client: int, time_step_s: float) -> None:
        self.client = client
        self.dt = time_step_s
        self.model = _ArmModel(client)
        self.body = self.model.body
        self.hand = pb.loadURDF(str(hand_urdf_path()), useFixedBase=True, physicsClientId=client)
        self._finger_joints: dict[str, int] = {}
        for j in range(pb.getNumJoints(self.hand, physicsClientId=client)):
            name = pb.getJointInfo(self.hand, j, physicsClientId=client)[1].decode()
            self._finger_joints[name] = j
        self.finger_targets: dict[str, float] = dict.fromkeys(self._finger_joints, 0.0)
        self.kinematics = Kinematics()
        self.joint_targets = list(self.model.rest)
        self.home = layout.HOME_FLANGE
        q_home = self._solve_exact(self.home)
        for j, q in enumerate(q_home):
            pb.resetJointState(self.body, j, q, physicsClientId=client)
        self.joint_targets = q_home
        self._command()
        self.place_hand()

    def _solve_exact(self, flange_target: NDArray[np.float64]) -> list[float]:
        q = self.model.rest
        for j, v in enumerate(q):
            pb.resetJointState(self.body, j, v, physicsClientId=self.client)
        for _ in range(6):
            q = self.model.ik(flange_target, iterations=100)
            for j, v in enumerate(q):
                pb.resetJointState(self.body, j, v, physicsClientId=self.client)
        return q

    def joints(self) -> list[float]:
        """Current arm joint positions, radians."""
        return [
            float(s[0])
            for s in pb.getJointStates(
                self.body, list(range(N_JOINTS)), physicsClientId=self.client
            )
        ]

    def reach_residual(self, flange_target: NDArray[np.float64]) -> float:
        """How far (m, plus 0.1 m per radian of tilt) the flange would stay from a target."""
        return self.kinematics.residual(flange_target, self.joints())

    def track(self, flange_waypoint: NDArray[np.float64]) -> None:
        """Command the joint motors towards the IK solution for this waypoint."""
        self.joint_targets = self.model.ik(flange_waypoint, iterations=20)
        self._command()

    def _command(self) -> None:
        pb.setJointMotorControlArray(
            self.body,
            list(range(N_JOINTS)),
            pb.POSITION_CONTROL,
            targetPositions=self.joint_targets,
            forces=[MOTOR_FORCE_NM] * N_JOINTS,
            positionGains=[MOTOR_POSITION_GAIN] * N_JOINTS,
            physicsClientId=self.client,
        )

    def teleport(self, flange_target: NDArray[np.float64], tolerance_m: float) -> bool:
        """Put the arm at the IK solution for ``flange_target`` at once, with the
        fingers at their targets (no physics step): only for an empty hand, whose
        travel moves no cloth (the hand has no collision shapes).

        Returns False, with the arm left as it was, if the solution leaves the
        flange more than ``tolerance_m`` (metres) from the target.
        """
        before = self.joints()
        for _ in range(4):  # PyBullet's IK improves when re-seeded with its own answer
            q = self.model.ik(flange_target, iterations=100)
            for j, v in enumerate(q):
                pb.resetJointState(self.body, j, v, physicsClientId=self.client)
        if float(np.linalg.norm(self.flange() - flange_target)) > tolerance_m:
            for j, v in enumerate(before):
                pb.resetJointState(self.body, j, v, physicsClientId=self.client)
            return False
        self.joint_targets = q
        self._command()
        for name, target in self.finger_targets.items():
            pb.resetJointState(
                self.hand, self._finger_joints[name], target, physicsClientId=self.client
            )
        self.place_hand()
        return True

    def flange(self) -> NDArray[np.float64]:
        """(3,) flange position, world metres."""
        return self.model.flange_pose()[0]

    def hand_frame(self) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """(3,) origin and (3, 3) rotation (columns = hand axes) of the hand frame, world."""
        pos, orn = self.model.flange_pose()
        return pos, np.array(pb.getMatrixFromQuaternion(orn.tolist())).reshape(3, 3)

    def set_fingers(self, configuration: HandConfiguration, flex_rad: float) -> None:
        """Set the finger joint targets (they move there at FINGER_SPEED_RAD_S)."""
        self.finger_targets = configuration.joint_targets(flex_rad)

    def fingers_settled(self) -> bool:
        """Have all finger joints reached their targets?"""
        for name, target in self.finger_targets.items():
            j = self._finger_joints[name]
            q = pb.getJointState(self.hand, j, physicsClientId=self.client)[0]
            if abs(q - target) > 1e-3:
                return False
        return True

    def place_hand(self) -> None:
        """After a step: put the hand on the flange and move its fingers one step."""
        pos, orn = self.model.flange_pose()
        pb.resetBasePositionAndOrientation(
            self.hand, pos.tolist(), orn.tolist(), physicsClientId=self.client
        )
        max_move = FINGER_SPEED_RAD_S * self.dt
        for name, target in self.finger_targets.items():
            j = self._finger_joints[name]
            q = pb.getJointState(self.hand, j, physicsClientId=self.client)[0]
            q_new = q + min(max(target - q, -max_move), max_move)
            pb.resetJointState(self.hand, j, q_new, physicsClientId=self.client)

    def close(self) -> None:
        """Release the kinematics client."""
        self.kinematics.close()
