# The full reproduction. Every number has its unit in its key and its source beside it; the
# schema (workflow/schemas/config.schema.yaml) describes every key. "Chosen" marks a value that
# the paper does not give, with the reason for it. The plants', the sensor's, the experimenter's
# values and the panel's ranges say their kind first, in brackets: [paper] the paper gives it,
# [measured] measured on hardware or people, [datasheet] a catalogue or datasheet, [model's
# example] a model's example values (no measurement found), [constant] a physical constant,
# [chosen] chosen, with the reason. README.md's parameter table is made from these lines.

results_dir: results        # the committed full run (the smoke run writes to results-smoke/)
regenerate: []               # study outcomes made again even when current: all, a study's name or an id (--config 'regenerate=[panel]')
seeds: [0]                    # one session per case: 30 cycles give the paper's n = 30 windows a direction
cases: [NC, C, CD, P, PD]     # Sec. 5
sec6_cases: [alpha_N, alpha_H, algFC2]  # Sec. 6.2
baseline_cases: [CV, LuGre, DOB]  # chosen: the field's compensators (docs/baselines.md), run beside the five and compared with PD, in the paper-style run and on every panel member
control_period_s: 0.001       # T, Sec. 5 ("T = 0.001 s")
engine: pybullet              # chosen: the engine every committed result but the engines study ran on (mujoco: docs/engines.md)

experiment:
  n_cycles: 30                # Sec. 5.1: 30 cycles of square-wave-like motion
  window_s: 1.5               # Sec. 5.1: peaks over constant 1.5 s intervals (one metronome beat)

sec6:
  n_movements: 10             # chosen: ten movements a run, alternating directions, so that the figures are statistics
  movement_period_s: 5.0      # chosen: a 0.6 s movement and a hold of about 4 s, long enough to see whether the device comes to rest
  rest_window_s: 0.5          # chosen: "at rest" = no encoder count change for 0.5 s
  rest_band_m: 1.0e-5         # chosen: the end-effector "at rest" within 10 µm (two counts of Setup A), far below what a person sees
  hold:
    relax_after_s: 0.3        # [chosen] about a reaction time after the movement's planned end
    stiffness_n_per_m: 100.0  # [measured] Mussa-Ivaldi 1985, Tsuji 1995: a relaxed arm sits at the bottom of the 100–1000 N/m range
    damping_n_s_per_m: 5.0    # [measured] Tsuji 1995: the bottom of the 5–50 N s/m range

identification:
  frequencies_hz: [0.5, 1.0, 2.0, 4.0]   # chosen: four speeds an octave apart, as the several frequencies of ref. [10]
  cycles: 4                              # chosen: the first cycle is a transient and dropped; three pairs a direction remain
  peak_window_s: 0.02                    # chosen: the encoder's velocity over 20 ms (4 counts at 1 cm/s on Setup A)
  max_tracking_ratio: 3.0                # chosen: the loop tracks when its peak velocity is within 3 × the command's; the reference devices' peak at ≤ 1.8 × (stick-slip at 0.5 Hz), a loop oscillating at a drive mode at 7–58 × (member 1 of the panel's first design)
  velocity_gain_halvings: 3              # chosen: as an engineer would, halve the velocity gain of a joint whose loop does not track, up to 3 times (to 1/8)
  ramp:
    rate_a_n_per_s: 10.0                 # chosen: slow against the belt mode; breakaway within about 4 s
    rate_b_nm_per_s: 2.0                 # chosen: likewise for joint 0 of Setup B
    max_duration_s: 20.0                 # chosen: a bound on the ramp test
  setup_a:
    amplitude: 0.02                      # (m) chosen: a limited range, as [10]; peak speeds 0.06–0.5 m/s
    position_gain: 1.0e+4                # (N/m) chosen: the stiffest tracking that the velocity gain below leaves stable
    velocity_gain: 100.0                 # (N s/m) chosen: with the 1-tick actuation delay (1.5 ms with the hold) the velocity feedback lags 112° at the 207 Hz belt mode, a negative damping 0.37 k_d that the belt's own 78 N s/m must exceed (k_d < 200); 500 destabilised it
  setup_b:
    amplitude: [0.05, 0.05, 0.05]        # (rad) chosen: a limited range; peak speeds 0.16–1.3 rad/s
    position_gain: 500.0                 # (N m/rad) chosen: as stiff as the velocity gain below allows
    velocity_gain: 5.0                   # (N m s/rad) chosen: as Setup A's, the drives' own damping (≈ 3 N m s/rad for joint 0) must exceed the lagging velocity feedback's negative damping at the 113–220 Hz joint modes; 50 destabilised them

