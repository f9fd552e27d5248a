"""Setup B (Sec. 2, 5.2): the first three joints (S, L, U) of a MOTOMAN-HP3J-like arm.

Each joint is elastic: a motor rotor carrying its reflected inertia N² J_m and a link on the same
axis, coupled by a torsional spring-damper (the harmonic drive) applied every physics step, the
spring the catalogue's three-line curve (:mod:`sims.plants.drive`). Friction sits on the link side
and is realised by the engine (:mod:`sims.plants.friction`): a velocity motor held at 0 per link
joint whose torque limit follows the Stribeck curve from the breakaway level to the Coulomb level
(F_p = F_n as Sec. 5.2) and grows with the torques the gear carries (the load-dependent shares,
:class:`~sims.plants.friction.LoadFriction`, from the external torque on the link — gravity, the
hand — at the start of each control period, and the drive's of the last physics step), plus the
joint damping c (a straight, symmetric Φ). The friction bound is set once a control period, from
the links' velocities at its start (the measured Stribeck scale, 1.85 rad/s, moves it by well under
1 % within a period); the drives' springs are applied at every physics step.

Gravity acts; the controller (:mod:`sims.controller`) adds gravity compensation computed from the
encoders with its own copy of the arm's model, as an industrial controller does. The hand's force
acts at the grip, in the base frame. The rotors' torques arrive ``actuation_delay_ticks`` control
periods after the controller computed them.

Angles are on the link side in rad (the rotor's coordinate is θ_m / N), torques in N·m.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from importlib import resources

import numpy as np
import pybullet as pb

from sims.checks import require_positive
from sims.compensator import FrictionLaw
from sims.config import ConfigError
from sims.plants.base import ActuationDelay, Truth
from sims.plants.drive import DriveStiffness
from sims.plants.friction import AxisFriction, LoadFriction, check_stiction

LINK_JOINTS = (0, 1, 2)
GRIP_LINK = 3
ROTOR_JOINTS = (4, 5, 6)
#: Control periods between refreshes of the arm's gravity torques and Jacobian for the load
#: shares (chosen: 5 ms, in which the arm turns by at most a few mrad, ~1 % of a Jacobian entry;
#: the hand's force itself enters every period).
GEOMETRY_TICKS = 5


@dataclass(frozen=True)
class SetupBParams:
    """Physical parameters of Setup B, one entry per joint (S, L, U) where a tuple."""

    reduction: tuple[float, float, float]
    rotor_inertia_kg_m2: float
    encoder_counts_per_rev: int
    joint_stiffness_nm_per_rad: tuple[float, float, float]
    joint_stiffness_k2_nm_per_rad: tuple[float, float, float]
    joint_stiffness_k3_nm_per_rad: tuple[float, float, float]
    drive_torque_t1_nm: tuple[float, float, float]
    drive_torque_t2_nm: tuple[float, float, float]
    joint_damping_ratio: float
    friction_nm: tuple[float, float, float]
    static_friction_nm: tuple[float, float, float]
    stribeck_velocity_rad_per_s: float
    viscous_friction_nm_s_per_rad: tuple[float, float, float]
    load_friction_motor: float
    load_friction_external: float
    load_friction_motor_stribeck: float
    load_friction_external_stribeck: float
    actuation_delay_ticks: int
    gravity_m_per_s2: float
    solver_inner_iterations: int
    control_period_s: float
    physics_substeps: int

    def __post_init__(self) -> None:
        require_positive(
            "setup_b.plant",
            self,
            (
                "reduction",
                "joint_stiffness_nm_per_rad",
                "joint_stiffness_k2_nm_per_rad",
                "joint_stiffness_k3_nm_per_rad",
                "drive_torque_t1_nm",
                "drive_torque_t2_nm",
                "rotor_inertia_kg_m2",
                "encoder_counts_per_rev",
                "solver_inner_iterations",
                "control_period_s",
                "physics_substeps",
            ),
        )
        require_positive(
            "setup_b.plant",
            self,
            (
                "friction_nm",
                "static_friction_nm",
                "stribeck_velocity_rad_per_s",
                "viscous_friction_nm_s_per_rad",
                "load_friction_motor",
                "load_friction_external",
                "load_friction_motor_stribeck",
                "load_friction_external_stribeck",
                "actuation_delay_ticks",
                "joint_damping_ratio",
                "gravity_m_per_s2",
            ),
            zero_ok=True,
        )
        for static, kinetic in zip(self.static_friction_nm, self.friction_nm, strict=True):
            check_stiction(
                "setup_b.plant",
                "static_friction_nm",
                static,
                "friction_nm",
                kinetic,
                "stribeck_velocity_rad_per_s",
                self.stribeck_velocity_rad_per_s,
            )
        if self.load_friction().falls and not self.stribeck_velocity_rad_per_s > 0:
            raise ConfigError(
                "config key setup_b.plant.stribeck_velocity_rad_per_s: "
                f"{self.stribeck_velocity_rad_per_s:g} is not allowed: it must be > 0 where a "
                "load_friction_*_stribeck share is above 0"
            )
        for j, (t1, t2) in enumerate(
            zip(self.drive_torque_t1_nm, self.drive_torque_t2_nm, strict=True)
        ):
            if not t1 < t2:
                raise ConfigError(
                    f"config key setup_b.plant.drive_torque_t2_nm[{j}]: {t2:g} is not allowed: "
                    f"it must be above drive_torque_t1_nm[{j}] = {t1:g}"
                )

    @property
    def reflected_inertia_kg_m2(self) -> tuple[float, ...]:
        """N² J_m per joint: the rotor's inertia on the link side."""
        return tuple(n * n * self.rotor_inertia_kg_m2 for n in self.reduction)

    @property
    def encoder_resolution_rad(self) -> tuple[float, ...]:
        """One encoder count on the link side, 2π / (counts N), per joint."""
        return tuple(2 * math.pi / (self.encoder_counts_per_rev * n) for n in self.reduction)

    @property
    def physics_time_step_s(self) -> float:
        """The PyBullet step: the control period over the number of substeps."""
        return self.control_period_s / self.physics_substeps

    def joint_friction(self) -> tuple[AxisFriction, ...]:
        """Each link's friction as the plant applies it (:mod:`sims.plants.friction`)."""
        return tuple(
            AxisFriction(f, f, s, s, self.stribeck_velocity_rad_per_s, c)
            for f, s, c in zip(
                self.friction_nm,
                self.static_friction_nm,
                self.viscous_friction_nm_s_per_rad,
                strict=True,
            )
        )

    def load_friction(self) -> LoadFriction:
        """The gears' load-dependent friction shares (the same for the three joints)."""
        return LoadFriction(
            self.load_friction_motor,
            self.load_friction_external,
            self.load_friction_motor_stribeck,
            self.load_friction_external_stribeck,
        )

    def drive_stiffness(self) -> tuple[DriveStiffness, ...]:
        """Each harmonic drive's three-line stiffness (:mod:`sims.plants.drive`)."""
        return tuple(
            DriveStiffness(*values)
            for values in zip(
                self.joint_stiffness_nm_per_rad,
                self.joint_stiffness_k2_nm_per_rad,
                self.joint_stiffness_k3_nm_per_rad,
                self.drive_torque_t1_nm,
                self.drive_torque_t2_nm,
                strict=True,
            )
        )

    def friction_laws(self) -> tuple[FrictionLaw, ...]:
        """F_p = F_n and the straight Φ(ω) = c ω of each link (eq. 1): the kinetic part of the
        plant's true friction without load (its load shares are beyond eq. 1)."""
        return tuple(f.law() for f in self.joint_friction())


