"""Setup B's physical parameters (:class:`SetupBParams`), checked where they are made: the arm's
joints, harmonic drives, rotors, encoders and friction, one entry per joint (S, L, U)."""

from __future__ import annotations

import math
from dataclasses import dataclass

from sims.checks import require_positive
from sims.config import ConfigError
from sims.friction_law import FrictionLaw
from sims.plants.friction import AxisFriction, LoadFriction, check_stiction
from sims.plants.harmonic_drive import DriveStiffness

__all__ = ["SetupBParams"]


#: The parameters that must be > 0, and those that may also be 0.
_POSITIVE = (
    "reduction",
    "joint_stiffness_nm_per_rad",
    "joint_stiffness_k2_nm_per_rad",
    "joint_stiffness_k3_nm_per_rad",
    "drive_torque_t1_nm",
    "drive_torque_t2_nm",
    "motor_peak_torque_nm",
    "rotor_inertia_kg_m2",
    "encoder_counts_per_rev",
    "solver_inner_iterations",
    "control_period_s",
    "physics_substeps",
)
_NONNEGATIVE = (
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
)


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
    motor_peak_torque_nm: tuple[float, float, float]
    gravity_m_per_s2: float
    solver_inner_iterations: int
    constraint_solver: str
    control_period_s: float
    physics_substeps: int

    def __post_init__(self) -> None:
        require_positive("setup_b.plant", self, _POSITIVE)
        require_positive("setup_b.plant", self, _NONNEGATIVE, zero_ok=True)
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
    def peak_torque_nm(self) -> tuple[float, ...]:
        """Each motor's peak torque at its link: N T_peak (the actuators' limits, link side)."""
        return tuple(n * t for n, t in zip(self.reduction, self.motor_peak_torque_nm, strict=True))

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
        """The physics step: the control period over the number of substeps."""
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
        """Each harmonic drive's three-line stiffness (:mod:`sims.plants.harmonic_drive`)."""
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
