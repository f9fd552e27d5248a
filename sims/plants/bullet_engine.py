"""The plants' PyBullet adapters: each setup's bodies in a PyBullet client (DIRECT mode) and the
few calls its engine-neutral model (:mod:`sims.plants.setup_a`, :mod:`sims.plants.setup_b`) makes.

Friction is a velocity motor held at 0 on the friction-side joint, its force limit the model's
bound; the springs (belt, drives) and the bias are joint torques applied at every physics step.
Bullet clears applied torques and external forces after each step (bullet3 #2588), so a substep
applies them again. An adapter returns the joints' positions and velocities after each step and
keeps the friction motors' torques of the last one (Bullet's applied joint-motor torque).
"""

from __future__ import annotations

from importlib import resources

import numpy as np
import pybullet as pb

__all__ = ["BulletArm", "BulletStage", "load_arm", "prepare_arm"]

#: Setup A's joints (``models/setup_a.urdf``).
MOTOR_JOINT, END_EFFECTOR_JOINT = 0, 1
#: Setup B's joints and grip link (``models/setup_b.urdf``).
LINK_JOINTS, ROTOR_JOINTS, GRIP_LINK = (0, 1, 2), (4, 5, 6), 3


def _load(name: str, client: int) -> int:
    urdf = resources.files("sims.plants") / "models" / f"{name}.urdf"
    with resources.as_file(urdf) as path:
        return pb.loadURDF(
            str(path),
            useFixedBase=True,
            flags=pb.URDF_USE_INERTIA_FROM_FILE,
            physicsClientId=client,
        )


class BulletStage:
    """Setup A's two bodies on prismatic joints: the motor side and the end-effector."""

    def __init__(self, params, end_effector_mass_kg: float, gravity_m_per_s2: float) -> None:
        self.client = cid = pb.connect(pb.DIRECT)
        self.body = _load("setup_a", cid)
        pb.setTimeStep(params.physics_time_step_s, physicsClientId=cid)
        pb.setGravity(0.0, 0.0, -gravity_m_per_s2, physicsClientId=cid)
        for joint, mass in (
            (MOTOR_JOINT, params.motor_mass_kg),
            (END_EFFECTOR_JOINT, end_effector_mass_kg),
        ):
            # Zero PyBullet's default link damping (0.04) so that only the modelled damping acts.
            pb.changeDynamics(
                self.body,
                joint,
                mass=mass,
                linearDamping=0.0,
                angularDamping=0.0,
                jointDamping=0.0,
                physicsClientId=cid,
            )
        pb.changeDynamics(
            self.body,
            END_EFFECTOR_JOINT,
            jointDamping=params.viscous_friction_n_s_per_m,
            physicsClientId=cid,
        )
        # The motor side is force driven: its default velocity motor is switched off.
        pb.setJointMotorControl2(
            self.body, MOTOR_JOINT, pb.VELOCITY_CONTROL, force=0.0, physicsClientId=cid
        )
        self._joints = [MOTOR_JOINT, END_EFFECTOR_JOINT]
        self._state = self._get()

    def _get(self) -> tuple:
        return pb.getJointStates(self.body, self._joints, physicsClientId=self.client)

    def set_limit(self, limit: float) -> None:
        """The end-effector's friction motor, held at 0, bounded by this force."""
        pb.setJointMotorControl2(
            self.body,
            END_EFFECTOR_JOINT,
            pb.VELOCITY_CONTROL,
            targetVelocity=0.0,
            force=limit,
            physicsClientId=self.client,
        )

    def place(self, motor_position_m: float, end_effector_position_m: float) -> None:
        """Both bodies at these positions, at rest."""
        for joint, x in (
            (MOTOR_JOINT, motor_position_m),
            (END_EFFECTOR_JOINT, end_effector_position_m),
        ):
            pb.resetJointState(self.body, joint, x, 0.0, physicsClientId=self.client)
        self._state = self._get()

    def state(self) -> tuple[float, float, float, float]:
        """(x_m, v_m, x_e, v_e) now."""
        (xm, vm, _, _), (xe, ve, _, _) = self._state
        return xm, vm, xe, ve

    def friction_force_n(self) -> float:
        """The friction motor's force on the end-effector in the last step."""
        return self._state[1][3]

    def step(self, motor_force_n: float, end_effector_force_n: float) -> tuple:
        """One physics step with these forces on the two bodies; (x_m, v_m, x_e, v_e) after."""
        body, cid = self.body, self.client
        pb.setJointMotorControlArray(
            body,
            self._joints,
            pb.TORQUE_CONTROL,
            forces=(motor_force_n, end_effector_force_n),
            physicsClientId=cid,
        )
        pb.stepSimulation(physicsClientId=cid)
        self._state = s = pb.getJointStates(body, self._joints, physicsClientId=cid)
        (xm, vm, _, _), (xe, ve, _, _) = s
        return xm, vm, xe, ve

    def close(self) -> None:
        """Disconnect the physics client."""
        pb.disconnect(physicsClientId=self.client)