figures:
  fig06_first_window: 30      # chosen: Fig. 6's "typical cycle" is the one starting at beat 30, mid-session
  fig08_first_window: 60      # chosen: Fig. 8's square starting at beat 60, mid-session
  sec6_movement: 4            # chosen: Figs. 10 and 11 show the fifth movement and its hold

setup_a:
  plant:
    motor_rotor_inertia_kg_m2: 2.0e-5    # [datasheet] 200 W AC servo rotors are 0.14–0.26e-4 kg m² (servo catalogues); mid-range
    screw_lead_m: 0.02                   # [paper] Sec. 2.1
    encoder_counts_per_rev: 4000         # [paper] Sec. 2.1 (5 µm a count through the 20 mm lead)
    end_effector_mass_kg: 2.0            # [chosen] carriage 1.2 kg, nut and screw reflected 0.4 kg, sensor and grip 0.4 kg
    belt_stiffness_n_per_m: 1.7e+6        # [paper] Fig. 3(a)'s "no count below 6 N" admits 1.2e6–2.4e6 N/m; geometric midpoint
    belt_damping_ratio: 0.03             # [chosen] rubber timing belts damp their mode by a few %
    friction_positive_n: 35.0            # [chosen] tens of N for a 200 W ball-screw stage (docs/model.md); F_p > F_n as Fig. 4(a)
    friction_negative_n: 25.0            # [chosen] as above, asymmetric by ±5 N about 30 N
    static_friction_positive_n: 52.5     # [model's example] S_p = 1.5 F_p: the static/Coulomb ratio of Canudas de Wit et al. 1995 (IEEE TAC 40(3)) and Olsson et al. 1998; not a measurement of this stage (docs/model.md)
    static_friction_negative_n: 37.5     # [model's example] S_n = 1.5 F_n, as above
    stribeck_velocity_m_per_s: 0.001     # [model's example] v_s of the same sources (1 mm/s)
    viscous_friction_n_s_per_m: 50.0     # [chosen] Φ(v) = c v, straight as Fig. 4(a); 15 N at the hand's 0.3 m/s peak speed
    actuation_delay_ticks: 1             # [chosen] a servo amplifier and bus apply tick k's command from tick k + 1
    motor_peak_torque_nm: 1.91           # [datasheet] Yaskawa Σ-II 200 W servomotors (SGMAH-02A, SGMPH-02A) with their SERVOPACK: instantaneous peak torque 1.91 N m (rated 0.637); 600 N at the screw through the 20 mm lead: the actuator delivers no more
    physics_substeps: 8                  # [chosen] 0.125 ms PyBullet steps: the coarsest step at which every statistic of the convergence study agrees with the finest and every finer step agrees too (results/tables/convergence_steps.csv, 2026-12-21, with the compensator's exact hold); at 4, P's −x peak is 0.15 N high (first order, over the 0.1 N tolerance) and algFC2's hold velocity 2.4 % low (docs/model.md, "The physics step"; the study made again at this step (2026-12-22) refuses it — CD's +x peak 6.5 N high, confirmed on fresh seeds — and picks 16, the step A moves to next)
  compensator:
    stiffness_n_per_m: 1.2e+6             # K, Sec. 5.1
    alpha_per_s: 20.0                    # α, Sec. 5.1
    dither_ratio: 1.0                    # R_d, Sec. 5.1
    dither_frequency_rad_per_s: 94.24777960769379  # Ω_d = 15 × 2π rad/s, Sec. 5.1
    friction_source: identified          # F_p, F_n, Φ given to the compensator: identified (Sec. 2.3) or the plant's truth
  sec6:
    alpha_nominal_per_s: 20.0            # α_N, Sec. 6.2
    alpha_high_per_s: 500.0              # α_H, Sec. 6.2
    rate_w: 0.01                         # R_W, Sec. 6.2
    velocity_threshold_m_per_s: 0.01     # V_W, Sec. 6.2
    dither_ratio: 0.5                    # R_d, Sec. 6.2
  experiment:
    stroke_m: 0.10                       # chosen: the markers' distance, a comfortable stroke for a seated experimenter

