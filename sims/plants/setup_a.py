"""Setup A (Sec. 2, Fig. 2): a servomotor driving a ball-screw end-effector through a timing belt.

Two bodies on prismatic joints in PyBullet (``setup_a.urdf`` in ``models/``): the motor side (the
rotor's inertia reflected through the screw, m = J (2π/lead)²) and the end-effector (carriage, nut,
screw, sensor and grip). The belt is a spring-damper between them, applied every physics step.
Friction sits on the end-effector side and is realised by the engine (:mod:`sims.plants.friction`):
a velocity motor held at 0 whose force limit follows the Stribeck curve from the breakaway level
to the Coulomb level, a bias force that makes the levels differ per direction (F_p ≠ F_n, Fig. 4a),
and the joint damping c (the straight Φ of Fig. 4a). The stage is horizontal: gravity acts across
the screw. The actuator's force reaches the motor ``actuation_delay_ticks`` control periods after
the controller computed it (servo amplifier and bus).

Positions are along the stage in m (positive: away from the motor), forces in N.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from importlib import resources

import pybullet as pb

from sims.checks import require_positive
from sims.compensator import FrictionLaw
from sims.plants.base import ActuationDelay, Truth
from sims.plants.friction import AxisFriction, check_stiction

MOTOR_JOINT = 0
END_EFFECTOR_JOINT = 1
#: Standard gravity (m/s²). The stage is horizontal: gravity acts across the screw, so neither
#: axis sees it (it is not a config key; Setup B's, which the arm does see, is).
STANDARD_GRAVITY_M_PER_S2 = 9.81


@dataclass(frozen=True)
class SetupAParams:
    """Physical parameters of Setup A; every field's unit is in its name (see the config)."""

    motor_rotor_inertia_kg_m2: float
    screw_lead_m: float
    encoder_counts_per_rev: int
    end_effector_mass_kg: float
    belt_stiffness_n_per_m: float
    belt_damping_ratio: float
    friction_positive_n: float
    friction_negative_n: float
    static_friction_positive_n: float
    static_friction_negative_n: float
    stribeck_velocity_m_per_s: float
    viscous_friction_n_s_per_m: float
    actuation_delay_ticks: int
    control_period_s: float
    physics_substeps: int

    def __post_init__(self) -> None:
        positive = (
            "motor_rotor_inertia_kg_m2",
            "screw_lead_m",
            "encoder_counts_per_rev",
            "end_effector_mass_kg",
            "belt_stiffness_n_per_m",
            "control_period_s",
            "physics_substeps",
        )
        require_positive("setup_a.plant", self, positive)
        nonnegative = (
            "belt_damping_ratio",
            "friction_positive_n",
            "friction_negative_n",
            "static_friction_positive_n",
            "static_friction_negative_n",
            "stribeck_velocity_m_per_s",
            "viscous_friction_n_s_per_m",
            "actuation_delay_ticks",
        )
        require_positive("setup_a.plant", self, nonnegative, zero_ok=True)
        for direction in ("positive", "negative"):
            check_stiction(
                "setup_a.plant",
                f"static_friction_{direction}_n",
                getattr(self, f"static_friction_{direction}_n"),
                f"friction_{direction}_n",
                getattr(self, f"friction_{direction}_n"),
                "stribeck_velocity_m_per_s",
                self.stribeck_velocity_m_per_s,
            )

    @property
    def motor_mass_kg(self) -> float:
        """The rotor's inertia reflected through the screw: J (2π/lead)²."""
        return self.motor_rotor_inertia_kg_m2 * (2 * math.pi / self.screw_lead_m) ** 2

    @property
    def encoder_resolution_m(self) -> float:
        """One encoder count at the end-effector: lead / counts (5 µm, Sec. 2.1)."""
        return self.screw_lead_m / self.encoder_counts_per_rev

    def axis_friction(self) -> AxisFriction:
        """The end-effector's friction as the plant applies it (:mod:`sims.plants.friction`)."""
        return AxisFriction(
            self.friction_positive_n,
            self.friction_negative_n,
            self.static_friction_positive_n,
            self.static_friction_negative_n,
            self.stribeck_velocity_m_per_s,
            self.viscous_friction_n_s_per_m,
        )

    @property
    def reduced_mass_kg(self) -> float:
        """μ = m_m m_e / (m_m + m_e), the mass of the belt mode."""
        mm, me = self.motor_mass_kg, self.end_effector_mass_kg
        return mm * me / (mm + me)

    @property
    def belt_damping_n_s_per_m(self) -> float:
        """c_b = 2 ζ sqrt(K_b μ): the damping that gives the belt mode the ratio ζ."""
        return (
            2
            * self.belt_damping_ratio
            * math.sqrt(self.belt_stiffness_n_per_m * self.reduced_mass_kg)
        )

    @property
    def belt_mode_hz(self) -> float:
        """The free two-mass belt mode, (1/2π) sqrt(K_b (1/m_m + 1/m_e))."""
        return math.sqrt(self.belt_stiffness_n_per_m / self.reduced_mass_kg) / (2 * math.pi)

    @property
    def physics_time_step_s(self) -> float:
        """The PyBullet step: the control period over the number of substeps."""
        return self.control_period_s / self.physics_substeps

    def friction_laws(self) -> tuple[FrictionLaw]:
        """F_p, F_n and the straight Φ(v) = c v of the end-effector (eq. 1), seen from the
        actuator: the kinetic part of the plant's true friction."""
        return (self.axis_friction().law(),)


