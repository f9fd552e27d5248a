# A smoke run of the whole DAG for CI: few cycles, everything else as the default; its outputs go
# to results-smoke/, never over the committed full run in results/.
results_dir: results-smoke
experiment:
  n_cycles: 3
sec6:
  n_movements: 2
figures:
  fig06_first_window: 2
  fig08_first_window: 4
  sec6_movement: 1
engines:
  seeds: [0, 1]       # two seeds: the engines study's whole path (a paired test needs two)
panel:
  members: 2          # member 0 and one drawn member: the panel's whole path, at a smoke run's cost
  pilot_members: 2    # the two are the pilot
guidelines:           # the guidelines' whole path on the two members, two values an axis
  members: 2
  saw_members: 2
  sec5_cycles: 2
  grids:
    stiffness_ratio: [0.7, 1.1]
    dither_ratio: [0.0, 1.0]
    alpha_per_s: [0.0, 20.0]
    dither_frequency_hz: [1.0, 15.0]
    velocity_threshold_factor: [0.25, 1.0]
    alpha_high_per_s: [50.0, 500.0]
  panel_grids:
    stiffness_ratio: [0.7, 1.1]
    dither_ratio: [0.0, 1.0]
    alpha_per_s: [0.0, 20.0]
    dither_frequency_hz: [1.0, 15.0]
    velocity_threshold_factor: [0.25, 1.0]
    alpha_high_per_s: [50.0, 500.0]
convergence:          # the convergence study's whole path: two steps, two seeds, two cases, one cycle
  substeps: [2, 4]
  seeds: 2
  follow_up_seeds: 3  # the second stage's path: one more seed of A's C at both steps
  follow_ups: [A/sec5/C/2]
  confirmations: [A/sec5/C/2]  # the third stage's path: two fresh seeds of A's C at both steps
  confirm_seeds: 5
  finer: [A/sec5/NC/8]  # the finer reference's path: A's NC at 8 substeps over 3 seeds, its reference
  sec5_cycles: 1
  cases: [NC, C]
  sec6_cases: [alpha_N]
  force_tolerance_n: 0.1
  travel_tolerance_m: 1.0e-5
  velocity_tolerance_m_per_s: 2.0e-5
  confidence: 0.95
