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
    nz:    {column: nz, units: g}
dataset_defaults: {sample_rate_hz: 50, channel_set: column}
test_matrix:
  # release / end: the pull-and-release and the start of the repeat sweep, read off the
  # col_force trace (s); the IRU delay from each aircraft's instrumentation calibration
  columns: [id, file, description, config, altitude_ft, V_tas_mps, weight_lb,
            cg_percent_mac, channels.q.delay, channels.theta.delay, release, end]
  rule_columns: [release, end]
  points:
    - [orig_climb, ../../examples/717_column/orig_climb.csv, "original column, climb (sweep, pull-and-release, repeat sweep)", climb, 15000, 150.0, 110000, 22.0, 0.02, 0.02, 134.3, 271.2]
    - [orig_cruise, ../../examples/717_column/orig_cruise.csv, "original column, cruise (sweep, pull-and-release, repeat sweep)", cruise, 31000, 230.0, 105000, 22.0, 0.02, 0.02, 137.0, 333.9]
    - [orig_approach, ../../examples/717_column/orig_approach.csv, "original column, approach (sweep, pull-and-release, repeat sweep)", approach, 6000, 85.0, 100000, 22.0, 0.02, 0.02, 129.6, 216.5]
    - [new_climb, ../../examples/717_column/new_climb.csv, "redesigned column, climb (sweep, pull-and-release, repeat sweep)", climb, 15000, 152.0, 106500, 26.0, 0.012, 0.012, 131.9, 268.9]
    - [new_cruise, ../../examples/717_column/new_cruise.csv, "redesigned column, cruise (sweep, pull-and-release, repeat sweep)", cruise, 31000, 232.0, 101500, 26.0, 0.012, 0.012, 132.9, 329.9]
    - [new_approach, ../../examples/717_column/new_approach.csv, "redesigned column, approach (sweep, pull-and-release, repeat sweep)", approach, 6000, 87.0, 96500, 26.0, 0.012, 0.012, 132.6, 219.5]
  phugoid:
    "{id}": {channel: theta, release: "{release}", end: "{end}"}
  responses:
    "col_{id}": {input: Fcc, output: dcc}
    "q_{id}": {input: Fcc, output: q}
    "qx_{id}": {input: dcc, output: q}
    "nzx_{id}": {input: dcc, output: nz}
  fits:
    "col_{id}": {response: "col_{id}", form: second_order, range: [0.3, 30]}
    "sp_{id}":
      responses: ["qx_{id}", "nzx_{id}"]
      form: [pitch_rate_4th, normal_accel_4th]
      range: [0.3, 10]
      share: [tau]
      fixed: {omega_ph: "phugoid.{id}.omega", zeta_ph: "phugoid.{id}.zeta", inv_T_nz2: 0.0}
      bounds: {inv_T_nz1: [-50, -0.3]}
    "q_{id}":
      response: "q_{id}"
      form: pitch_rate_4th
      range: [0.3, 10]
      fixed: {omega_ph: "phugoid.{id}.omega", zeta_ph: "phugoid.{id}.zeta",
              inv_T_theta1: "fits.sp_{id}.inv_T_theta1", inv_T_theta2: "fits.sp_{id}.inv_T_theta2"}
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