class SetupA:
    """Setup A in its own PyBullet client (DIRECT mode).

    Parameters
    ----------
    params
        The plant's physical parameters.
    extra_end_effector_mass_kg
        Mass rigidly attached to the end-effector, e.g. the experimenter's hand.
    """

    engine = "pybullet"
    n_joints = 1

    def __init__(self, params: SetupAParams, extra_end_effector_mass_kg: float = 0.0) -> None:
        self.params = params
        self.client = pb.connect(pb.DIRECT)
        cid = self.client
        urdf = resources.files("sims.plants") / "models" / "setup_a.urdf"
        with resources.as_file(urdf) as path:
            self.body = pb.loadURDF(
                str(path),
                useFixedBase=True,
                flags=pb.URDF_USE_INERTIA_FROM_FILE,
                physicsClientId=cid,
            )
        pb.setTimeStep(params.physics_time_step_s, physicsClientId=cid)
        # The stage frame: x along the screw, z up; the weight acts across the screw.
        pb.setGravity(0.0, 0.0, -STANDARD_GRAVITY_M_PER_S2, physicsClientId=cid)
        self.end_effector_mass_kg = params.end_effector_mass_kg + extra_end_effector_mass_kg
        for joint, mass in (
            (MOTOR_JOINT, params.motor_mass_kg),
            (END_EFFECTOR_JOINT, self.end_effector_mass_kg),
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
        # The motor side is torque driven: its default velocity motor is switched off.
        pb.setJointMotorControl2(
            self.body, MOTOR_JOINT, pb.VELOCITY_CONTROL, force=0.0, physicsClientId=cid
        )
        self._kb = params.belt_stiffness_n_per_m
        self._cb = params.belt_damping_n_s_per_m
        self._res = params.encoder_resolution_m
        self._joints = [MOTOR_JOINT, END_EFFECTOR_JOINT]
        self._substeps = params.physics_substeps
        self._delay = ActuationDelay(params.actuation_delay_ticks)
        self.set_friction(params.axis_friction())
        self._state = self._read()

    # -- configuration -----------------------------------------------------------------------
    def set_friction(self, friction: AxisFriction) -> None:
        """The end-effector's friction from now on (the viscous part stays the configured one)."""
        self._friction = friction
        self._terms = friction.terms()
        self._stiction = friction.has_stiction
        self._limit, self._bias = friction.limit_and_bias(0.0)
        self._set_limit(self._limit)

    def set_coulomb_friction(self, coulomb_n: float) -> None:
        """Symmetric Coulomb friction at ``coulomb_n``, with no stiction (for tests)."""
        level, c = coulomb_n, self.params.viscous_friction_n_s_per_m
        self.set_friction(AxisFriction(level, level, level, level, 0.0, c))

    def _set_limit(self, limit: float) -> None:
        """The velocity motor held at 0 with this force limit."""
        pb.setJointMotorControl2(
            self.body,
            END_EFFECTOR_JOINT,
            pb.VELOCITY_CONTROL,
            targetVelocity=0.0,
            force=limit,
            physicsClientId=self.client,
        )

    def reset(self, motor_position_m: float = 0.0, end_effector_position_m: float = 0.0) -> None:
        """Place both bodies at rest."""
        for joint, x in (
            (MOTOR_JOINT, motor_position_m),
            (END_EFFECTOR_JOINT, end_effector_position_m),
        ):
            pb.resetJointState(self.body, joint, x, 0.0, physicsClientId=self.client)
        self._state = self._read()
        self._delay.clear()

    def close(self) -> None:
        """Disconnect the physics client."""
        pb.disconnect(physicsClientId=self.client)

    # -- stepping ------------------------------------------------------------------------------
    def _read(self) -> tuple:
        return pb.getJointStates(self.body, self._joints, physicsClientId=self.client)

    def advance(self, actuator_force_n: float, end_effector_force_n: float) -> None:
        """Hold both forces for one control period (zero-order hold), the belt updated each step.

        ``actuator_force_n`` acts on the motor side, ``end_effector_force_n`` (e.g. the hand's) on
        the end-effector.
        """
        body, cid, joints = self.body, self.client, self._joints
        kb, cb = self._kb, self._cb
        get, setm, step, torque = (
            pb.getJointStates,
            pb.setJointMotorControlArray,
            pb.stepSimulation,
            pb.TORQUE_CONTROL,
        )
        stiction, bias, last, exp = self._stiction, self._bias, self._limit, math.exp
        # AxisFriction.limit_and_bias inlined: the same arithmetic in the same order, so the
        # same bits (tests/test_realism.py checks it)
        fp0, rise_p, fn0, rise_n, vs = self._terms
        s = self._state
        for _ in range(self._substeps):
            (xm, vm, _, _), (xe, ve, _, _) = s
            if stiction:
                g = exp(-((ve / vs) ** 2))
                hi, lo = fp0 + rise_p * g, fn0 + rise_n * g
                limit, bias = (hi + lo) / 2, (hi - lo) / 2
                if limit != last:
                    self._set_limit(limit)
                    last = limit
            belt = kb * (xm - xe) + cb * (vm - ve)
            setm(
                body,
                joints,
                torque,
                forces=(actuator_force_n - belt, belt + end_effector_force_n - bias),
                physicsClientId=cid,
            )
            step(physicsClientId=cid)
            s = get(body, joints, physicsClientId=cid)
        self._state = s
        self._bias = bias
        self._limit = last

    # -- accessors (of the state at the current control tick) -----------------------------------
    def motor_position_m(self) -> float:
        """The motor side's position (the rotor angle in stage units)."""
        return self._state[0][0]

    def motor_velocity_m_per_s(self) -> float:
        """The motor side's velocity."""
        return self._state[0][1]

    def encoder_m(self) -> float:
        """What the controller sees: the motor position quantised to whole counts (floor)."""
        return math.floor(self._state[0][0] / self._res) * self._res

    def end_effector_position_m(self) -> float:
        """The end-effector's position."""
        return self._state[1][0]

    def end_effector_velocity_m_per_s(self) -> float:
        """The end-effector's velocity."""
        return self._state[1][1]

    def belt_force_n(self) -> float:
        """The belt's tension, K_b (x_m − x_e) + c_b (v_m − v_e), positive pulling the carriage."""
        (xm, vm, _, _), (xe, ve, _, _) = self._state
        return self._kb * (xm - xe) + self._cb * (vm - ve)

    def friction_force_n(self) -> float:
        """The friction the plant applied on the end-effector during the last step, positive
        along +x: the velocity motor's force, the bias −β and the joint damping −c v."""
        _, ve, _, motor = self._state[1]
        return motor - self._bias - self.params.viscous_friction_n_s_per_m * ve

    # -- the Plant interface (sims.plants.base) ---------------------------------------------------
    n_axes = 1

    @property
    def encoder_resolution(self) -> tuple[float]:
        """One count at the end-effector (m)."""
        return (self._res,)

    def encoder_reading(self) -> list[float]:
        """The encoder, as a one-joint list."""
        return [self.encoder_m()]

    def grip_state(self) -> tuple[list[float], list[float]]:
        """The grip's (end-effector's) position and velocity along the stage."""
        s = self._state[1]
        return [s[0]], [s[1]]

    def truth(self) -> Truth:
        """Belt force, friction force and (unquantised) motor position."""
        return Truth([self.belt_force_n()], [self.friction_force_n()], [self.motor_position_m()])

    def friction_laws(self) -> tuple[FrictionLaw]:
        """The kinetic part of the plant's true friction (eq. 1), as
        :meth:`SetupAParams.friction_laws`."""
        return self.params.friction_laws()

    def apply(self, actuation: list[float], grip_force_n: list[float]) -> list[float]:
        """Advance one control period with this actuator command (applied after the actuation
        delay) and this force at the grip; returns the actuator force applied."""
        applied = self._delay(actuation)
        self.advance(applied[0], grip_force_n[0])
        return applied
