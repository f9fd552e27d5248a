$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  Configuration of the reproduction. Units are in the key names; the source of each default is
  beside it in workflow/config/default.yaml.
type: object
additionalProperties: false
required: [control_period_s, experiment, setup_a, setup_b, hand, force_sensor]

$defs:
  positive: {type: number, exclusiveMinimum: 0}
  nonnegative: {type: number, minimum: 0}
  positive3: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 3, maxItems: 3}
  nonnegative3: {type: array, items: {type: number, minimum: 0}, minItems: 3, maxItems: 3}
  number3: {type: array, items: {type: number}, minItems: 3, maxItems: 3}

properties:
  results_dir:
    description: >
      Folder of every output of the workflow. The full reproduction writes to results/ (its
      tables, figures and claims are committed); the smoke run to results-smoke/ (ignored by git),
      so that a smoke run can never overwrite or be committed as the full run's results. (An
      output folder in the config, against STYLE.md's advice, because the smoke run is chosen by
      its config file alone.)
    type: string
    pattern: "^[A-Za-z0-9_.][A-Za-z0-9_./-]*$"
    default: results
  regenerate:
    description: >
      Study outcomes to make again even when current (sims.studies.provenance): "all", a
      study's name (panel, realism, engines, guidelines, convergence) or a configuration's id
      (panel/m07, guidelines/m01/B_alpha). A current outcome (its provenance record names the code
      and configuration at hand) is otherwise read as committed. Not a model parameter: no
      outcome's inputs include it.
    type: array
    items: {type: string}
    default: []
  seeds:
    description: RNG seeds; one seed is one experimenter session per case.
    type: array
    items: {type: integer, minimum: 0}
    minItems: 1
    uniqueItems: true
    default: [0]
  cases:
    description: Compensator cases of Sec. 5 to run (names as in sims.compensator.CASES).
    type: array
    items: {enum: [NC, C, CD, P, PD, PD_saw, alpha_N, alpha_H, algFC2, CV, LuGre, DOB]}
    minItems: 1
    uniqueItems: true
    default: [NC, C, CD, P, PD]
  baseline_cases:
    description: >
      The field's compensators (sims.baselines) run in the paper-style run's Sec. 5 experiment
      beside `cases`, each compared with PD (analysis.studies.baselines); [] for none.
    type: array
    items: {enum: [CV, LuGre, DOB]}
    uniqueItems: true
    default: [CV, LuGre, DOB]
  sec6_cases:
    description: Cases of Sec. 6.2 to run.
    type: array
    items: {enum: [NC, C, CD, P, PD, PD_saw, alpha_N, alpha_H, algFC2, CV, LuGre, DOB]}
    minItems: 1
    uniqueItems: true
    default: [alpha_N, alpha_H, algFC2]
  engine:
    description: >
      The physics engine of every plant of a run: pybullet (the reference, every committed result
      but the engines study) or mujoco (the optional dependency group `uv sync --group mujoco`;
      sims.plants.setup_a_mujoco, setup_b_mujoco). The controller, compensator, experimenter, log
      and analysis are the same on both (docs/engines.md).
    enum: [pybullet, mujoco]
    default: pybullet
  control_period_s:
    description: >
      T (s), the sampling interval of the controller (Sec. 5: 1 ms). Bounded to [0.1 ms, 10 ms]
      (chosen: a tenth to ten times the paper's T; outside it a session needs more memory than a
      laptop has, or the controller no longer samples the belt and drive modes).
    type: number
    minimum: 0.0001
    maximum: 0.01
    default: 0.001

  experiment:
    description: The Sec. 5 experiment, shared by the setups.
    type: object
    additionalProperties: false
    required: [n_cycles]
    properties:
      n_cycles:
        description: >
          Cycles per session (a cycle is one movement each way); Sec. 5.1 uses 30. At most 300
          (chosen: ten times the paper's, about 30 min of Setup B; a session's arrays stay below
          about 1 GB).
        type: integer
        minimum: 1
        maximum: 300
        default: 30
      window_s:
        description: (s) Length of the window after each beat over which a force peak is taken (Sec. 5.1).
        $ref: "#/$defs/positive"
        default: 1.5

  sec6:
    description: The Sec. 6.2 experiment (point to point, then a light hold), shared by the setups.
    type: object
    additionalProperties: false
    default: {}
    properties:
      n_movements:
        description: Movements per session, alternating between the two points; at most 300 (chosen, as n_cycles).
        type: integer
        minimum: 1
        maximum: 300
        default: 10
      movement_period_s:
        description: "(s) Time from one movement's start to the next (movement plus hold); at most 60 s (chosen: a hold longer than a minute is not a hold)."
        type: number
        exclusiveMinimum: 0
        maximum: 60
        default: 5.0
      rest_window_s:
        description: (s) The device is at rest once its encoder has not changed for this long.
        $ref: "#/$defs/positive"
        default: 0.5
      rest_band_m:
        description: (m) The end-effector is at rest once it stays within this band for rest_window_s.
        $ref: "#/$defs/positive"
        default: 1.0e-5
      hold:
        description: The light hold after each movement (sims.experimenter.HoldParams).
        type: object
        additionalProperties: false
        default: {}
        properties:
          relax_after_s:
            description: (s) Delay from a movement's planned end to the relaxed hold.
            $ref: "#/$defs/nonnegative"
            default: 0.3
          stiffness_n_per_m:
            description: (N/m) Endpoint stiffness of the relaxed hold.
            $ref: "#/$defs/nonnegative"
            default: 100.0
          damping_n_s_per_m:
            description: (N s/m) Endpoint damping of the relaxed hold.
            $ref: "#/$defs/nonnegative"
            default: 5.0

  identification:
    description: The presliding ramp test (Fig. 3) and the friction identification (Fig. 4), sims.identify.
    type: object
    additionalProperties: false
    default: {}
    properties:
      frequencies_hz:
        description: (Hz) Frequencies of the sinusoidal position-controlled cycles.
        type: array
        items: {$ref: "#/$defs/positive"}
        minItems: 2
        maxItems: 20
        uniqueItems: true
        default: [0.5, 1.0, 2.0, 4.0]
      cycles:
        description: "Cycles per frequency; the first is dropped as a transient. At most 50 (chosen: bounds the identification's length)."
        type: integer
        minimum: 2
        maximum: 50
        default: 4
      peak_window_s:
        description: (s) Window of the encoder velocity and force average at each velocity peak.
        $ref: "#/$defs/positive"
        default: 0.02
      max_tracking_ratio:
        description: The identification's position loop tracks its command when every peak velocity is at most this many times the commanded A·2πf (sims.identify); above it the joint's velocity gain is halved and the joint identified again. At least 1.
        type: number
        minimum: 1
        default: 3.0
      velocity_gain_halvings:
        description: How often a joint's velocity gain may be halved before its identification is given up (an error naming the joint). 0 to 10.
        type: integer
        minimum: 0
        maximum: 10
        default: 3
      ramp:
        description: The ramp test of Fig. 3.
        type: object
        additionalProperties: false
        default: {}
        properties:
          rate_a_n_per_s:
            description: (N/s) Ramp rate of the actuator force on Setup A.
            $ref: "#/$defs/positive"
            default: 10.0
          rate_b_nm_per_s:
            description: (N m/s) Ramp rate of the motor torque on joint 0 of Setup B.
            $ref: "#/$defs/positive"
            default: 2.0
          max_duration_s:
            description: "(s) Longest ramp; at most 600 s (chosen: bounds the ramp test's length)."
            type: number
            exclusiveMinimum: 0
            maximum: 600
            default: 20.0
      setup_a:
        description: Setup A's identification cycles.
        type: object
        additionalProperties: false
        default: {}
        properties:
          amplitude: {description: (m) Amplitude of the position cycles., $ref: "#/$defs/positive", default: 0.02}
          position_gain: {description: (N/m) Position gain of the identification controller., $ref: "#/$defs/positive", default: 1.0e+4}
          velocity_gain: {description: (N s/m) Velocity gain of the identification controller., $ref: "#/$defs/nonnegative", default: 100.0}
      setup_b:
        description: Setup B's identification cycles (per joint, the others held).
        type: object
        additionalProperties: false
        default: {}
        properties:
          amplitude: {description: (rad) Amplitude of the position cycles per joint., $ref: "#/$defs/positive3", default: [0.05, 0.05, 0.05]}
          position_gain: {description: (N m/rad) Position gain of the identification controller., $ref: "#/$defs/positive", default: 500.0}
          velocity_gain: {description: (N m s/rad) Velocity gain of the identification controller., $ref: "#/$defs/nonnegative", default: 5.0}

  figures:
    description: Settings of the figures only (they never rerun a simulation).
    type: object
    additionalProperties: false
    default: {}
    properties:
      fig06_first_window:
        description: Index of the beat that starts the cycle Fig. 6 shows (a cycle is two windows).
        type: integer
        minimum: 0
        default: 30
      fig08_first_window:
        description: Index of the beat that starts the square Fig. 8 shows (a square is four windows).
        type: integer
        minimum: 0
        default: 60
      sec6_movement:
        description: Index of the movement (and its hold) that Figs. 10 and 11 show.
        type: integer
        minimum: 0
        default: 4

  setup_a:
    description: Setup A, the belt-driven ball-screw stage.
    type: object
    additionalProperties: false
    required: [plant, compensator, sec6, experiment]
    properties:
      plant:
        description: The plant's physical parameters (sims.plants.setup_a.SetupAParams).
        type: object
        additionalProperties: false
        required:
          - motor_rotor_inertia_kg_m2
          - screw_lead_m
          - encoder_counts_per_rev
          - end_effector_mass_kg
          - belt_stiffness_n_per_m
          - belt_damping_ratio
          - friction_positive_n
          - friction_negative_n
          - static_friction_positive_n
          - static_friction_negative_n
          - stribeck_velocity_m_per_s
          - viscous_friction_n_s_per_m
          - actuation_delay_ticks
          - motor_peak_torque_nm
          - physics_substeps
        properties:
          motor_rotor_inertia_kg_m2:
            description: (kg m²) Rotor (and pulley) inertia; reflected through the screw as J (2π/lead)².
            $ref: "#/$defs/positive"
            default: 2.0e-5
          screw_lead_m:
            description: (m) Ball-screw lead per revolution (Sec. 2.1).
            $ref: "#/$defs/positive"
            default: 0.02
          encoder_counts_per_rev:
            description: Encoder counts per motor revolution (Sec. 2.1).
            type: integer
            minimum: 1
            default: 4000
          end_effector_mass_kg:
            description: (kg) Carriage, nut, reflected screw, force sensor and grip.
            $ref: "#/$defs/positive"
            default: 2.0
          belt_stiffness_n_per_m:
            description: (N/m) K_b, the timing belt's stiffness between motor and end-effector.
            $ref: "#/$defs/positive"
            default: 1.7e6
          belt_damping_ratio:
            description: Damping ratio ζ of the two-mass belt mode (dimensionless).
            $ref: "#/$defs/nonnegative"
            default: 0.03
          friction_positive_n:
            description: (N) F_p, the Coulomb (kinetic) friction for motion in +x seen from the actuator.
            $ref: "#/$defs/nonnegative"
            default: 35.0
          friction_negative_n:
            description: (N) F_n, the Coulomb friction magnitude for motion in −x.
            $ref: "#/$defs/nonnegative"
            default: 25.0
          static_friction_positive_n:
            description: (N) S_p ≥ F_p, the breakaway (static) friction for motion in +x; S_p = F_p is eq. (1)'s friction, no stiction (sims.plants.friction).
            $ref: "#/$defs/nonnegative"
            default: 52.5
          static_friction_negative_n:
            description: (N) S_n ≥ F_n, the breakaway friction magnitude for motion in −x.
            $ref: "#/$defs/nonnegative"
            default: 37.5
          stribeck_velocity_m_per_s:
            description: (m/s) v_s, over which the breakaway level falls to the Coulomb level, exp(−(v/v_s)²); > 0 where S > F.
            $ref: "#/$defs/nonnegative"
            default: 0.001
          viscous_friction_n_s_per_m:
            description: (N s/m) c, the slope of the straight Φ(v) = c v (Fig. 4a).
            $ref: "#/$defs/nonnegative"
            default: 50.0
          actuation_delay_ticks:
            description: Control periods between the controller's command and the actuator's force (servo amplifier and bus); 0 applies it in the same period. At most 100.
            type: integer
            minimum: 0
            maximum: 100
            default: 1
          motor_peak_torque_nm:
            description: (N m) The servomotor's peak torque with its amplifier (the instantaneous current limit times the torque constant); at the screw 2π T / lead, the most the actuator delivers.
            $ref: "#/$defs/positive"
            default: 1.91
          physics_substeps:
            description: "PyBullet steps per control period (the belt spring is applied at each); at most 64 (chosen: 16 µs at T = 1 ms, far finer than any convergence check needs)."
            type: integer
            minimum: 1
            maximum: 64
            default: 4
      compensator:
        description: The compensator's parameters on Setup A (Sec. 5.1).
        type: object
        additionalProperties: false
        required: [stiffness_n_per_m, alpha_per_s, dither_ratio, dither_frequency_rad_per_s, friction_source]
        properties:
          stiffness_n_per_m:
            description: (N/m) K, the compensator's elastic element.
            $ref: "#/$defs/positive"
            default: 1.2e6
          alpha_per_s:
            description: (1/s) α for the cases P and PD.
            $ref: "#/$defs/nonnegative"
            default: 20.0
          dither_ratio:
            description: R_d for the cases CD and PD (dimensionless).
            $ref: "#/$defs/nonnegative"
            default: 1.0
          dither_frequency_rad_per_s:
            description: (rad/s) Ω_d, the dither's angular frequency.
            type: number
            default: 94.24777960769379
          friction_source:
            description: Where the compensator's F_p, F_n and Φ come from; 'identified' by sims.identify (Sec. 2.3), 'truth' the plant's own values.
            enum: [identified, truth]
            default: identified
      sec6:
        description: On-line α (Sec. 6.2) on Setup A.
        type: object
        additionalProperties: false
        required: [alpha_nominal_per_s, alpha_high_per_s, rate_w, velocity_threshold_m_per_s, dither_ratio]
        properties:
          alpha_nominal_per_s:
            description: (1/s) α_N.
            $ref: "#/$defs/nonnegative"
            default: 20.0
          alpha_high_per_s:
            description: (1/s) α_H.
            $ref: "#/$defs/nonnegative"
            default: 500.0
          rate_w:
            description: R_W, the change of w per control period (dimensionless).
            type: number
            exclusiveMinimum: 0
            maximum: 1
            default: 0.01
          velocity_threshold_m_per_s:
            description: (m/s) V_W.
            $ref: "#/$defs/nonnegative"
            default: 0.01
          dither_ratio:
            description: R_d in Sec. 6.2 (dimensionless).
            $ref: "#/$defs/nonnegative"
            default: 0.5
      experiment:
        description: Setup A's experiment.
        type: object
        additionalProperties: false
        required: [stroke_m]
        properties:
          stroke_m:
            description: (m) Distance between the two visual markers.
            $ref: "#/$defs/positive"
            default: 0.10

  setup_b:
    description: Setup B, three harmonic-drive joints (S, L, U) of a MOTOMAN-HP3J-like arm.
    type: object
    additionalProperties: false
    required: [plant, compensator, sec6, experiment, controller]
    properties:
      plant:
        description: The plant's physical parameters (sims.plants.setup_b.SetupBParams); lists are per joint.
        type: object
        additionalProperties: false
        required:
          - reduction
          - rotor_inertia_kg_m2
          - encoder_counts_per_rev
          - joint_stiffness_nm_per_rad
          - joint_stiffness_k2_nm_per_rad
          - joint_stiffness_k3_nm_per_rad
          - drive_torque_t1_nm
          - drive_torque_t2_nm
          - joint_damping_ratio
          - friction_nm
          - static_friction_nm
          - stribeck_velocity_rad_per_s
          - viscous_friction_nm_s_per_rad
          - load_friction_motor
          - load_friction_external
          - load_friction_motor_stribeck
          - load_friction_external_stribeck
          - actuation_delay_ticks
          - motor_peak_torque_nm
          - gravity_m_per_s2
          - solver_inner_iterations
          - constraint_solver
          - physics_substeps
        properties:
          reduction:
            description: Reduction ratio N of each joint's harmonic drive (dimensionless).
            $ref: "#/$defs/positive3"
            default: [100, 224, 120]
          rotor_inertia_kg_m2:
            description: (kg m²) J_m, each servomotor's rotor inertia; reflected as N² J_m.
            $ref: "#/$defs/positive"
            default: 4.0e-6
          encoder_counts_per_rev:
            description: Encoder counts per motor revolution.
            type: integer
            minimum: 1
            default: 65536
          joint_stiffness_nm_per_rad:
            description: (N m/rad) K1, each harmonic drive's torsional stiffness below its limit torque T1 (sims.plants.harmonic_drive); the K_j of the guidelines' K/K_j.
            $ref: "#/$defs/positive3"
            default: [6.7e+4, 6.7e+4, 6.7e+4]
          joint_stiffness_k2_nm_per_rad:
            description: (N m/rad) K2, each drive's stiffness between T1 and T2; K1 = K2 = K3 is a straight spring.
            $ref: "#/$defs/positive3"
            default: [1.1e+5, 1.1e+5, 1.1e+5]
          joint_stiffness_k3_nm_per_rad:
            description: (N m/rad) K3, each drive's stiffness above T2.
            $ref: "#/$defs/positive3"
            default: [1.2e+5, 1.2e+5, 1.2e+5]
          drive_torque_t1_nm:
            description: (N m) T1, the torque where each drive's stiffness turns from K1 to K2.
            $ref: "#/$defs/positive3"
            default: [29.0, 29.0, 29.0]
          drive_torque_t2_nm:
            description: (N m) T2 > T1, the torque where it turns from K2 to K3.
            $ref: "#/$defs/positive3"
            default: [108.0, 108.0, 108.0]
          joint_damping_ratio:
            description: Damping ratio of each joint's two-inertia mode (dimensionless).
            $ref: "#/$defs/nonnegative"
            default: 0.03
          friction_nm:
            description: (N m) Coulomb (kinetic) friction F_p = F_n on each link.
            $ref: "#/$defs/nonnegative3"
            default: [6.85, 9.56, 3.15]
          static_friction_nm:
            description: (N m) breakaway (static) friction S ≥ F on each link, both directions; S = F is eq. (1)'s friction, no stiction.
            $ref: "#/$defs/nonnegative3"
            default: [9.042, 12.6192, 4.158]
          stribeck_velocity_rad_per_s:
            description: (rad/s) v_s of every link, over which the breakaway level (and the load shares *_stribeck) fall; > 0 where S > F or such a share is above 0.
            $ref: "#/$defs/nonnegative"
            default: 1.85
          load_friction_motor:
            description: K_m (N m per N m, dimensionless), the friction bound's share of the drive's torque on the link at any speed (sims.plants.friction.LoadFriction).
            $ref: "#/$defs/nonnegative"
            default: 0.0014
          load_friction_external:
            description: K_e, the bound's share of the external torque on the link (gravity, the hand) at any speed.
            $ref: "#/$defs/nonnegative"
            default: 3.4e-6
          load_friction_motor_stribeck:
            description: K_ms, the share of the drive's torque that falls with speed as the breakaway rise does.
            $ref: "#/$defs/nonnegative"
            default: 8.0e-5
          load_friction_external_stribeck:
            description: K_es, the share of the external torque that falls with speed.
            $ref: "#/$defs/nonnegative"
            default: 0.254
          actuation_delay_ticks:
            description: Control periods between the controller's command and the rotors' torques (servo amplifier and bus). At most 100.
            type: integer
            minimum: 0
            maximum: 100
            default: 1
          motor_peak_torque_nm:
            description: (N m) Each joint's servomotor peak torque with its amplifier, motor side; N T at the link is the most it delivers.
            $ref: "#/$defs/positive3"
            default: [0.764, 0.764, 0.764]
          viscous_friction_nm_s_per_rad:
            description: (N m s/rad) slope c of the straight, symmetric Φ(ω) = c ω on each link.
            $ref: "#/$defs/nonnegative3"
            default: [6.85, 9.56, 3.15]
          gravity_m_per_s2:
            description: (m/s²) Gravity, along −z of the base frame.
            $ref: "#/$defs/nonnegative"
            default: 9.81
          solver_inner_iterations:
            description: "Bullet's numNonContactInnerIterations, for the coupled friction motors; at most 100 (chosen: the cost grows with them, and from 20 a held arm does not creep)."
            type: integer
            minimum: 1
            maximum: 100
            default: 50
          constraint_solver:
            description: >
              Bullet's solver of the constraints (the friction motors among them):
              gauss_seidel, its sequential-impulse sweeps (numNonContactInnerIterations of
              them), or dantzig, the boxed LCP solved directly
              (CONSTRAINT_SOLVER_LCP_DANTZIG; the sweeps its fallback). MuJoCo reads neither.
            enum: [gauss_seidel, dantzig]
            default: gauss_seidel
          physics_substeps:
            description: PyBullet steps per control period (the drive springs are applied at each); at most 64 (chosen, as Setup A's).
            type: integer
            minimum: 1
            maximum: 64
            default: 4
      compensator:
        description: The three compensators' parameters on Setup B (Sec. 5.2).
        type: object
        additionalProperties: false
        required: [stiffness_nm_per_rad, alpha_per_s, dither_ratio, dither_frequency_rad_per_s, friction_source]
        properties:
          stiffness_nm_per_rad:
            description: (N m/rad) K, the compensator's elastic element.
            $ref: "#/$defs/positive"
            default: 5.0e+4
          alpha_per_s:
            description: (1/s) α for the cases P and PD.
            $ref: "#/$defs/nonnegative"
            default: 20.0
          dither_ratio:
            description: R_d for the cases CD and PD (dimensionless).
            $ref: "#/$defs/nonnegative"
            default: 0.3
          dither_frequency_rad_per_s:
            description: (rad/s) Ω_d, the dither's angular frequency.
            type: number
            default: 94.24777960769379
          friction_source:
            description: Where the compensators' F_p, F_n and Φ come from; 'identified' by sims.identify (Sec. 2.3), 'truth' the plant's own values.
            enum: [identified, truth]
            default: identified
      sec6:
        description: On-line α (Sec. 6.2) on Setup B.
        type: object
        additionalProperties: false
        required:
          - alpha_nominal_per_s
          - alpha_high_per_s
          - rate_w
          - velocity_threshold_rad_per_s
          - dither_ratio
          - points_m
          - lock_stiffness_nm_per_rad
          - lock_damping_nm_s_per_rad
        properties:
          points_m:
            description: (m) The two points (x, y, z in the base frame) the grip moves between.
            type: array
            items: {$ref: "#/$defs/number3"}
            minItems: 2
            maxItems: 2
            default: [[0.40, -0.05, 0.30], [0.40, 0.05, 0.30]]
          lock_stiffness_nm_per_rad:
            description: (N m/rad) Stiffness of the local angle controllers that lock joints 1 and 2.
            $ref: "#/$defs/positive"
            default: 5000.0
          lock_damping_nm_s_per_rad:
            description: (N m s/rad) Damping of those controllers.
            $ref: "#/$defs/nonnegative"
            default: 20.0
          alpha_nominal_per_s:
            description: (1/s) α_N.
            $ref: "#/$defs/nonnegative"
            default: 20.0
          alpha_high_per_s:
            description: (1/s) α_H.
            $ref: "#/$defs/nonnegative"
            default: 500.0
          rate_w:
            description: R_W, the change of w per control period (dimensionless).
            type: number
            exclusiveMinimum: 0
            maximum: 1
            default: 0.01
          velocity_threshold_rad_per_s:
            description: (rad/s) V_W.
            $ref: "#/$defs/nonnegative"
            default: 0.005
          dither_ratio:
            description: R_d in Sec. 6.2 (dimensionless).
            $ref: "#/$defs/nonnegative"
            default: 0.2
      experiment:
        description: Setup B's experiment, the square in the horizontal plane (Sec. 5.2).
        type: object
        additionalProperties: false
        required: [square_side_m, first_corner_m, initial_guess_rad]
        properties:
          square_side_m:
            description: (m) Side of the square; the grip visits +x, +y, −x, −y from the first corner.
            $ref: "#/$defs/positive"
            default: 0.10
          first_corner_m:
            description: (m) The first corner in the base frame (x, y, z); z is held.
            $ref: "#/$defs/number3"
            default: [0.35, -0.05, 0.30]
          initial_guess_rad:
            description: (rad) Link angles that seed the inverse kinematics (choose elbow up or down).
            $ref: "#/$defs/number3"
            default: [0.0, 0.8, 1.5]
      controller:
        description: Setup B's controller (sims.controller).
        type: object
        additionalProperties: false
        required: [gravity_model_mass_error]
        properties:
          gravity_model_mass_error:
            description: "The gravity model's masses relative to the arm's, minus one (0.05: the model 5 % heavier than the plant); between −0.5 and 0.5."
            type: number
            minimum: -0.5
            maximum: 0.5
            default: 0.05

  convergence:
    description: >
      The physics step's convergence study (sims.studies.convergence,
      analysis.studies.convergence; docs/model.md): every case's sessions at each number of
      physics steps a tick with the same seeds, the friction identified once at the configured
      step, each step's statistics against the finest's.
    type: object
    additionalProperties: false
    required: [substeps, seeds, sec5_cycles, cases, sec6_cases, force_tolerance_n, travel_tolerance_m, velocity_tolerance_m_per_s, confidence]
    properties:
      substeps:
        description: Physics steps a control tick, two or more distinct values ≥ 1 (the finest the reference).
        type: array
        minItems: 2
        uniqueItems: true
        items: {type: integer, minimum: 1}
        default: [4, 8, 16, 32]
      seeds:
        description: Session seeds 0 … seeds − 1 at every step (at least 2, for a paired test).
        type: integer
        minimum: 2
        default: 8
      follow_up_seeds:
        description: >
          Seeds 0 … follow_up_seeds − 1 for the follow-ups: each case and step of follow_ups,
          and the finest step of its case, run seeds seeds … follow_up_seeds − 1 more (at least
          seeds + 1 where follow_ups names any).
        type: integer
        minimum: 2
        default: 32
      follow_ups:
        description: >
          The second stage: cases whose statistics at a step are measured again over
          follow_up_seeds seeds, each "<setup>/<experiment>/<case>/<substeps>" (e.g.
          "B/sec5/CD/4"), a step of substeps but the finest; the finest step of the case gets the
          same seeds.
        type: array
        uniqueItems: true
        items: {type: string, pattern: "^[AB]/(sec5|sec6)/[A-Za-z0-9_]+/[0-9]+$"}
        default: []
      confirmations:
        description: >
          The third stage: cases and steps of follow_ups (or the finest step of substeps of such
          a case of finer, compared with its finer step) whose disagreement is tested again on
          fresh seeds follow_up_seeds … confirm_seeds − 1, at the step and at the case's
          reference, each "<setup>/<experiment>/<case>/<substeps>" (e.g. "B/sec5/CD/8"); a
          disagreement stands only where the fresh seeds' interval excludes the reference on
          the same side.
        type: array
        uniqueItems: true
        items: {type: string, pattern: "^[AB]/(sec5|sec6)/[A-Za-z0-9_]+/[0-9]+$"}
        default: []
      confirm_seeds:
        description: >
          Seeds follow_up_seeds … confirm_seeds − 1 for the confirmations (more than
          follow_up_seeds where confirmations names any).
        type: integer
        minimum: 2
        default: 64
      finer:
        description: >
          Cases whose statistics still move at the finest step of substeps, each
          "<setup>/<experiment>/<case>/<substeps>" (e.g. "A/sec6/alpha_H/64"), a step finer than
          substeps' finest: the case runs there with seeds 0 … follow_up_seeds − 1, and that step
          is its reference in place of the finest.
        type: array
        uniqueItems: true
        items: {type: string, pattern: "^[AB]/(sec5|sec6)/[A-Za-z0-9_]+/[0-9]+$"}
        default: []
      sec5_cycles:
        description: Sec. 5 cycles of a study session.
        type: integer
        minimum: 1
        default: 8
      cases:
        description: Sec. 5 cases of the study.
        type: array
        items: {enum: [NC, C, CD, P, PD]}
        default: [NC, C, CD, P, PD]
      sec6_cases:
        description: Sec. 6.2 cases of the study.
        type: array
        items: {enum: [alpha_N, alpha_H, algFC2]}
        default: [alpha_N, alpha_H, algFC2]
      force_tolerance_n:
        description: (N) A force statistic agrees with the finest step's where its difference's whole interval lies within ± this (or holds 0).
        type: number
        minimum: 0
        default: 0.1
      travel_tolerance_m:
        description: (m) The same for Sec. 6.2's hold travel.
        type: number
        minimum: 0
        default: 1.0e-5
      velocity_tolerance_m_per_s:
        description: (m/s) The same for Sec. 6.2's hold velocity.
        type: number
        minimum: 0
        default: 2.0e-5
      confidence:
        description: The confidence of each paired difference's interval, between 0 and 1.
        type: number
        exclusiveMinimum: 0
        exclusiveMaximum: 1
        default: 0.95

  guidelines:
    description: >
      The paper's future work (sims.studies.guidelines, analysis.studies.guidelines.tables;
      docs/guidelines.md): sweeps of the compensator's design parameters on member 0 (maps) and over
      the panel's first members (curves), and PD_saw (the encoder-triggered saw-wave dither)
      against PD. Axes: stiffness_ratio K/K_b (K_b the belt's or joint 0's drive stiffness),
      dither_ratio R_d, alpha_per_s α (1/s), dither_frequency_hz Ω_d/2π (Hz),
      velocity_threshold_factor V_W / the configured V_W, alpha_high_per_s α_H (1/s).
    type: object
    additionalProperties: false
    required: [members, saw_members, sec5_cycles, grids, panel_grids]
    properties:
      members:
        description: The curves run on panel members 0 … members − 1 (at most panel.members).
        type: integer
        minimum: 1
        default: 12
      saw_members:
        description: The saw comparison runs on panel members 0 … saw_members − 1 (at most panel.members).
        type: integer
        minimum: 1
        default: 12
      sec5_cycles:
        description: Sec. 5 cycles of a sweep's session (the saw comparison keeps experiment.n_cycles).
        type: integer
        minimum: 1
        default: 10
      grids:
        description: >
          Member 0's values of each axis (the maps and member 0's sweeps).
        type: object
        additionalProperties: false
        required: [stiffness_ratio, dither_ratio, alpha_per_s, dither_frequency_hz, velocity_threshold_factor, alpha_high_per_s]
        properties:
          stiffness_ratio:
            type: array
            minItems: 1
            items: {type: number}
          dither_ratio:
            type: array
            minItems: 1
            items: {type: number}
          alpha_per_s:
            type: array
            minItems: 1
            items: {type: number}
          dither_frequency_hz:
            type: array
            minItems: 1
            items: {type: number}
          velocity_threshold_factor:
            type: array
            minItems: 1
            items: {type: number}
          alpha_high_per_s:
            type: array
            minItems: 1
            items: {type: number}
      panel_grids:
        description: >
          The values of each axis on the curves over the panel.
        type: object
        additionalProperties: false
        required: [stiffness_ratio, dither_ratio, alpha_per_s, dither_frequency_hz, velocity_threshold_factor, alpha_high_per_s]
        properties:
          stiffness_ratio:
            type: array
            minItems: 1
            items: {type: number}
          dither_ratio:
            type: array
            minItems: 1
            items: {type: number}
          alpha_per_s:
            type: array
            minItems: 1
            items: {type: number}
          dither_frequency_hz:
            type: array
            minItems: 1
            items: {type: number}
          velocity_threshold_factor:
            type: array
            minItems: 1
            items: {type: number}
          alpha_high_per_s:
            type: array
            minItems: 1
            items: {type: number}
  engines:
    description: >
      The engines study (sims.studies.engines, docs/engines.md): the reference configuration on each
      physics engine with each of these session seeds.
    type: object
    additionalProperties: false
    default: {}
    properties:
      seeds:
        description: >
          Session seeds, each one configuration on each engine; a seed pairs the engines' sessions (the
          same plan and sensor noise). At least 2 (a paired test needs two replicates).
        type: array
        items: {type: integer, minimum: 0}
        minItems: 2
        uniqueItems: true
        default: [0, 1, 2, 3]
  panel:
    description: >
      The panel of simulated experimenters and devices (sims.studies.panel, analysis.studies.panel.verdicts;
      docs/panel.md): member 0 is the configuration itself, members 1 … M − 1 draw the parameters below
      from optimised Latin hypercubes, the pilot's and then the rest's (sims.studies.panel); each member runs every case with session seed = its number.
    type: object
    additionalProperties: false
    required: [members, pilot_members, seed, keep_logs, compensator_stiffness, parameters]
    properties:
      compensator_stiffness:
        description: >
          How a member's compensator K is set: per_device, by the paper's procedure (K close to the
          elasticity of the device, read off its own presliding test: the reference's ratio of K to
          its transmission's stiffness applied to the member's own, Secs. 5.1, 5.2), or paper (the
          paper's K on every device). Member 0 is the reference either way.
        enum: [per_device, paper]
        default: per_device
      members:
        description: M, the number of members, member 0 included; 1 for the reference alone. At most 1000 (chosen, the scale of a cluster's study).
        type: integer
        minimum: 1
        maximum: 1000
        default: 48
      pilot_members:
        description: >
          The pilot's size, member 0 included: members 1 … pilot_members − 1 are one optimised
          Latin hypercube (seed), the members after them a second one (seed + 1), so that growing
          the panel past its pilot keeps the pilot's members and their committed outcomes; the
          power table's effects and members needed are the pilot's (analysis.studies.panel.power). A panel
          of fewer members than this is a pilot of its own.
        type: integer
        minimum: 1
        maximum: 1000
        default: 12
      max_members:
        description: >
          The cap of the panel's power table (tables/panel_power.csv, analysis.studies.panel.power): the
          members each claim's paired test needs for 80 % power at its own p threshold, with the
          pilot (pilot_members) as the pilot, are reported up to this number and as "> max_members" above it.
        type: integer
        minimum: 2
        maximum: 100000
        default: 48
      seed:
        description: Seed of the panel's design (scipy.stats.qmc.LatinHypercube).
        type: integer
        minimum: 0
        default: 0
      keep_logs:
        description: Keep the members' session logs (about 0.4 GB a member) instead of removing them once their claims are written.
        type: boolean
        default: false
      parameters:
        description: >
          The drawn parameters (names in sims.studies.panel.PARAMETERS, unit in each name; ratios and
          factors dimensionless), each uniform on [low, high], or log-uniform with scale log.
        type: object
        propertyNames:
          enum:
            - hand_stiffness_n_per_m
            - hand_damping_n_s_per_m
            - movement_duration_s
            - movement_duration_cv
            - asynchrony_mean_s
            - asynchrony_sd_fraction
            - correction_gain_n_per_m_s
            - hold_stiffness_n_per_m
            - hold_damping_n_s_per_m
            - a_belt_stiffness_n_per_m
            - a_belt_damping_ratio
            - a_friction_positive_n
            - a_friction_negative_n
            - a_rotor_inertia_kg_m2
            - b_friction_factor
            - b_stiction_ratio
            - b_stribeck_velocity_rad_per_s
            - b_load_friction_external_stribeck
            - b_rotor_inertia_kg_m2
            - b_joint_stiffness_factor
            - b_joint_damping_ratio
            - a_stiction_ratio
            - a_stribeck_velocity_factor
            - actuation_delay_ticks
            - sensor_noise_sd_n
            - gravity_model_mass_error
        additionalProperties:
          type: object
          additionalProperties: false
          required: [low, high]
          properties:
            low: {type: number}
            high: {type: number}
            scale: {enum: [linear, log], default: linear}

  force_sensor:
    description: The force sensor between hand and grip on both setups (sims.sensor), as the analysis reads it.
    type: object
    additionalProperties: false
    required: [noise_sd_n, bandwidth_hz, range_n]
    properties:
      noise_sd_n:
        description: (N) standard deviation of the white noise on each axis at the output rate; 0 for none.
        $ref: "#/$defs/nonnegative"
        default: 0.1
      bandwidth_hz:
        description: (Hz) bandwidth of the first-order low-pass before sampling; 1e6 for none (at T = 1 ms it passes every tick's mean unchanged).
        $ref: "#/$defs/positive"
        default: 500.0
      range_n:
        description: (N) the rated range per axis; a reading beyond it reads ±range, its overload flag set.
        $ref: "#/$defs/positive"
        default: 250.0

  baselines:
    description: >
      The rules that tune the field's compensators beside the paper's (cases CV, LuGre and DOB:
      sims.baselines, docs/baselines.md), the same for both setups and every panel member.
    type: object
    additionalProperties: false
    required: [velocity_filter_s, lugre_damping, dob_bandwidth_period_product, dob_count_share]
    default: {velocity_filter_s: 0.01, lugre_damping: 0.0, dob_bandwidth_period_product: 0.5, dob_count_share: 0.1}
    properties:
      velocity_filter_s:
        description: (s) τ_v, the time constant of the encoder velocity's low-pass (CV, LuGre); CV's boundary layer is one count per τ_v.
        $ref: "#/$defs/positive"
      lugre_damping:
        description: (N s/m or N m s/rad) σ1, the LuGre observer's bristle damping.
        $ref: "#/$defs/nonnegative"
      dob_bandwidth_period_product:
        description: The DOB's cut-off times the control period, g T, at most (dimensionless).
        $ref: "#/$defs/positive"
      dob_count_share:
        description: The share of the identified Coulomb level that one encoder count in one period may move the DOB's output by (dimensionless).
        $ref: "#/$defs/positive"

  hand:
    description: The simulated experimenter (sims.experimenter.ExperimenterParams).
    type: object
    additionalProperties: false
    required:
      - metronome_hz
      - lead_in_s
      - movement_duration_s
      - movement_duration_cv
      - asynchrony_mean_s
      - asynchrony_sd_fraction
      - endpoint_sd_m
      - hand_mass_kg
      - stiffness_n_per_m
      - damping_n_s_per_m
      - correction_gain_n_per_m_s
      - correction_leak_s
      - max_force_n
      - stop_after_overload_s
      - stop_within_s
    properties:
      metronome_hz:
        description: (Hz) The metronome's frequency; one movement per beat.
        $ref: "#/$defs/positive"
        default: 0.667
      lead_in_s:
        description: (s) Rest before the first beat; skipped by the analysis. At most 60 s (chosen).
        type: number
        minimum: 0
        maximum: 60
        default: 1.5
      movement_duration_s:
        description: (s) Mean duration of a planned minimum-jerk movement.
        $ref: "#/$defs/positive"
        default: 0.6
      movement_duration_cv:
        description: Coefficient of variation of the movement duration (dimensionless).
        $ref: "#/$defs/nonnegative"
        default: 0.1
      asynchrony_mean_s:
        description: (s) Mean delay of movement onset after the beat (negative, it leads the beat).
        type: number
        default: -0.042
      asynchrony_sd_fraction:
        description: Standard deviation of the onset asynchrony as a fraction of the beat interval.
        $ref: "#/$defs/nonnegative"
        default: 0.055
      endpoint_sd_m:
        description: (m) Standard deviation of a planned end point about its marker, per axis.
        $ref: "#/$defs/nonnegative"
        default: 0.001
      hand_mass_kg:
        description: (kg) Mass of hand and forearm moving rigidly with the grip.
        $ref: "#/$defs/positive"
        default: 1.0
      stiffness_n_per_m:
        description: (N/m) K_h, the arm's endpoint stiffness about the planned motion.
        $ref: "#/$defs/nonnegative"
        default: 1000.0
      damping_n_s_per_m:
        description: (N s/m) B_h, the arm's endpoint damping.
        $ref: "#/$defs/nonnegative"
        default: 50.0
      correction_gain_n_per_m_s:
        description: (N/(m s)) K_v, the rate at which visual correction builds force per metre of error.
        $ref: "#/$defs/nonnegative"
        default: 1000.0
      correction_leak_s:
        description: (s) τ_v, the time over which the correction force is released once past the plan.
        $ref: "#/$defs/positive"
        default: 0.1
      max_force_n:
        description: (N) the largest push or pull the hand applies per axis; its force saturates there.
        $ref: "#/$defs/positive"
        default: 386.0
      stop_after_overload_s:
        description: (s) the session stops (written up to then, with the reason) once the force sensor has read beyond its range on an axis for this long in all within stop_within_s.
        $ref: "#/$defs/positive"
        default: 0.05
      stop_within_s:
        description: (s) the window of the stop rule (at least stop_after_overload_s).
        $ref: "#/$defs/positive"
        default: 0.5