setup_b:
  plant:
    reduction: [100, 224, 120]                 # [paper] Sec. 2.1: harmonic drives of joints 0, 1, 2
    rotor_inertia_kg_m2: 4.0e-6                # [datasheet] 80 W AC servo rotors are a few 1e-6 kg m² (catalogue range 3–7e-6)
    encoder_counts_per_rev: 65536              # [paper] Sec. 2.1
    joint_stiffness_nm_per_rad: [6.7e+4, 6.7e+4, 6.7e+4]  # [datasheet] K1 (below T1): Harmonic Drive's catalogue value for size 32 at ratio ≥ 80, as its manuals' worked torsion example gives it (datasheet; CHA/LynxDrive manuals, "Calculation of the torsion angle"). Size 32 chosen because the paper set its K = 5e4 "along similar guidelines" as Sec. 5.1's, close to the elasticity seen in Fig. 3 (b) (joint 0's presliding, below T1): 32's K1 is the catalogue value nearest it (CSF-25: 3.1e4, CSF-20: 1.6e4 at ratio 100), K/K1 = 0.75 as Setup A's K/K_b = 0.71. The HP3J's gear sizes are not in the sources at hand (docs/model.md)
    joint_stiffness_k2_nm_per_rad: [1.1e+5, 1.1e+5, 1.1e+5]  # [datasheet] K2 (T1 to T2): the same example (datasheet)
    joint_stiffness_k3_nm_per_rad: [1.2e+5, 1.2e+5, 1.2e+5]  # [datasheet] K3 (above T2): the same example (datasheet)
    drive_torque_t1_nm: [29.0, 29.0, 29.0]     # [datasheet] T1 of size 32: the same example, and the CSF/CSG catalogue's torsional-stiffness tables at ratios 30 and 50 (datasheet)
    drive_torque_t2_nm: [108.0, 108.0, 108.0]  # [datasheet] T2 of size 32, as T1 (datasheet)
    joint_damping_ratio: 0.03                  # [chosen] harmonic drives damp their joint mode by a few %
    friction_nm: [6.85, 9.56, 3.15]            # [paper] Sec. 5.2: F_p = F_n per joint
    static_friction_nm: [9.042, 12.6192, 4.158] # [measured] S = 1.32 F (the paper's Coulomb levels stay the Coulomb levels; the dimensionless ratio comes from a measured robot): the middle of the static/Coulomb ratios 1.22, 1.32, 1.54 of the Manutec r3's axes 4–6, identified on the robot at DLR (Modelica Standard Library, RobotR3; hardware). eRob80:50 M5 (below) gives 1.35
    stribeck_velocity_rad_per_s: 1.85          # [measured] v_s of the eRob80:100 strain-wave actuator's M5 fit (Passault, Rouxel et al. 2024, "Better Actuator Models", Rhoban/bam params/erob80_100/m5.json; hardware; ratio 100 as joint 0's). Its curve's exponent α = 3.0 sits on the fit's bound; this plant keeps the Gaussian (exponent 2) of Armstrong-Hélouvry et al. 1994
    load_friction_motor: 0.0014                # [measured] K_m (N m per N m of the drive's torque, at any speed): the same M5 fit (hardware)
    load_friction_external: 3.4e-6             # [measured] K_e (per N m of external torque, at any speed): the same fit (hardware)
    load_friction_motor_stribeck: 8.0e-5       # [measured] K_ms (per N m of the drive's torque, falling with speed as the breakaway rise): the same fit (hardware)
    load_friction_external_stribeck: 0.254     # [measured] K_es (per N m of external torque, falling with speed): the same fit (hardware): backdriven from outside, the static friction grows by a quarter of the external torque; eRob80:50's fit gives 0.085. Dimensionless shares carried to the HP3J's joints as they are
    actuation_delay_ticks: 1                   # [chosen] as Setup A's
    motor_peak_torque_nm: [0.764, 0.764, 0.764] # [datasheet] 80 W servos (Sec. 2.1) in Yaskawa's Σ-II series, whose sizes 30–750 W (SGMAH) are all rated at 3000 min⁻¹ with an instantaneous peak of 3 × the rated torque: 80 W / 314 rad/s = 0.255 N m rated, 0.764 N m peak (arithmetic on the datasheet's rule; no 80 W size is in the table); × the reduction at the link (76, 171, 92 N m)
    viscous_friction_nm_s_per_rad: [6.85, 9.56, 3.15]  # [chosen] a straight symmetric Φ equal to the Coulomb level at 1 rad/s
    gravity_m_per_s2: 9.81                     # [constant] standard gravity
    solver_inner_iterations: 50                # [chosen] Bullet's inner iterations for the three coupled friction motors: a held arm sticks exactly from 20 (10 let it creep 0.10 count/s, 15 1e-4: tests/physics/test_solver_iterations.py), and with 10 case C's −x peaks at 4 substeps were 93 N against 19 at 32 (the convergence study); 50 gives 2.5× that margin, and with it the 4-substep C −x agrees with 32's over 32 seeds (docs/model.md, "The physics step"); it costs a Setup B session about 17 % more CPU than 10
    constraint_solver: dantzig                 # [chosen] Bullet's direct solve of the friction motors' boxed LCP (CONSTRAINT_SOLVER_LCP_DANTZIG): a held arm sticks exactly at any iterations (tests/physics/test_solver_iterations.py), CD's sessions equal the 50 sweeps' to 5e-11 N (seeds 0–7, 4 substeps), and a Setup B session costs 0.80 of the sweeps' wall time (docs/performance.md); the sweeps (solver_inner_iterations) stay its fallback
    physics_substeps: 4                        # [chosen] 0.25 ms PyBullet steps: the coarsest step at which every statistic of the convergence study agrees with the finest and every finer step agrees too (results/tables/convergence_steps.csv, 2026-12-21): at 8 CD's −x peak was 1.2 N high over 32 seeds, not confirmed on 32 fresh ones (+0.6 N [−0.1, 1.3]); pooled over 64 seeds CD −x is 0.7–0.9 N high at 4 and 8, which the rule does not resolve (docs/model.md, "The physics step")
  compensator:
    stiffness_nm_per_rad: 5.0e+4               # K, Sec. 5.2
    alpha_per_s: 20.0                          # α, Sec. 5.2
    dither_ratio: 0.3                          # R_d, Sec. 5.2
    dither_frequency_rad_per_s: 94.24777960769379  # Ω_d = 30π rad/s, Sec. 5.2
    friction_source: identified                # F_p, F_n, Φ given to the compensator: identified (Sec. 2.3) or the plant's truth
  sec6:
    alpha_nominal_per_s: 20.0                  # α_N, Sec. 6.2
    alpha_high_per_s: 500.0                    # α_H, Sec. 6.2
    rate_w: 0.01                               # R_W, Sec. 6.2
    velocity_threshold_rad_per_s: 0.005        # V_W, Sec. 6.2
    dither_ratio: 0.2                          # R_d, Sec. 6.2
    points_m: [[0.40, -0.05, 0.30], [0.40, 0.05, 0.30]]  # chosen: 0.10 m across the front, mostly a rotation of joint 0
    lock_stiffness_nm_per_rad: 5000.0          # chosen: a stiff local angle controller (motor side): 1 count of joint 1 ≈ 2 mN m
    lock_damping_nm_s_per_rad: 20.0            # chosen: damps the locked joints' drive modes
  experiment:
    square_side_m: 0.10                        # chosen: as Setup A's stroke
    first_corner_m: [0.35, -0.05, 0.30]        # chosen: in front of the arm, 3 cm below the shoulder, well inside the 0.53 m reach
    initial_guess_rad: [0.0, 0.8, 1.5]         # chosen: elbow up, the HP3J's usual working posture (seeds the IK)
  controller:
    gravity_model_mass_error: 0.05             # [chosen] a CAD or catalogue mass model of a cast arm is good to about 5 %; the model heavier

