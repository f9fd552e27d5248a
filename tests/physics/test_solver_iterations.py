"""Setup B's friction motors and Bullet's iterative solver: an arm stuck by friction must not
move (exact sticking, the analytic answer), and how far it creeps depends on the solver's inner
iterations and the physics step (docs/model.md, "The physics step": the cause found for case C's
step dependence)."""

import pytest

from sims.config import load
from sims.params import plant_params
from sims.plants.setup_b import SetupB

#: Each link's Coulomb level (N m) and the rotor torque held (N m): the spring's overshoot under
#: the held torque is below twice it, 16 < 20 N m, so the links must stay stuck.
FRICTION_NM, TORQUE_NM = 20.0, 8.0


def _drift_counts(iterations: int, substeps: int, solver: str = "gauss_seidel") -> list[float]:
    """Each link's drift over 1 s (encoder counts) with the rotors driven inside the bounds."""
    cfg = load(
        None,
        [
            f"setup_b.plant.solver_inner_iterations={iterations}",
            f"setup_b.plant.constraint_solver={solver}",
            f"setup_b.plant.physics_substeps={substeps}",
            "setup_b.plant.gravity_m_per_s2=0",
        ],
    )
    params = plant_params(cfg, "B")
    plant = SetupB(params)
    try:
        plant.reset((0.0, 0.8, 1.5))
        plant.set_coulomb_friction([FRICTION_NM] * 3)
        start = list(plant.link_angles_rad())
        for _ in range(1000):
            plant.advance([TORQUE_NM, -TORQUE_NM, TORQUE_NM], [0.0, 0.0, 0.0])
        end = plant.link_angles_rad()
    finally:
        plant.close()
    return [
        abs(b - a) / r for a, b, r in zip(start, end, params.encoder_resolution_rad, strict=True)
    ]


@pytest.mark.parametrize("substeps", [4, 16])
def test_a_stuck_arm_stays_stuck_with_the_configured_solver(substeps):
    """Measured 2026-12-20: with Gauss-Seidel sweeps no drift at all from 20 iterations (15
    leave 1e-4 count/s); the direct solve none at any."""
    plant = load()["setup_b"]["plant"]
    iterations, solver = plant["solver_inner_iterations"], plant["constraint_solver"]
    assert iterations >= 20
    assert max(_drift_counts(iterations, substeps, solver)) < 1e-3


@pytest.mark.parametrize("iterations", [1, 10])
def test_the_direct_solve_holds_a_stuck_arm_whatever_the_iterations(iterations):
    """Bullet's Dantzig solve of the friction motors' boxed LCP is exact where the sweeps leave
    a residual: the arm that 10 sweeps let creep 0.1 count/s (below) does not move (measured
    2026-12-21: 2e-13 counts/s at 1, 10 and 50)."""
    assert max(_drift_counts(iterations, 4, "dantzig")) < 1e-6


def test_ten_solver_iterations_let_a_stuck_arm_creep_in_proportion_to_the_step():
    """Measured 2026-12-20: joint 1 drifts 0.10 count/s at 4 substeps and 0.025 at 16 with the
    config's 10 iterations: the Gauss-Seidel residual of the three coupled friction motors,
    an error of the solver that a smaller step shrinks but does not remove."""
    coarse, fine = _drift_counts(10, 4), _drift_counts(10, 16)
    assert coarse[1] > 0.05 and fine[1] < coarse[1] / 2
