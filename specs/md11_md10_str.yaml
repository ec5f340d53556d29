# yaml-language-server: $schema=../docs/fqcheck-spec.schema.json
# MD-11 with LASE vs MD-10 at the same flight condition: same type rating.
# Seed paper, 'MD-10/MD-11 Same Type Rating'. Example data: examples/md11_md10_str
# (generated; the truth of every record is in examples/md11_md10_str/README.md and truth.yaml).
fqcheck: 1
title: MD-11 (LASE) and MD-10 same type rating
aircraft: MD-11 with LASE and MD-10 (example data)
purpose: >-
  Show that the MD-11 with LASE and the MD-10 have no perceptible difference in pitch
  handling at the same flight condition: end-to-end pitch-rate responses, their LOES
  parameters (seed Eq. 4) and the CAP, equivalent time delay and bandwidth criteria side
  by side.
data_date: example data (generated)
settings:
  coherence_threshold: 0.6
  cost: {convention: seed}        # seed Eq. 3: K = 0.02, 20 log-spaced points
  category: C
  aircraft_class: III
datasets:
  md11:
    description: MD-11 with LASE, aft c.g.
    file: ../examples/md11_md10_str/md11_lase.csv
    sample_rate_hz: 50
    channels:
      Fcc:   {column: col_force, units: lb}
      q:     {column: q, units: deg/s}
      theta: {column: theta, units: deg}
    segments: [[2.0, 117.8], [123.8, 240.1]]      # two sweeps, concatenated
    condition: {config: approach flaps 15, altitude_ft: 10000, V_tas_mps: 140.0, weight_lb: 430000, cg_percent_mac: 32.0}
  md10:
    description: MD-10 (DC-10 converted), dedicated flight-test aircraft
    file: ../examples/md11_md10_str/md10.csv
    sample_rate_hz: 50
    channels:
      Fcc:   {column: col_force, units: lb}
      q:     {column: q, units: deg/s}
      theta: {column: theta, units: deg}
    segments: [[2.0, 116.9], [122.9, 238.2]]
    condition: {config: approach flaps 15, altitude_ft: 10000, V_tas_mps: 140.0, weight_lb: 400000, cg_percent_mac: 25.0}
responses:
  q_md11:     {dataset: md11, input: Fcc, output: q, omega: {min: 0.2, max: 12}}
  theta_md11: {dataset: md11, input: Fcc, output: theta, omega: {min: 0.2, max: 12}}
  q_md10:     {dataset: md10, input: Fcc, output: q, omega: {min: 0.2, max: 12}}
  theta_md10: {dataset: md10, input: Fcc, output: theta, omega: {min: 0.2, max: 12}}
fits:
  # seed Eq. 4, end to end q/Fcc; phugoid and numerator roots fixed at each airframe's
  # values (examples/md11_md10_str/README.md); K, omega_sp, zeta_sp, tau free
  md11:
    response: q_md11
    form: pitch_rate_4th
    range: [0.3, 10]
    fixed: {omega_ph: 0.1, zeta_ph: 0.07, inv_T_theta1: 0.03179, inv_T_theta2: 0.79}
  md10:
    response: q_md10
    form: pitch_rate_4th
    range: [0.3, 10]
    fixed: {omega_ph: 0.1, zeta_ph: 0.07, inv_T_theta1: 0.03188, inv_T_theta2: 0.80}
checks:
  - {criterion: muad, fit: md11}
  - {criterion: muad, fit: md10}
  - {criterion: cap, fit: md11}
  - {criterion: cap, fit: md10}
  - {criterion: equivalent_time_delay, fit: md11, required_level: 2}
  - {criterion: equivalent_time_delay, fit: md10, required_level: 2}
  - {criterion: bandwidth, response: theta_md11}
  - {criterion: bandwidth, response: theta_md10}
comparisons:
  # "No perceptible difference": inside MUAD, no criterion Level change, and no difference
  # the data resolve beyond these tolerances (the analyst's choice for this example: 10 %
  # on the LOES parameters, 20 % on criterion values such as CAP ~ omega_sp^2).
  - id: str_pitch_rate
    kind: same_type_rating
    baseline: md11
    candidate: md10
    tolerances: &str {param_rel: 0.10, criteria_rel: 0.20}
  - id: str_attitude_bandwidth
    kind: same_type_rating
    baseline: theta_md11
    candidate: theta_md10
    tolerances: *str