def load_arm(client: int) -> int:
    """Load the arm's URDF into a physics client; returns its body id."""
    urdf = resources.files("sims.plants") / "models" / "setup_b.urdf"
    with resources.as_file(urdf) as path:
        return pb.loadURDF(
            str(path),
            useFixedBase=True,
            flags=pb.URDF_USE_INERTIA_FROM_FILE,
            physicsClientId=client,
        )


def set_rotor_inertias(body: int, client: int, inertias: tuple[float, ...]) -> None:
    """Give each rotor body its reflected inertia N² J_m about its spin axis."""
    for joint, inertia in zip(ROTOR_JOINTS, inertias, strict=True):
        # The spin axis carries N² J_m; the two others half of it each, the least that keeps the
        # triangle inequality (they never turn: each rotor spins about its own fixed axis).
        pb.changeDynamics(
            body,
            joint,
            localInertiaDiagonal=(inertia / 2, inertia / 2, inertia),
            physicsClientId=client,
        )


def prepare_arm(body: int, client: int, params: SetupBParams) -> None:
    """Gravity, the rotors' reflected inertias and no default damping: the arm as both the plant
    and the controller's model of it (:class:`sims.controller.ArmModel`) have it."""
    pb.setGravity(0.0, 0.0, -params.gravity_m_per_s2, physicsClientId=client)
    set_rotor_inertias(body, client, params.reflected_inertia_kg_m2)
    for joint in (*LINK_JOINTS, *ROTOR_JOINTS):
        pb.changeDynamics(
            body,
            joint,
            linearDamping=0.0,
            angularDamping=0.0,
            jointDamping=0.0,
            physicsClientId=client,
        )