force_sensor:                            # the NITTA IFS-50M31A25-I25 of both setups (Sec. 2.1); no datasheet in the sources at hand
  noise_sd_n: 0.1                        # [chosen] ~1/2500 of a ~250 N range, the resolution class of strain-gauge 6-axis sensors of this size
  bandwidth_hz: 500.0                    # [chosen] first-order anti-aliasing at the Nyquist frequency of the 1 kHz sampling
  range_n: 250.0                         # [chosen] the rated range per axis that the noise figure above assumes (~250 N, the class of 6-axis sensors of this size); no datasheet at hand. A reading beyond it reads the range and sets the axis' overload flag

baselines:                               # the field's compensators beside the paper's (cases CV, LuGre, DOB; sims.baselines; docs/baselines.md): one rule for every device
  velocity_filter_s: 0.01                # [chosen] τ_v: a 16 Hz cut-off, above a 0.667 Hz stroke's content, ten control periods averaged (a slide of one count per 10 ms reads as steady); CV's boundary layer is one count per τ_v
  lugre_damping: 0.0                     # [chosen] σ1 (N s/m, N m s/rad): the identification measures no presliding damping and the plants model none
  dob_bandwidth_period_product: 0.5      # [chosen] the DOB's g T at most 0.5 (g ≤ 500 rad/s at 1 kHz), well inside the sampled loop's π
  dob_count_share: 0.1                   # [chosen] one encoder count in one period moves the DOB's output by at most a tenth of the identified Coulomb level