def load_arm(client: int) -> int:
    """Load Setup B's arm into a physics client; returns its body id."""
    return _load("setup_b", client)


def prepare_arm(body: int, client: int, params) -> None:
    """Gravity, the rotors' reflected inertias and no default damping: the arm as both the plant
    and the controller's model of it (:class:`sims.controller.ArmModel`) have it."""
    pb.setGravity(0.0, 0.0, -params.gravity_m_per_s2, physicsClientId=client)
    for joint, inertia in zip(ROTOR_JOINTS, params.reflected_inertia_kg_m2, strict=True):
        # The spin axis carries N² J_m; the two others half of it each, the least that keeps the
        # triangle inequality (they never turn: each rotor spins about its own fixed axis).
        pb.changeDynamics(
            body,
            joint,
            localInertiaDiagonal=(inertia / 2, inertia / 2, inertia),
            physicsClientId=client,
        )
    for joint in (*LINK_JOINTS, *ROTOR_JOINTS):
        pb.changeDynamics(
            body,
            joint,
            linearDamping=0.0,
            angularDamping=0.0,
            jointDamping=0.0,
            physicsClientId=client,
        )


class BulletArm:
    """Setup B's arm: three links, each with its rotor on the same axis (the reduction's output
    side), and the grip."""

    def __init__(self, params, extra_grip_mass_kg: float) -> None:
        self.client = cid = pb.connect(pb.DIRECT)
        self.body = load_arm(cid)
        prepare_arm(self.body, cid, params)
        pb.setTimeStep(params.physics_time_step_s, physicsClientId=cid)
        # The three friction motors are coupled through the arm's mass matrix; with Bullet's
        # default single inner iteration they leave a residual velocity that lets a held arm
        # creep (docs/performance.md).
        pb.setPhysicsEngineParameter(
            numNonContactInnerIterations=params.solver_inner_iterations, physicsClientId=cid
        )
        if params.constraint_solver == "dantzig":  # their boxed LCP solved directly
            pb.setPhysicsEngineParameter(
                constraintSolverType=pb.CONSTRAINT_SOLVER_LCP_DANTZIG, physicsClientId=cid
            )
        if extra_grip_mass_kg:
            grip_mass = pb.getDynamicsInfo(self.body, GRIP_LINK, physicsClientId=cid)[0]
            pb.changeDynamics(
                self.body, GRIP_LINK, mass=grip_mass + extra_grip_mass_kg, physicsClientId=cid
            )
        for joint, c in zip(LINK_JOINTS, params.viscous_friction_nm_s_per_rad, strict=True):
            pb.changeDynamics(self.body, joint, jointDamping=c, physicsClientId=cid)
        # The rotors are torque driven: their default velocity motors are switched off.
        pb.setJointMotorControlArray(
            self.body, ROTOR_JOINTS, pb.VELOCITY_CONTROL, forces=[0.0] * 3, physicsClientId=cid
        )
        self._joints = [*LINK_JOINTS, *ROTOR_JOINTS]
        self._zero6 = [0.0] * 6
        self._grip = None

    def _get(self) -> tuple:
        return pb.getJointStates(self.body, self._joints, physicsClientId=self.client)

    def mass_matrix(self, q: list[float]) -> np.ndarray:
        """The joint-space mass matrix at ``q`` (kg m²; the links, then the rotors)."""
        return np.array(pb.calculateMassMatrix(self.body, q, physicsClientId=self.client))

    def _hold(self, joints: tuple[int, ...], torques: list[float]) -> None:
        """These joints' velocity motors held at 0, bounded by these torques."""
        pb.setJointMotorControlArray(
            self.body,
            joints,
            pb.VELOCITY_CONTROL,
            targetVelocities=[0.0] * len(joints),
            forces=list(torques),
            physicsClientId=self.client,
        )

    def set_limits(self, limits: list[float]) -> None:
        """The links' friction motors, held at 0, bounded by these torques."""
        self._hold(LINK_JOINTS, limits)

    def hold_rotors(self, torques: list[float]) -> None:
        """The rotors' velocity motors, held at 0, bounded by these torques (0: free)."""
        self._hold(ROTOR_JOINTS, torques)

    def place(self, q: list[float]) -> tuple[list[float], list[float]]:
        """The links and rotors at these angles, at rest; (angles, velocities) now."""
        for j, qj in zip(self._joints, q, strict=True):
            pb.resetJointState(self.body, j, qj, 0.0, physicsClientId=self.client)
        self._state = s = self._get()
        self._grip = None
        return [x[0] for x in s], [x[1] for x in s]

    def friction_torques_nm(self) -> list[float]:
        """The links' friction motors' torques in the last step."""
        return [x[3] for x in self._state[:3]]

    def geometry(self, q: list[float], v: list[float]) -> tuple:
        """(the links' ID(q, q̇, 0) torques, the grip's translational Jacobian rows)."""
        cid, body, zero = self.client, self.body, self._zero6
        bias = pb.calculateInverseDynamics(body, q, v, zero, physicsClientId=cid)
        rows, _ = pb.calculateJacobian(
            body, GRIP_LINK, (0.0, 0.0, 0.0), q, zero, zero, physicsClientId=cid
        )
        return bias[:3], rows

    def grip_state(self) -> tuple[tuple, tuple]:
        """The grip's position (m) and velocity (m/s) in the base frame, now."""
        if self._grip is None:
            ls = pb.getLinkState(
                self.body, GRIP_LINK, computeLinkVelocity=1, physicsClientId=self.client
            )
            self._grip = (ls[0], ls[6])
        return self._grip

    def begin_period(self, grip_force_n: tuple) -> None:
        """The force at the grip for this control period, at the grip's position at its start."""
        self._force = grip_force_n
        self._at = self.grip_state()[0]

    def step(self, torques: tuple) -> tuple[list[float], list[float]]:
        """One physics step with these joint torques (the links', then the rotors') and the
        period's grip force; (angles, velocities) after it."""
        body, cid = self.body, self.client
        pb.setJointMotorControlArray(
            body, self._joints, pb.TORQUE_CONTROL, forces=torques, physicsClientId=cid
        )
        pb.applyExternalForce(
            body, GRIP_LINK, self._force, self._at, pb.WORLD_FRAME, physicsClientId=cid
        )
        pb.stepSimulation(physicsClientId=cid)
        self._state = s = pb.getJointStates(body, self._joints, physicsClientId=cid)
        self._grip = None
        return [x[0] for x in s], [x[1] for x in s]

    def close(self) -> None:
        """Disconnect the physics client."""
        pb.disconnect(physicsClientId=self.client)
