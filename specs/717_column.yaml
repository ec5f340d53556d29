# yaml-language-server: $schema=../docs/fqcheck-spec.schema.json
# Boeing 717 control column redesign: is the new column transparent to pilots?
# Seed paper, 'Boeing 717 / Control Column Redesign'. Example data: examples/717_column
# (generated; the truth of every record is in examples/717_column/README.md and truth.yaml).
fqcheck: 1
title: Boeing 717 control column redesign
aircraft: Boeing 717-200 (example data)
purpose: >-
  Show that the redesigned control column (position sensors, redistributed bob weight)
  is transparent to pilots: its feel-system dynamics and the end-to-end pitch response
  match those of the original column within the MUAD envelopes and far inside the
  variation between flight conditions.
data_date: example data (generated)
settings:
  coherence_threshold: 0.6
  cost: {convention: seed}        # seed Eq. 3: K = 0.02, 20 log-spaced points
  category: B
  aircraft_class: III
datasets:
  orig_climb:
    description: original column, climb
    file: ../examples/717_column/orig_climb.csv
    sample_rate_hz: 50
    channels:
      Fcc:   {column: col_force, units: lb}
      dcc:   {column: col_pos, units: in}
      q:     {column: q, units: deg/s, delay: 0.02}      # IRU synchronisation offset
      theta: {column: theta, units: deg, delay: 0.02}
    segments: [[2.0, 123.0], [131.0, 252.6]]      # two sweeps, concatenated
    condition: {config: climb, altitude_ft: 15000, V_tas_mps: 150.0, weight_lb: 110000, cg_percent_mac: 22.0}
  orig_cruise:
    description: original column, cruise
    file: ../examples/717_column/orig_cruise.csv
    sample_rate_hz: 50
    channels:
      Fcc:   {column: col_force, units: lb}
      dcc:   {column: col_pos, units: in}
      q:     {column: q, units: deg/s, delay: 0.02}      # IRU synchronisation offset
      theta: {column: theta, units: deg, delay: 0.02}
    segments: [[2.0, 125.7], [133.7, 256.4]]      # two sweeps, concatenated
    condition: {config: cruise, altitude_ft: 31000, V_tas_mps: 230.0, weight_lb: 105000, cg_percent_mac: 22.0}
  orig_approach:
    description: original column, approach
    file: ../examples/717_column/orig_approach.csv
    sample_rate_hz: 50
    channels:
      Fcc:   {column: col_force, units: lb}
      dcc:   {column: col_pos, units: in}
      q:     {column: q, units: deg/s, delay: 0.02}      # IRU synchronisation offset
      theta: {column: theta, units: deg, delay: 0.02}
    segments: [[2.0, 118.3], [126.3, 247.9]]      # two sweeps, concatenated
    condition: {config: approach, altitude_ft: 6000, V_tas_mps: 85.0, weight_lb: 100000, cg_percent_mac: 22.0}
  new_climb:
    description: redesigned column, climb
    file: ../examples/717_column/new_climb.csv
    sample_rate_hz: 50
    channels:
      Fcc:   {column: col_force, units: lb}
      dcc:   {column: col_pos, units: in}
      q:     {column: q, units: deg/s, delay: 0.012}      # IRU synchronisation offset
      theta: {column: theta, units: deg, delay: 0.012}
    segments: [[2.0, 120.6], [128.6, 252.3]]      # two sweeps, concatenated
    condition: {config: climb, altitude_ft: 15000, V_tas_mps: 152.0, weight_lb: 106500, cg_percent_mac: 26.0}
  new_cruise:
    description: redesigned column, cruise
    file: ../examples/717_column/new_cruise.csv
    sample_rate_hz: 50
    channels:
      Fcc:   {column: col_force, units: lb}
      dcc:   {column: col_pos, units: in}
      q:     {column: q, units: deg/s, delay: 0.012}      # IRU synchronisation offset
      theta: {column: theta, units: deg, delay: 0.012}
    segments: [[2.0, 121.6], [129.6, 248.6]]      # two sweeps, concatenated
    condition: {config: cruise, altitude_ft: 31000, V_tas_mps: 232.0, weight_lb: 101500, cg_percent_mac: 26.0}
  new_approach:
    description: redesigned column, approach
    file: ../examples/717_column/new_approach.csv
    sample_rate_hz: 50
    channels:
      Fcc:   {column: col_force, units: lb}
      dcc:   {column: col_pos, units: in}
      q:     {column: q, units: deg/s, delay: 0.012}      # IRU synchronisation offset
      theta: {column: theta, units: deg, delay: 0.012}
    segments: [[2.0, 121.2], [129.2, 249.0]]      # two sweeps, concatenated
    condition: {config: approach, altitude_ft: 6000, V_tas_mps: 87.0, weight_lb: 96500, cg_percent_mac: 26.0}