hand:
  metronome_hz: 0.667                    # [paper] Sec. 5.1
  lead_in_s: 1.5                         # [chosen] one beat interval of rest before the first beat; not analysed
  movement_duration_s: 0.6               # [chosen] a brisk point-to-point stroke, well inside the 1.5 s beat (square-wave-like)
  movement_duration_cv: 0.1              # [chosen] movement durations vary by ~10 % from stroke to stroke
  asynchrony_mean_s: -0.042              # [measured] Bååth & Madison 2012 tapping data (30 subjects, rasmusab/bayes_timing; hardware, statistics derived): the median subject's mean asynchrony at 1200 and 1800 ms intervals (the metronome's 1500 ms lies between): the movement leads the beat
  asynchrony_sd_fraction: 0.055          # [measured] the same data: the median within-subject SD, 5.3 % (1200 ms) and 5.7 % (1800 ms) of the interval
  endpoint_sd_m: 0.001                   # [chosen] the marker is reached within about a millimetre
  hand_mass_kg: 1.0                      # [chosen] about 1 kg of hand and forearm moves rigidly with the grip
  stiffness_n_per_m: 1000.0              # [measured] Mussa-Ivaldi 1985, Tsuji 1995: endpoint stiffness 100–1000 N/m; a firm grasp, the top of the range (docs/model.md). Kept against the 66–247 N/m that Shadmehr & Mussa-Ivaldi 1994's joint impedance (a model's values for a relaxed arm) maps to: no measurement of a hand moving a gripped device is at hand, co-contraction and grasp force raise the endpoint stiffness (Takagi et al. 2020), and the relaxed-arm range is the hold's below
  damping_n_s_per_m: 50.0                # [measured] Tsuji 1995: endpoint damping 5–50 N s/m; the top of the range, as the stiffness (docs/model.md)
  correction_gain_n_per_m_s: 1000.0      # [chosen] B_h K_h / (m K_v) ≥ 5 for either device's inertia m (sims/experimenter.py)
  correction_leak_s: 0.1                 # [chosen] past the plan, the extra push is released within a reaction time
  stop_after_overload_s: 0.05            # [chosen] the stop a lab would use: the session ends, written up to then with the reason, once the force sensor has read beyond its range on an axis for 50 ms in all within stop_within_s (50 samples: noise beyond the range, a sample or two, does not stop a session; a device that keeps pushing or striking the hand beyond the sensor's rating does)
  stop_within_s: 0.5                     # [chosen] the stop's window: a third of a beat, so that a device chattering against the hand beyond the range within one movement is stopped as one that pushes steadily
  max_force_n: 386.0                     # [measured] the largest push or pull a person applies per axis: the highest mean of the maximal voluntary isometric strengths of 29 adult men over 120 one- and two-handed pushing, pulling and lifting tasks ("Maximum voluntary strengths of male adults in some lifting, pushing and pulling activities": means 74–386 N); the hand's force saturates there

engines:                                 # the paper-style run on each physics engine (sims.studies.engines; docs/engines.md; `snakemake engines`)
  seeds: [0, 1, 2, 3]                    # chosen: four session seeds a case and engine, paired across engines, the replicates of a test with the session as the unit (as the physics step's convergence table)

