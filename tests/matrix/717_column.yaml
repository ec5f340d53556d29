# yaml-language-server: $schema=../../docs/fqcheck-spec.schema.json
# specs/717_column.yaml as a test matrix: one row per test point, the rules once.
# tests/matrix/test_matrix.py runs both and requires identical results.json.
fqcheck: 1
title: Boeing 717 control column redesign
aircraft: Boeing 717-200 (example data)
purpose: >-
  Show that the redesigned control column (position sensors, redistributed bob weight)
  is transparent to pilots: its feel-system dynamics and the end-to-end pitch response
  match those of the original column within the MUAD envelopes and far inside the
  variation between flight conditions.
data_date: example data (generated)
allow_outside_paths: true       # the example data live under examples/, beside tests/
settings:
  coherence_threshold: 0.6
  cost: {convention: seed}
  category: B
  aircraft_class: III
channel_sets:
  column:
    Fcc:   {column: col_force, units: lb}
    dcc:   {column: col_pos, units: in}
    q:     {column: q, units: deg/s}
    theta: {column: theta, units: deg}
dataset_defaults: {sample_rate_hz: 50, channel_set: column}
test_matrix:
  columns: [id, file, description, segments, config, altitude_ft, V_tas_mps, weight_lb,
            cg_percent_mac, channels.q.delay, channels.theta.delay,
            omega_ph, zeta_ph, inv_T_theta1, inv_T_theta2]
  rule_columns: [omega_ph, zeta_ph, inv_T_theta1, inv_T_theta2]
  points:
    - [orig_climb, ../../examples/717_column/orig_climb.csv, "original column, climb", [[2.0, 123.0], [131.0, 252.6]], climb, 15000, 150.0, 110000, 22.0, 0.02, 0.02, 0.09, 0.06, 0.0219, 0.95]
    - [orig_cruise, ../../examples/717_column/orig_cruise.csv, "original column, cruise", [[2.0, 125.7], [133.7, 256.4]], cruise, 31000, 230.0, 105000, 22.0, 0.02, 0.02, 0.055, 0.04, 0.008687, 0.72]
    - [orig_approach, ../../examples/717_column/orig_approach.csv, "original column, approach", [[2.0, 118.3], [126.3, 247.9]], approach, 6000, 85.0, 100000, 22.0, 0.02, 0.02, 0.16, 0.08, 0.06547, 0.85]
    - [new_climb, ../../examples/717_column/new_climb.csv, "redesigned column, climb", [[2.0, 120.6], [128.6, 252.3]], climb, 15000, 152.0, 106500, 26.0, 0.012, 0.012, 0.09, 0.06, 0.02217, 0.9357]
    - [new_cruise, ../../examples/717_column/new_cruise.csv, "redesigned column, cruise", [[2.0, 121.6], [129.6, 248.6]], cruise, 31000, 232.0, 101500, 26.0, 0.012, 0.012, 0.055, 0.04, 0.008786, 0.7092]
    - [new_approach, ../../examples/717_column/new_approach.csv, "redesigned column, approach", [[2.0, 121.2], [129.2, 249.0]], approach, 6000, 87.0, 96500, 26.0, 0.012, 0.012, 0.16, 0.08, 0.06655, 0.8373]
  responses:
    "col_{id}": {input: Fcc, output: dcc}
    "q_{id}": {input: Fcc, output: q}
  fits:
    "col_{id}": {response: "col_{id}", form: second_order, range: [0.3, 30]}
    "q_{id}":
      response: "q_{id}"
      form: pitch_rate_4th
      range: [0.3, 10]
      fixed: {omega_ph: "{omega_ph}", zeta_ph: "{zeta_ph}", inv_T_theta1: "{inv_T_theta1}",
              inv_T_theta2: "{inv_T_theta2}"}
  checks:
    - {criterion: muad, fit: "col_{id}"}
    - {criterion: muad, fit: "q_{id}"}
    - {criterion: equivalent_time_delay, fit: "q_{id}"}
  comparisons:
    - {id: "column_{config}", kind: redesign_transparency, where: {id: "new_*"},
       baseline: "col_orig_{config}", candidate: "col_{id}"}
    - {id: "end_to_end_{config}", kind: redesign_transparency, where: {id: "new_*"},
       baseline: "q_orig_{config}", candidate: "q_{id}",
       spread: {each: "q_{id}", where: {id: "orig_*"}, unless: {config: "{config}"}}}