responses:
  col_orig_climb: {dataset: orig_climb, input: Fcc, output: dcc}
  q_orig_climb:   {dataset: orig_climb, input: Fcc, output: q}
  col_orig_cruise: {dataset: orig_cruise, input: Fcc, output: dcc}
  q_orig_cruise:   {dataset: orig_cruise, input: Fcc, output: q}
  col_orig_approach: {dataset: orig_approach, input: Fcc, output: dcc}
  q_orig_approach:   {dataset: orig_approach, input: Fcc, output: q}
  col_new_climb: {dataset: new_climb, input: Fcc, output: dcc}
  q_new_climb:   {dataset: new_climb, input: Fcc, output: q}
  col_new_cruise: {dataset: new_cruise, input: Fcc, output: dcc}
  q_new_cruise:   {dataset: new_cruise, input: Fcc, output: q}
  col_new_approach: {dataset: new_approach, input: Fcc, output: dcc}
  q_new_approach:   {dataset: new_approach, input: Fcc, output: q}
fits:
  # Feel system, seed Eq. 6 over 0.3-30 rad/s (as the seed's SIMONA column fit).
  col_orig_climb: {response: col_orig_climb, form: second_order, range: [0.3, 30]}
  col_orig_cruise: {response: col_orig_cruise, form: second_order, range: [0.3, 30]}
  col_orig_approach: {response: col_orig_approach, form: second_order, range: [0.3, 30]}
  col_new_climb: {response: col_new_climb, form: second_order, range: [0.3, 30]}
  col_new_cruise: {response: col_new_cruise, form: second_order, range: [0.3, 30]}
  col_new_approach: {response: col_new_approach, form: second_order, range: [0.3, 30]}
  # End to end q/Fcc, seed Eq. 4. Phugoid and numerator roots fixed at the airframe's
  # values (the seed fixes the phugoid from a pull-and-release; these records hold none).
  q_orig_climb:
    response: q_orig_climb
    form: pitch_rate_4th
    range: [0.3, 10]
    fixed: {omega_ph: 0.09, zeta_ph: 0.06, inv_T_theta1: 0.0219, inv_T_theta2: 0.95}
  q_orig_cruise:
    response: q_orig_cruise
    form: pitch_rate_4th
    range: [0.3, 10]
    fixed: {omega_ph: 0.055, zeta_ph: 0.04, inv_T_theta1: 0.008687, inv_T_theta2: 0.72}
  q_orig_approach:
    response: q_orig_approach
    form: pitch_rate_4th
    range: [0.3, 10]
    fixed: {omega_ph: 0.16, zeta_ph: 0.08, inv_T_theta1: 0.06547, inv_T_theta2: 0.85}
  q_new_climb:
    response: q_new_climb
    form: pitch_rate_4th
    range: [0.3, 10]
    fixed: {omega_ph: 0.09, zeta_ph: 0.06, inv_T_theta1: 0.02217, inv_T_theta2: 0.9357}
  q_new_cruise:
    response: q_new_cruise
    form: pitch_rate_4th
    range: [0.3, 10]
    fixed: {omega_ph: 0.055, zeta_ph: 0.04, inv_T_theta1: 0.008786, inv_T_theta2: 0.7092}
  q_new_approach:
    response: q_new_approach
    form: pitch_rate_4th
    range: [0.3, 10]
    fixed: {omega_ph: 0.16, zeta_ph: 0.08, inv_T_theta1: 0.06655, inv_T_theta2: 0.8373}
checks:
  - {criterion: muad, fit: col_orig_climb}
  - {criterion: muad, fit: q_orig_climb}
  - {criterion: equivalent_time_delay, fit: q_orig_climb}
  - {criterion: muad, fit: col_orig_cruise}
  - {criterion: muad, fit: q_orig_cruise}
  - {criterion: equivalent_time_delay, fit: q_orig_cruise}
  - {criterion: muad, fit: col_orig_approach}
  - {criterion: muad, fit: q_orig_approach}
  - {criterion: equivalent_time_delay, fit: q_orig_approach}
  - {criterion: muad, fit: col_new_climb}
  - {criterion: muad, fit: q_new_climb}
  - {criterion: equivalent_time_delay, fit: q_new_climb}
  - {criterion: muad, fit: col_new_cruise}
  - {criterion: muad, fit: q_new_cruise}
  - {criterion: equivalent_time_delay, fit: q_new_cruise}
  - {criterion: muad, fit: col_new_approach}
  - {criterion: muad, fit: q_new_approach}
  - {criterion: equivalent_time_delay, fit: q_new_approach}
comparisons:
  - {id: column_climb, kind: redesign_transparency, baseline: col_orig_climb, candidate: col_new_climb}
  - {id: column_cruise, kind: redesign_transparency, baseline: col_orig_cruise, candidate: col_new_cruise}
  - {id: column_approach, kind: redesign_transparency, baseline: col_orig_approach, candidate: col_new_approach}
  - {id: end_to_end_climb, kind: redesign_transparency, baseline: q_orig_climb, candidate: q_new_climb, spread: [q_orig_cruise, q_orig_approach]}
  - {id: end_to_end_cruise, kind: redesign_transparency, baseline: q_orig_cruise, candidate: q_new_cruise, spread: [q_orig_climb, q_orig_approach]}
  - {id: end_to_end_approach, kind: redesign_transparency, baseline: q_orig_approach, candidate: q_new_approach, spread: [q_orig_climb, q_orig_cruise]}