panel:                                   # the claims over simulated experimenters and devices (sims.studies.panel, analysis.studies.panel.verdicts; docs/panel.md)
  members: 48                            # chosen: M = 48 members, member 0 the configuration above (the paper-style run): the largest number the pilot's power table asks for, up to its cap max_members (tables/panel_power.csv: 3 claims need 21–26, 8 more than 48)
  pilot_members: 12                      # chosen: the pilot, members 0–11 (issue 16's panel, sized before any power estimate): its members and outcomes are kept as members grow; the members needed are the pilot's
  seed: 0                                # chosen: the panel's own seed (the pilot's optimised Latin hypercube; seed + 1 the rest's, sims.studies.panel); member k's sessions use seed k
  keep_logs: false                       # members' session logs removed once their claims are written (member 0's are the run above)
  compensator_stiffness: per_device      # chosen: each member's K set by the paper's procedure (Secs. 5.1, 5.2: K close to the elasticity of the device, read off its own presliding test), at the reference's ratio K/K_b (0.71 on A, 0.75 of K1 on B), so that the panel tests the paper's method on each device rather than one device's tuning on all; `paper` keeps the paper's K everywhere. Member 0 is the reference: its K is the paper's under either rule
  max_members: 48                        # chosen: the cap of the power table (tables/panel_power.csv): a claim needing more members than this to reach 80 % power at its own p threshold is reported as "> 48" (4 × the pilot)
  parameters:                            # each drawn uniformly on [low, high] (scale log: uniformly in its logarithm); sources:
    hand_stiffness_n_per_m: {low: 400.0, high: 1000.0, scale: log}    # [measured] Mussa-Ivaldi 1985, Tsuji 1995: 100–1000 N/m; a firm grasp of the grip, the upper part of the range, so that with the lowest damping and the highest correction gain below the hand keeps B_h K_h / (m K_v) ≥ 2 on Setup A (m ≈ 5 kg with the hand; sims/experimenter.py)
    hand_damping_n_s_per_m: {low: 25.0, high: 50.0, scale: log}       # [measured] Tsuji 1995: 5–50 N s/m; the upper part, for the same reasons
    movement_duration_s: {low: 0.5, high: 0.8}                         # [chosen] brisk point-to-point strokes well inside the 1.5 s beat (square-wave-like, Sec. 5.1)
    movement_duration_cv: {low: 0.05, high: 0.15}                      # [chosen] ±half the reference's 10 % stroke-to-stroke variation
    asynchrony_mean_s: {low: -0.065, high: -0.033}                     # [measured] Bååth & Madison 2012 (hardware): the subjects' interquartile range of mean asynchrony at 1200 and 1800 ms
    asynchrony_sd_fraction: {low: 0.04, high: 0.07}                    # [measured] the same data: the interquartile range of within-subject SD, about 4–7 % of the interval
    correction_gain_n_per_m_s: {low: 500.0, high: 1000.0, scale: log}  # [chosen] the reference's visual correction down to half of it (the reference's is the top: with this panel's softest hands a higher one leaves less than a margin of 2)
    hold_stiffness_n_per_m: {low: 100.0, high: 300.0, scale: log}      # [measured] Mussa-Ivaldi 1985, Tsuji 1995: a relaxed arm, the bottom of the 100–1000 N/m range
    hold_damping_n_s_per_m: {low: 5.0, high: 15.0, scale: log}         # [measured] Tsuji 1995: the bottom of the 5–50 N s/m range
    a_belt_stiffness_n_per_m: {low: 1.2e+6, high: 2.4e+6, scale: log} # [paper] Fig. 3(a)'s "no count below 6 N" admits 1.2e6–2.4e6 N/m (config above)
    a_belt_damping_ratio: {low: 0.01, high: 0.05}                      # [chosen] rubber timing belts damp their mode by a few %
    a_friction_positive_n: {low: 30.0, high: 40.0}                     # [chosen] ±5 N about the reference's 35 N (tens of N for a 200 W ball-screw stage; F_p > F_n as Fig. 4(a))
    a_friction_negative_n: {low: 20.0, high: 30.0}                     # [chosen] ±5 N about the reference's 25 N, so the asymmetry F_p − F_n ranges over 0–20 N
    a_rotor_inertia_kg_m2: {low: 1.4e-5, high: 2.6e-5}                 # [datasheet] 200 W AC servo rotors are 0.14–0.26e-4 kg m² (servo catalogues)
    b_friction_factor: {low: 0.8, high: 1.2}                           # [chosen] another unit of the arm; harmonic-drive friction varies by tens of % with unit, lubrication and temperature (no measurement in the sources at hand); Coulomb and viscous levels of Sec. 5.2 scaled together
    b_stiction_ratio: {low: 1.22, high: 1.54}                          # [measured] the Manutec r3's measured static/Coulomb ratios (hardware, config above); breakaway = ratio × the member's Coulomb levels
    b_stribeck_velocity_rad_per_s: {low: 0.1, high: 2.3, scale: log}   # [measured] measured on hardware: the Franka Panda's transition over ~0.1–0.2 rad/s (Gaz et al. 2019, derived) to the eRob fits' 0.35–2.26 rad/s
    b_load_friction_external_stribeck: {low: 0.085, high: 0.254}       # [measured] the two eRob80 M5 fits (hardware): K_es of eRob80:50 and eRob80:100
    b_rotor_inertia_kg_m2: {low: 3.0e-6, high: 7.0e-6}                 # [datasheet] catalogue range of 80 W AC servo rotors (config above)
    b_joint_stiffness_factor: {low: 0.46, high: 2.16, scale: log}      # [datasheet] a gear size either way: CSF-25's K1 at ratio 100 over size 32's (3.1e4 / 6.7e4, datasheet) and its inverse (chosen: the next size's K1 is not in the sources at hand); scales K1, K2 and K3 together
    b_joint_damping_ratio: {low: 0.01, high: 0.05}                     # [chosen] harmonic drives damp their joint mode by a few %
    a_stiction_ratio: {low: 1.2, high: 2.0}                            # [chosen] about the 1.5 of Canudas de Wit et al. 1995 and Olsson et al. 1998's example (no ball-screw measurement found); S/F of a few tenths above 1 to 2
    a_stribeck_velocity_factor: {low: 0.5, high: 2.0, scale: log}      # [chosen] half to twice the same sources' v_s (1 mm/s)
    actuation_delay_ticks: {low: 1, high: 2}                           # [chosen] one tick on every real servo axis; two where the amplifier's bus adds one
    sensor_noise_sd_n: {low: 0.05, high: 0.2, scale: log}              # [chosen] half to twice the reference's resolution class
    gravity_model_mass_error: {low: -0.05, high: 0.05}                 # [chosen] a CAD or catalogue mass model of a cast arm is good to about 5 %, either way

