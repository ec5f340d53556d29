# yaml-language-server: $schema=../docs/fqcheck-spec.schema.json
# TIFS Generic Large Transport (GLT) experiment: model and TIFS responses, model following.
# Seed paper, 'TIFS Experiments' (Table 1, Figs. 2-4). Example data: examples/tifs_glt
# (generated; the truth of every record is in examples/tifs_glt/README.md and truth.yaml).
fqcheck: 1
title: TIFS GLT model and model-following appraisal
aircraft: USAF/Calspan Total In-Flight Simulator, GLT configuration (example data)
purpose: >-
  Verify that the model computer reproduces the GLT design dynamics (omega_sp 1.225 rad/s,
  zeta_sp 0.7, tau 0.125 s) and that the TIFS reproduces them: LOES fits of q_model/col_pos
  and q_tifs/col_pos with seed Eq. 4, phugoid and numerator zeros fixed at the design,
  omega_sp, zeta_sp and tau free; and appraise the TIFS model following by the error
  between the model and TIFS pitch-rate responses against the MUAD envelopes.
data_date: example data (generated)
settings:
  coherence_threshold: 0.6
  cost: {convention: seed}        # seed Eq. 3: K = 0.02, 20 log-spaced points
  category: C
  aircraft_class: III
datasets:
  glt:
    description: piloted sweeps, model computer and TIFS pitch rates as recorded
    file: ../examples/tifs_glt/glt_sweeps.csv
    sample_rate_hz: 50
    channels:
      dcc:     {column: col_pos, units: in}
      q_model: {column: q_model, units: deg/s}   # as recorded (0.025 s late, not corrected,
      q_tifs:  {column: q_tifs, units: deg/s}    # as in the seed's Table 1)
    segments: [[2.0, 114.3], [122.3, 241.3]]
    condition: {config: GLT approach, V_tas_mps: 80.0}
  glt_sync:
    description: the same record with the q_model recording delay (0.025 s) removed
    file: ../examples/tifs_glt/glt_sweeps.csv
    sample_rate_hz: 50
    channels:
      dcc:     {column: col_pos, units: in}
      q_model: {column: q_model, units: deg/s, delay: 0.025}
    segments: [[2.0, 114.3], [122.3, 241.3]]
    condition: {config: GLT approach, V_tas_mps: 80.0}
  design:
    description: GLT design (seed Table 1), seed Eq. 4 with this example's phugoid and zeros
    model:
      num: [3.75, 2.4, 0.09, 0.0]
      den: [1.0, 1.731, 1.538065, 0.04116, 0.01500625]
      delay: 0.125
    condition: {config: GLT approach, V_tas_mps: 80.0}
responses:
  q_model: {dataset: glt, input: dcc, output: q_model, omega: {min: 0.2, max: 12}}
  q_tifs:  {dataset: glt, input: dcc, output: q_tifs, omega: {min: 0.2, max: 12}}
  q_model_sync: {dataset: glt_sync, input: dcc, output: q_model, omega: {min: 0.2, max: 12}}
  q_design: {dataset: design, omega: {min: 0.2, max: 12}}
fits:
  # Eq. 4, phugoid and both zeros fixed at the design; K, omega_sp, zeta_sp, tau free
  design:
    response: q_design
    form: pitch_rate_4th
    range: [0.3, 10]
    fixed: &glt_fixed {omega_ph: 0.1, zeta_ph: 0.08, inv_T_theta1: 0.04, inv_T_theta2: 0.6}
  q_model:
    response: q_model
    form: pitch_rate_4th
    range: [0.3, 10]
    fixed: *glt_fixed
  q_tifs:
    response: q_tifs
    form: pitch_rate_4th
    range: [0.3, 10]
    fixed: *glt_fixed
checks:
  - {criterion: muad, fit: q_model}
  - {criterion: muad, fit: q_tifs}
  - {criterion: cap, fit: design}
  - {criterion: cap, fit: q_model}
  - {criterion: cap, fit: q_tifs}
  - {criterion: equivalent_time_delay, fit: design}
  - {criterion: equivalent_time_delay, fit: q_model}
  - {criterion: equivalent_time_delay, fit: q_tifs}
comparisons:
  # Table 1: does each row reproduce the design? Differences the data resolve and larger
  # than these tolerances are failures (the seed attributes the delay error to data
  # asynchronisation and judges its effect minimal; fqcheck reports it).
  - id: model_vs_design
    kind: model_validation
    baseline: design
    candidate: q_model
    tolerances: &table1 {param_rel: {K: 0.1, omega_sp: 0.05}, param_abs: {zeta_sp: 0.05, tau: 0.03}}
  - id: tifs_vs_design
    kind: model_validation
    baseline: design
    candidate: q_tifs
    tolerances: *table1
  # Fig. 4: the error q_tifs/q_model (model recording delay removed) against MUAD; the
  # pilot controls pitch rate below about 2.5 rad/s (seed: "minimal up to around 2 1/2").
  - id: following_q
    kind: model_following
    baseline: q_model_sync
    candidate: q_tifs
    tolerances: {required_band: [0.3, 2.5], band: [0.3, 10]}