class SetupB:
    """Setup B in its own PyBullet client (DIRECT mode).

    Parameters
    ----------
    params
        The plant's physical parameters.
    extra_grip_mass_kg
        Mass rigidly attached to the grip, e.g. the experimenter's hand (whose weight is then the
        hand's to carry, see :mod:`sims.hand`).
    """

    engine = "pybullet"
    n_joints = 3
    n_axes = 3

    def __init__(self, params: SetupBParams, extra_grip_mass_kg: float = 0.0) -> None:
        self.params = params
        self.client = pb.connect(pb.DIRECT)
        cid = self.client
        self.body = load_arm(cid)
        prepare_arm(self.body, cid, params)
        pb.setTimeStep(params.physics_time_step_s, physicsClientId=cid)
        # The three friction motors are coupled through the arm's mass matrix; with Bullet's
        # default single inner iteration they leave a residual velocity that lets a held arm creep
        # by several counts in 5 s (test_gravity_compensation_holds_the_arm).
        pb.setPhysicsEngineParameter(
            numNonContactInnerIterations=params.solver_inner_iterations, physicsClientId=cid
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
        self._init_common(params)

    def _init_common(self, params: SetupBParams) -> None:
        """What every engine's plant sets up alike, once its bodies exist: the drives, the
        friction, the delay line, and the arm at rest at zero."""
        self._k = list(params.joint_stiffness_nm_per_rad)
        self._drives = params.drive_stiffness()
        self._springs = tuple(d.terms() for d in self._drives)
        self._load = params.load_friction()
        self._zero6 = [0.0] * 6
        self._res = params.encoder_resolution_rad
        self._substeps = params.physics_substeps
        self._delay = ActuationDelay(params.actuation_delay_ticks)
        self.set_friction(params.joint_friction())
        self.reset((0.0, 0.0, 0.0))

    # -- configuration ---------------------------------------------------------------------------
    def mass_matrix(self) -> np.ndarray:
        """The joint-space mass matrix at the current pose (kg m²; the links, then the rotors)."""
        return np.array(
            pb.calculateMassMatrix(self.body, self._positions6(), physicsClientId=self.client)
        )

    def _spring_damping(self) -> list[float]:
        """c_i = 2 ζ sqrt(K_i μ_i) with K_i the drive's low-torque K1 and μ_i the two-inertia
        reduced inertia at the current pose."""
        m = self.mass_matrix()
        out = []
        for i, (li, ri) in enumerate(zip(LINK_JOINTS, range(3, 6), strict=True)):
            j_link, j_rotor = m[li, li], m[ri, ri]
            mu = j_link * j_rotor / (j_link + j_rotor)
            out.append(2 * self.params.joint_damping_ratio * math.sqrt(self._k[i] * mu))
        return out

    def set_friction(
        self, friction: tuple[AxisFriction, ...], load: LoadFriction | None = None
    ) -> None:
        """Each link's friction from now on (``load``: the load-dependent shares; default: the
        configured ones)."""
        self._friction = friction
        if load is not None:
            self._load = load
        falls = self._load.falls
        load = self._load
        self._load_terms = (load.external, load.motor, load.external_stribeck, load.motor_stribeck)
        self._terms = tuple(f.terms(falls) for f in friction)
        self._stiction = any(f.has_stiction for f in friction) or falls
        self._shares = [(0.0, 0.0)] * 3
        levels = [f.limit_and_bias(0.0) for f in friction]
        self._limits = [lb[0] for lb in levels]
        self._bias = [lb[1] for lb in levels]
        self._set_limits(self._limits)

    def set_coulomb_friction(self, friction_nm) -> None:
        """Symmetric Coulomb friction per link at these levels, with no stiction (for tests)."""
        c = self.params.viscous_friction_nm_s_per_rad
        self.set_friction(
            tuple(AxisFriction(f, f, f, f, 0.0, ci) for f, ci in zip(friction_nm, c, strict=True)),
            LoadFriction(),
        )

    def _set_limits(self, limits: list[float]) -> None:
        """The links' velocity motors held at 0 with these torque limits."""
        pb.setJointMotorControlArray(
            self.body,
            LINK_JOINTS,
            pb.VELOCITY_CONTROL,
            targetVelocities=[0.0] * 3,
            forces=list(limits),
            physicsClientId=self.client,
        )

    def lock_rotors(self, locked: tuple[bool, bool, bool]) -> None:
        """Hold the chosen rotors still (for tests of one joint with the others locked)."""
        pb.setJointMotorControlArray(
            self.body,
            ROTOR_JOINTS,
            pb.VELOCITY_CONTROL,
            targetVelocities=[0.0] * 3,
            forces=[1e6 if lock else 0.0 for lock in locked],
            physicsClientId=self.client,
        )

    def reset(self, link_angles_rad, rotor_angles_rad=None) -> None:
        """Place the arm at rest; the rotors default to their spring-free positions.

        The drives' damping is set here, from the joint damping ratio at this pose.
        """
        rotor = link_angles_rad if rotor_angles_rad is None else rotor_angles_rad
        self._place(link_angles_rad, rotor)
        self._state = self._read()
        self._grip = None
        self._delay.clear()
        self._geometry_age = 0
        # The drives' damping gives ζ to each joint's two-inertia mode at this pose.
        self._c = self._spring_damping()
        self._drive = self.spring_torque_nm()

    def _place(self, link_angles_rad, rotor_angles_rad) -> None:
        for joints, values in ((LINK_JOINTS, link_angles_rad), (ROTOR_JOINTS, rotor_angles_rad)):
            for j, q in zip(joints, values, strict=True):
                pb.resetJointState(self.body, j, q, 0.0, physicsClientId=self.client)

    def preload_springs(self, torques_nm: list[float]) -> None:
        """Wind the springs so that they carry these link torques (the arm's weight, as the
        controller's model computes it) at the current link angles."""
        q = [s[0] for s in self._state[:3]]
        self.reset(q, [q[i] + self._drives[i].twist(torques_nm[i]) for i in range(3)])

    def close(self) -> None:
        """Disconnect the physics client."""
        pb.disconnect(physicsClientId=self.client)

    # -- stepping --------------------------------------------------------------------------------
    def _read(self) -> tuple:
        return pb.getJointStates(self.body, self._joints, physicsClientId=self.client)

    def _positions6(self) -> list[float]:
        return [s[0] for s in self._state]

    def _arm_geometry(self) -> tuple:
        """(−ID(q, q̇, 0), the grip's translational Jacobian rows) at the current state: the
        links' gravity and Coriolis torques, and what maps a force at the grip to link torques."""
        cid, body, s = self.client, self.body, self._state
        q = [x[0] for x in s]
        bias = pb.calculateInverseDynamics(body, q, [x[1] for x in s], self._zero6,
                                           physicsClientId=cid)  # fmt: skip
        rows, _ = pb.calculateJacobian(
            body, GRIP_LINK, (0.0, 0.0, 0.0), q, self._zero6, self._zero6, physicsClientId=cid
        )
        return [-b for b in bias[:3]], rows

    def external_torque_nm(self, grip_force_n, geometry: tuple | None = None) -> list[float]:
        """τ_e: the torque on each link from outside its drive, gravity (and the Coriolis terms)
        plus the force at the grip through Jᵀ, with the :meth:`_arm_geometry` given (default:
        at the current state)."""
        (g0, g1, g2), (j0, j1, j2) = geometry or self._arm_geometry()
        f0, f1, f2 = grip_force_n
        return [
            j0[0] * f0 + j1[0] * f1 + j2[0] * f2 + g0,
            j0[1] * f0 + j1[1] * f1 + j2[1] * f2 + g1,
            j0[2] * f0 + j1[2] * f1 + j2[2] * f2 + g2,
        ]

    def _update_load_shares(self, grip_force_n) -> None:
        """The load shares of each link's friction bound (:meth:`LoadFriction.shares`, inlined),
        from the external torque at the start of the control period and the drive's torque of
        the last physics step, held through the period's steps. The arm's geometry (gravity
        torques, Jacobian) is refreshed every ``GEOMETRY_TICKS`` periods; the hand's force enters
        every period."""
        self._geometry_age -= 1
        if self._geometry_age <= 0:
            self._geometry = self._arm_geometry()
            self._geometry_age = GEOMETRY_TICKS
        e0, e1, e2 = self.external_torque_nm(grip_force_n, self._geometry)
        m0, m1, m2 = self._drive
        ke, km, kes, kms = self._load_terms
        self._shares = [
            (abs(ke * e0 - km * m0), abs(kes * e0 - kms * m0)),
            (abs(ke * e1 - km * m1), abs(kes * e1 - kms * m1)),
            (abs(ke * e2 - km * m2), abs(kes * e2 - kms * m2)),
        ]

    def advance(self, motor_torque_nm: list[float], grip_force_n: list[float]) -> None:
        """Hold the rotors' torques and the force at the grip for one control period: the
        friction bound set once, from its start (module docstring), the springs at every step."""
        body, cid, joints = self.body, self.client, self._joints
        c0, c1, c2 = self._c
        u0, u1, u2 = motor_torque_nm
        get, setm, push = pb.getJointStates, pb.setJointMotorControlArray, pb.applyExternalForce
        step = pb.stepSimulation
        torque, world = pb.TORQUE_CONTROL, pb.WORLD_FRAME
        grip_at = self._grip_position
        force = tuple(grip_force_n)
        stiction, exp = self._stiction, math.exp
        # limit_and_bias of each link's friction, inlined (2 M calls a session): the same
        # arithmetic in the same order, so the same bits (tests/test_realism.py checks it)
        (p0, e0, n0, f0, s0), (p1, e1, n1, f1, s1), (p2, e2, n2, f2, s2) = self._terms
        if self._load.active:
            self._update_load_shares(force)
        (a0, z0), (a1, z1), (a2, z2) = self._shares
        # DriveStiffness.torque inlined below T1 (where the drives spend most steps); above, the
        # method (the same arithmetic; tests/test_drive.py)
        (k0, x0, *_), (k1, x1, *_), (k2, x2, *_) = self._springs
        spring0, spring1, spring2 = (d.torque for d in self._drives)
        b0, b1, b2 = self._bias
        s = self._state
        if stiction:  # the bound at the period's start, held through its physics steps
            (_, v0, _, _), (_, v1, _, _), (_, v2, _, _) = s[:3]
            g = exp(-((v0 / s0) ** 2))
            hi, lo = p0 + e0 * g, n0 + f0 * g
            l0, b0 = (hi + lo) / 2 + a0 + g * z0, (hi - lo) / 2
            g = exp(-((v1 / s1) ** 2))
            hi, lo = p1 + e1 * g, n1 + f1 * g
            l1, b1 = (hi + lo) / 2 + a1 + g * z1, (hi - lo) / 2
            g = exp(-((v2 / s2) ** 2))
            hi, lo = p2 + e2 * g, n2 + f2 * g
            l2, b2 = (hi + lo) / 2 + a2 + g * z2, (hi - lo) / 2
            if [l0, l1, l2] != self._limits:
                self._set_limits([l0, l1, l2])
                self._limits = [l0, l1, l2]
        for _ in range(self._substeps):
            (q0, v0, _, _), (q1, v1, _, _), (q2, v2, _, _) = s[:3]
            (r0, rv0, _, _), (r1, rv1, _, _), (r2, rv2, _, _) = s[3:]
            d0, d1, d2 = r0 - q0, r1 - q1, r2 - q2
            t0 = (k0 * d0 if -x0 <= d0 <= x0 else spring0(d0)) + c0 * (rv0 - v0)
            t1 = (k1 * d1 if -x1 <= d1 <= x1 else spring1(d1)) + c1 * (rv1 - v1)
            t2 = (k2 * d2 if -x2 <= d2 <= x2 else spring2(d2)) + c2 * (rv2 - v2)
            setm(
                body,
                joints,
                torque,
                forces=(t0 - b0, t1 - b1, t2 - b2, u0 - t0, u1 - t1, u2 - t2),
                physicsClientId=cid,
            )
            push(body, GRIP_LINK, force, grip_at, world, physicsClientId=cid)
            step(physicsClientId=cid)
            s = get(body, joints, physicsClientId=cid)
        self._state = s
        self._bias = [b0, b1, b2]
        self._drive = (t0, t1, t2)
        self._grip = None

    # -- accessors (of the state at the current control tick) -------------------------------------
    @property
    def _grip_position(self) -> tuple:
        return self.grip_state()[0]

    def grip_state(self) -> tuple[tuple, tuple]:
        """The grip's position (m) and velocity (m/s) in the base frame."""
        if self._grip is None:
            ls = pb.getLinkState(
                self.body, GRIP_LINK, computeLinkVelocity=1, physicsClientId=self.client
            )
            self._grip = (ls[0], ls[6])
        return self._grip

    def link_angles_rad(self) -> list[float]:
        """The link joints' angles."""
        return [s[0] for s in self._state[:3]]

    def link_velocities_rad_per_s(self) -> list[float]:
        """The link joints' velocities."""
        return [s[1] for s in self._state[:3]]

    def motor_angles_rad(self) -> list[float]:
        """The rotors' angles on the link side, θ_m / N."""
        return [s[0] for s in self._state[3:]]

    def encoder_rad(self) -> list[float]:
        """What the controller sees: the rotors' angles floored to whole counts, link side."""
        s, (e0, e1, e2), floor = self._state, self._res, math.floor
        return [floor(s[3][0] / e0) * e0, floor(s[4][0] / e1) * e1, floor(s[5][0] / e2) * e2]

    def spring_torque_nm(self) -> list[float]:
        """The harmonic drives' torques τ(θ_m/N − q) + c (ω_m/N − q̇), on the links."""
        s, d, c = self._state, self._drives, self._c
        return [
            d[i].torque(s[3 + i][0] - s[i][0]) + c[i] * (s[3 + i][1] - s[i][1]) for i in range(3)
        ]

    def friction_torque_nm(self) -> list[float]:
        """The friction the plant applied on each link: velocity motor, bias and joint damping."""
        c, b = self.params.viscous_friction_nm_s_per_rad, self._bias
        return [self._state[i][3] - b[i] - c[i] * self._state[i][1] for i in range(3)]

    # -- the Plant interface (sims.plants.base) ---------------------------------------------------
    @property
    def encoder_resolution(self) -> tuple[float, ...]:
        """One count per joint on the link side (rad)."""
        return self._res

    def encoder_reading(self) -> list[float]:
        """The encoders, one per joint."""
        return self.encoder_rad()

    def truth(self) -> Truth:
        """Transmission torques, friction torques and (unquantised) motor angles, per joint:
        :meth:`spring_torque_nm`, :meth:`friction_torque_nm` and :meth:`motor_angles_rad`, in
        one pass over the state (the same arithmetic; it runs every tick)."""
        (
            (q0, w0, _, m0),
            (q1, w1, _, m1),
            (q2, w2, _, m2),
            (r0, v0, _, _),
            (r1, v1, _, _),
            (r2, v2, _, _),
        ) = self._state
        k0, k1, k2 = (d.torque for d in self._drives)
        c0, c1, c2 = self._c
        d0, d1, d2 = self.params.viscous_friction_nm_s_per_rad
        b0, b1, b2 = self._bias
        return Truth(
            [
                k0(r0 - q0) + c0 * (v0 - w0),
                k1(r1 - q1) + c1 * (v1 - w1),
                k2(r2 - q2) + c2 * (v2 - w2),
            ],
            [m0 - b0 - d0 * w0, m1 - b1 - d1 * w1, m2 - b2 - d2 * w2],
            [r0, r1, r2],
        )

    def friction_laws(self) -> tuple[FrictionLaw, ...]:
        """The kinetic part of the plant's true friction (eq. 1), as
        :meth:`SetupBParams.friction_laws`."""
        return self.params.friction_laws()

    def apply(self, actuation: list[float], grip_force_n: list[float]) -> list[float]:
        """Advance one control period with these rotor torque commands (applied after the
        actuation delay) and this force at the grip; returns the torques applied."""
        applied = self._delay(actuation)
        self.advance(applied, grip_force_n)
        return applied