guidelines:                              # the paper's future work (sims.studies.guidelines, analysis.studies.guidelines.tables; docs/guidelines.md)
  members: 12                            # chosen: the curves run on the panel's pilot, members 0–11 (the maps on member 0 alone): 48 members would quadruple the 220 batches
  saw_members: 12                        # chosen: the saw comparison on the pilot's 12 members (about 1 min of sessions a member)
  sec5_cycles: 10                        # chosen: a sweep's Sec. 5 sessions are cut from 30 to 10 cycles (20 windows): a third of the cost; the saw comparison keeps 30
  grids:                                 # member 0's two-parameter maps (K/K_b × R_d, α × R_d) and one-parameter sweeps
    stiffness_ratio: [0.3, 0.5, 0.7, 0.9, 1.1, 1.3, 1.5]   # K/K_b from about 0.3 to 1.5; the paper's 0.71 (A) and 0.75 (B, K over the drive's K1) lie between 0.7 and 0.9
    dither_ratio: [0.0, 0.1, 0.3, 0.5, 1.0, 1.5]          # chosen: none to 1.5 × the Coulomb level, the paper's 0.3 (B), 0.5 (Sec. 6.2 A) and 1.0 (A) among them
    alpha_per_s: [0.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0]  # chosen: from C's 0 to 10 × the paper's 20 1/s
    dither_frequency_hz: [1.0, 2.5, 5.0, 10.0, 15.0, 30.0, 60.0]  # chosen: from the metronome's order (0.667 Hz) to 4 × the paper's 15 Hz; at most 250 Hz (the saw's 2 steps a half period)
    velocity_threshold_factor: [0.25, 0.5, 1.0, 2.0, 4.0, 8.0]  # chosen: a quarter to 8 × the paper's V_W (0.01 m/s on A, 0.005 rad/s on B)
    alpha_high_per_s: [50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0]  # chosen: from 2.5 × α_N to 4 × the paper's α_H = 500 1/s
  panel_grids:                           # the one-parameter curves over the panel: coarser, as the cost is per member
    stiffness_ratio: [0.3, 0.7, 1.1, 1.5]
    dither_ratio: [0.0, 0.3, 1.0]
    alpha_per_s: [0.0, 20.0, 200.0]
    dither_frequency_hz: [1.0, 15.0, 60.0]
    velocity_threshold_factor: [0.25, 1.0, 4.0]
    alpha_high_per_s: [50.0, 500.0, 2000.0]

convergence:                             # the physics step's convergence study (sims.studies.convergence, analysis.studies.convergence; docs/model.md "The physics step"; `snakemake convergence`)
  substeps: [2, 4, 8, 16, 32]            # chosen: physics steps a 1 ms tick, h = 0.25 ms (today's), 2h (the coarser candidate) and h/2, h/4, h/8: an ensemble at each, the finest the reference (fixed-step dry friction converges at best at first order, so a difference that halves with h is convergence)
  seeds: 8                               # chosen: session seeds 0–7 at every step, the session the unit of replication (a chaotic session's windows are not independent); 8 gives a paired t over seeds 7 degrees of freedom
  follow_up_seeds: 32                    # chosen: the second stage's seeds 0–31 (24 more): 4× the first's, so a difference's interval about halves; what settled B's C −x at 4 substeps by hand (docs/model.md)
  follow_ups: [A/sec5/C/16, A/sec5/CD/8, A/sec5/P/4, A/sec5/P/8, A/sec5/P/16, A/sec6/algFC2/4, A/sec6/algFC2/8, A/sec6/algFC2/16, A/sec6/alpha_H/8, A/sec6/alpha_H/16, A/sec6/alpha_N/16, B/sec5/C/4, B/sec5/CD/4, B/sec5/CD/8, B/sec5/CD/16, B/sec5/PD/8, B/sec5/PD/16, B/sec6/alpha_H/4, A/sec5/CD/16]  # chosen: every case and step but 2 substeps (refused outright: 6 and 7 disagreements) where a statistic disagreed with 32 substeps over 8 seeds (results/tables/convergence.csv, 2026-12-20), measured again over 32 paired seeds before a step is judged: a disagreement is settled by more seeds, not by a looser criterion; and every finer step of a case whose statistic still disagreed over 32 seeds (2026-12-21: B's CD at 4, A's P and algFC2 at 4, α_H at 8), because over 8 seeds those steps' intervals are too wide to tell (B's CD −y at 8 substeps: −14.3 to +12.4 N); and, by the same rule, A's CD at 8 once its batches were made again with the compensator's exact hold (2026-12-21: +x +6.6 N [0.1, 13.2] over 8 seeds); and, by the rule for finer steps, A's CD at 16 once its disagreement at 8 was confirmed on fresh seeds (2026-12-22: +x +6.5 N [1.0, 11.9] over seeds 32–63; 16's +3.1 N [−5.3, 11.4] over 8 seeds is too wide to tell)
  confirmations: [A/sec5/CD/8, A/sec6/alpha_N/32, B/sec5/CD/4, B/sec5/CD/8] # chosen: every case and step whose disagreement over the second stage's 32 seeds decides a setup's step while the steps either side of it agree (results/tables/convergence.csv, 2026-12-21: B's CD −x at 8, +1.2 N [0.26, 2.15], p 0.014, with 4 and 16 agreeing): the screen tests about 40 statistics a step and setup at 95 % with no correction, so about two disagree by chance; such a one is tested again on seeds it did not see before a step is refused for it; and B's CD at 4, the step the table then picks, whose −x (+0.6 N [−0.2, 1.5] over 32 seeds) 64 seeds pooled put 0.7 N high: its fresh seeds in the table, though by the rule they cannot refuse a step the screen accepts; and, by the same rule, the two that alone refused a step of Setup A once the study was made at the step taken (2026-12-22): A's CD +x at 8, +6.3 N [0.4, 12.2] over 32 seeds (p 0.038) with 16 agreeing, and α_N's hold velocity at 32, +0.36 mm/s [0.02, 0.70] against 64 (p 0.039) with 16 agreeing
  confirm_seeds: 64                      # chosen: the confirmation's fresh seeds 32–63, as many as the second stage's, so that a real difference of the size it found is found again about as often as it was (the interval as wide)
  finer: [A/sec6/alpha_H/64, A/sec6/alpha_N/64, A/sec6/algFC2/64, B/sec5/PD/64]  # chosen: every case with a statistic whose 32-seed interval at 16 substeps excludes 32's (results/tables/convergence.csv, 2026-12-21: α_H's and α_N's hold travel and velocity, α_H's and algFC2's peak, B's PD −x): 32 substeps still moves there, so the case runs at 64 with seeds 0–31 and is compared with 64 (the issue's "64 where 32 still moves"); the same-seed ensembles at 64 are its reference
  sec5_cycles: 8                         # chosen: a Sec. 5 session cut from 30 to 8 cycles (8 windows a direction, a session mean): the study's 160 Sec. 5 sessions a setup cost about a quarter, and the seed ensemble, not the windows, carries the statistics
  cases: [NC, C, CD, P, PD]              # Sec. 5's cases, every one checked
  sec6_cases: [alpha_N, alpha_H, algFC2] # Sec. 6.2's cases and their hold metrics
  force_tolerance_n: 0.1                 # [chosen] the force sensor's noise sd (force_sensor.noise_sd_n): a force statistic whose whole interval lies within ± this of the finest step's changes no reading the rig resolves, and agrees; without it NC's deterministic first-order error (mN at 4 substeps, with a seed spread smaller still) would disagree at every step
  travel_tolerance_m: 1.0e-5             # [chosen] sec6.rest_band_m: a hold travel within ± this of the finest step's is "at rest" either way, and agrees
  velocity_tolerance_m_per_s: 2.0e-5     # [chosen] sec6.rest_band_m over sec6.rest_window_s: a hold velocity within ± this of the finest step's moves the end effector less than the rest band in a rest window, and agrees
  confidence: 0.95                       # chosen: a step agrees with the finest where the 95 % confidence interval of every statistic's paired difference (over the seeds) holds 0; no multiplicity correction, so that a real difference is not excused by the number of statistics (the choice errs toward a finer step)
