# yaml-language-server: $schema=../docs/fqcheck-spec.schema.json
# Boeing 717 control column redesign: is the new column transparent to pilots?
# Seed paper, 'Boeing 717 / Control Column Redesign'. Example data: examples/717_column
# (generated; the truth of every record is in examples/717_column/README.md and truth.yaml).
#
# Every record follows the seed's procedure: a sweep, the phugoid pull-and-release, the repeat
# sweep. Nothing in the fits below is taken from the generator's truth: each fixed value is a
# structural zero or a result this campaign identifies from the same record.
# - col_<side>_<cond>: the feel system, seed Eq. 6 over 0.3-30 rad/s (as the seed's SIMONA
#   column fit); everything free.
# - phugoid.<side>_<cond>: omega_ph, zeta_ph from the free response of theta after the release
#   (from 3 s after the release, when the short-period transient is over, to the start of the
#   repeat sweep; times read off the col_force trace).
# - sp_<side>_<cond>: seed Eqs. 4 and 5 fitted simultaneously to q/col_pos and nz/col_pos
#   (shared denominator, one delay: share: [tau], q's IRU lag removed and nz synchronous)
#   for the pitch zeros 1/T_theta1 and 1/T_theta2 of the airframe the column drives;
#   phugoid fixed from the pull-and-release, nz's zero at s = 0 fixed
#   (structural: a held column leaves 1 g flight once the phugoid has settled), its tail-lift
#   zero searched on the right half plane.
# - q_<side>_<cond>: seed Eq. 4 on the end-to-end q/col_force (0.3-10 rad/s), the response the
#   pilot feels and the one compared; phugoid and both pitch zeros fixed at the values
#   identified above, K, omega_sp, zeta_sp, tau free.
# Whole records (no segments): sweeps, pull-and-release and trim were flown continuously.
# q and theta lag 0.020 s on the original aircraft and 0.012 s on the new one (IRU
# synchronisation offsets from each aircraft's instrumentation calibration, README): removed
# with the channel delay before any equivalent delay is fitted.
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
    description: original column, climb (sweep, pull-and-release, repeat sweep)
    file: ../examples/717_column/orig_climb.csv
    sample_rate_hz: 50
    channels:
      Fcc:   {column: col_force, units: lb}
      dcc:   {column: col_pos, units: in}
      q:     {column: q, units: deg/s, delay: 0.02}      # IRU synchronisation offset
      theta: {column: theta, units: deg, delay: 0.02}
      nz:    {column: nz, units: g}
    condition: {config: climb, altitude_ft: 15000, V_tas_mps: 150.0, weight_lb: 110000, cg_percent_mac: 22.0}
  orig_cruise:
    description: original column, cruise (sweep, pull-and-release, repeat sweep)
    file: ../examples/717_column/orig_cruise.csv
    sample_rate_hz: 50
    channels:
      Fcc:   {column: col_force, units: lb}
      dcc:   {column: col_pos, units: in}
      q:     {column: q, units: deg/s, delay: 0.02}      # IRU synchronisation offset
      theta: {column: theta, units: deg, delay: 0.02}
      nz:    {column: nz, units: g}
    condition: {config: cruise, altitude_ft: 31000, V_tas_mps: 230.0, weight_lb: 105000, cg_percent_mac: 22.0}
  orig_approach:
    description: original column, approach (sweep, pull-and-release, repeat sweep)
    file: ../examples/717_column/orig_approach.csv
    sample_rate_hz: 50
    channels:
      Fcc:   {column: col_force, units: lb}
      dcc:   {column: col_pos, units: in}
      q:     {column: q, units: deg/s, delay: 0.02}      # IRU synchronisation offset
      theta: {column: theta, units: deg, delay: 0.02}
      nz:    {column: nz, units: g}
    condition: {config: approach, altitude_ft: 6000, V_tas_mps: 85.0, weight_lb: 100000, cg_percent_mac: 22.0}
  new_climb:
    description: redesigned column, climb (sweep, pull-and-release, repeat sweep)
    file: ../examples/717_column/new_climb.csv
    sample_rate_hz: 50
    channels:
      Fcc:   {column: col_force, units: lb}
      dcc:   {column: col_pos, units: in}
      q:     {column: q, units: deg/s, delay: 0.012}      # IRU synchronisation offset
      theta: {column: theta, units: deg, delay: 0.012}
      nz:    {column: nz, units: g}
    condition: {config: climb, altitude_ft: 15000, V_tas_mps: 152.0, weight_lb: 106500, cg_percent_mac: 26.0}
  new_cruise:
    description: redesigned column, cruise (sweep, pull-and-release, repeat sweep)
    file: ../examples/717_column/new_cruise.csv
    sample_rate_hz: 50
    channels:
      Fcc:   {column: col_force, units: lb}
      dcc:   {column: col_pos, units: in}
      q:     {column: q, units: deg/s, delay: 0.012}      # IRU synchronisation offset
      theta: {column: theta, units: deg, delay: 0.012}
      nz:    {column: nz, units: g}
    condition: {config: cruise, altitude_ft: 31000, V_tas_mps: 232.0, weight_lb: 101500, cg_percent_mac: 26.0}
  new_approach:
    description: redesigned column, approach (sweep, pull-and-release, repeat sweep)
    file: ../examples/717_column/new_approach.csv
    sample_rate_hz: 50
    channels:
      Fcc:   {column: col_force, units: lb}
      dcc:   {column: col_pos, units: in}
      q:     {column: q, units: deg/s, delay: 0.012}      # IRU synchronisation offset
      theta: {column: theta, units: deg, delay: 0.012}
      nz:    {column: nz, units: g}
    condition: {config: approach, altitude_ft: 6000, V_tas_mps: 87.0, weight_lb: 96500, cg_percent_mac: 26.0}
phugoid:
  orig_climb: {dataset: orig_climb, channel: theta, release: 134.3, end: 271.2}
  orig_cruise: {dataset: orig_cruise, channel: theta, release: 137.0, end: 333.9}
  orig_approach: {dataset: orig_approach, channel: theta, release: 129.6, end: 216.5}
  new_climb: {dataset: new_climb, channel: theta, release: 131.9, end: 268.9}
  new_cruise: {dataset: new_cruise, channel: theta, release: 132.9, end: 329.9}
  new_approach: {dataset: new_approach, channel: theta, release: 132.6, end: 219.5}
responses:
  col_orig_climb: {dataset: orig_climb, input: Fcc, output: dcc}
  q_orig_climb:   {dataset: orig_climb, input: Fcc, output: q}
  qx_orig_climb:  {dataset: orig_climb, input: dcc, output: q}
  nzx_orig_climb: {dataset: orig_climb, input: dcc, output: nz}
  col_orig_cruise: {dataset: orig_cruise, input: Fcc, output: dcc}
  q_orig_cruise:   {dataset: orig_cruise, input: Fcc, output: q}
  qx_orig_cruise:  {dataset: orig_cruise, input: dcc, output: q}
  nzx_orig_cruise: {dataset: orig_cruise, input: dcc, output: nz}
  col_orig_approach: {dataset: orig_approach, input: Fcc, output: dcc}
  q_orig_approach:   {dataset: orig_approach, input: Fcc, output: q}
  qx_orig_approach:  {dataset: orig_approach, input: dcc, output: q}
  nzx_orig_approach: {dataset: orig_approach, input: dcc, output: nz}
  col_new_climb: {dataset: new_climb, input: Fcc, output: dcc}
  q_new_climb:   {dataset: new_climb, input: Fcc, output: q}
  qx_new_climb:  {dataset: new_climb, input: dcc, output: q}
  nzx_new_climb: {dataset: new_climb, input: dcc, output: nz}
  col_new_cruise: {dataset: new_cruise, input: Fcc, output: dcc}
  q_new_cruise:   {dataset: new_cruise, input: Fcc, output: q}
  qx_new_cruise:  {dataset: new_cruise, input: dcc, output: q}
  nzx_new_cruise: {dataset: new_cruise, input: dcc, output: nz}
  col_new_approach: {dataset: new_approach, input: Fcc, output: dcc}
  q_new_approach:   {dataset: new_approach, input: Fcc, output: q}
  qx_new_approach:  {dataset: new_approach, input: dcc, output: q}
  nzx_new_approach: {dataset: new_approach, input: dcc, output: nz}
fits:
  # Per record: the feel system (seed Eq. 6, 0.3-30 rad/s, everything free); the airframe
  # the column drives, q and nz to column position simultaneously (seed Eqs. 4 and 5); the
  # end-to-end q/Fcc (seed Eq. 4) with the phugoid and both pitch zeros as identified.
  col_orig_climb: {response: col_orig_climb, form: second_order, range: [0.3, 30]}
  sp_orig_climb:
    responses: [qx_orig_climb, nzx_orig_climb]
    form: [pitch_rate_4th, normal_accel_4th]
    range: [0.3, 10]
    share: [tau]                  # one airframe delay: q and nz are synchronous
    fixed: {omega_ph: phugoid.orig_climb.omega, zeta_ph: phugoid.orig_climb.zeta, inv_T_nz2: 0.0}
    bounds: {inv_T_nz1: [-50, -0.3]}
  q_orig_climb:
    response: q_orig_climb
    form: pitch_rate_4th
    range: [0.3, 10]
    fixed: {omega_ph: phugoid.orig_climb.omega, zeta_ph: phugoid.orig_climb.zeta,
            inv_T_theta1: fits.sp_orig_climb.inv_T_theta1, inv_T_theta2: fits.sp_orig_climb.inv_T_theta2}
  col_orig_cruise: {response: col_orig_cruise, form: second_order, range: [0.3, 30]}
  sp_orig_cruise:
    responses: [qx_orig_cruise, nzx_orig_cruise]
    form: [pitch_rate_4th, normal_accel_4th]
    range: [0.3, 10]
    share: [tau]                  # one airframe delay: q and nz are synchronous
    fixed: {omega_ph: phugoid.orig_cruise.omega, zeta_ph: phugoid.orig_cruise.zeta, inv_T_nz2: 0.0}
    bounds: {inv_T_nz1: [-50, -0.3]}
  q_orig_cruise:
    response: q_orig_cruise
    form: pitch_rate_4th
    range: [0.3, 10]
    fixed: {omega_ph: phugoid.orig_cruise.omega, zeta_ph: phugoid.orig_cruise.zeta,
            inv_T_theta1: fits.sp_orig_cruise.inv_T_theta1, inv_T_theta2: fits.sp_orig_cruise.inv_T_theta2}
  col_orig_approach: {response: col_orig_approach, form: second_order, range: [0.3, 30]}
  sp_orig_approach:
    responses: [qx_orig_approach, nzx_orig_approach]
    form: [pitch_rate_4th, normal_accel_4th]
    range: [0.3, 10]
    share: [tau]                  # one airframe delay: q and nz are synchronous
    fixed: {omega_ph: phugoid.orig_approach.omega, zeta_ph: phugoid.orig_approach.zeta, inv_T_nz2: 0.0}
    bounds: {inv_T_nz1: [-50, -0.3]}
  q_orig_approach:
    response: q_orig_approach
    form: pitch_rate_4th
    range: [0.3, 10]
    fixed: {omega_ph: phugoid.orig_approach.omega, zeta_ph: phugoid.orig_approach.zeta,
            inv_T_theta1: fits.sp_orig_approach.inv_T_theta1, inv_T_theta2: fits.sp_orig_approach.inv_T_theta2}
  col_new_climb: {response: col_new_climb, form: second_order, range: [0.3, 30]}
  sp_new_climb:
    responses: [qx_new_climb, nzx_new_climb]
    form: [pitch_rate_4th, normal_accel_4th]
    range: [0.3, 10]
    share: [tau]                  # one airframe delay: q and nz are synchronous
    fixed: {omega_ph: phugoid.new_climb.omega, zeta_ph: phugoid.new_climb.zeta, inv_T_nz2: 0.0}
    bounds: {inv_T_nz1: [-50, -0.3]}
  q_new_climb:
    response: q_new_climb
    form: pitch_rate_4th
    range: [0.3, 10]
    fixed: {omega_ph: phugoid.new_climb.omega, zeta_ph: phugoid.new_climb.zeta,
            inv_T_theta1: fits.sp_new_climb.inv_T_theta1, inv_T_theta2: fits.sp_new_climb.inv_T_theta2}
  col_new_cruise: {response: col_new_cruise, form: second_order, range: [0.3, 30]}
  sp_new_cruise:
    responses: [qx_new_cruise, nzx_new_cruise]
    form: [pitch_rate_4th, normal_accel_4th]
    range: [0.3, 10]
    share: [tau]                  # one airframe delay: q and nz are synchronous
    fixed: {omega_ph: phugoid.new_cruise.omega, zeta_ph: phugoid.new_cruise.zeta, inv_T_nz2: 0.0}
    bounds: {inv_T_nz1: [-50, -0.3]}
  q_new_cruise:
    response: q_new_cruise
    form: pitch_rate_4th
    range: [0.3, 10]
    fixed: {omega_ph: phugoid.new_cruise.omega, zeta_ph: phugoid.new_cruise.zeta,
            inv_T_theta1: fits.sp_new_cruise.inv_T_theta1, inv_T_theta2: fits.sp_new_cruise.inv_T_theta2}
  col_new_approach: {response: col_new_approach, form: second_order, range: [0.3, 30]}
  sp_new_approach:
    responses: [qx_new_approach, nzx_new_approach]
    form: [pitch_rate_4th, normal_accel_4th]
    range: [0.3, 10]
    share: [tau]                  # one airframe delay: q and nz are synchronous
    fixed: {omega_ph: phugoid.new_approach.omega, zeta_ph: phugoid.new_approach.zeta, inv_T_nz2: 0.0}
    bounds: {inv_T_nz1: [-50, -0.3]}
  q_new_approach:
    response: q_new_approach
    form: pitch_rate_4th
    range: [0.3, 10]
    fixed: {omega_ph: phugoid.new_approach.omega, zeta_ph: phugoid.new_approach.zeta,
            inv_T_theta1: fits.sp_new_approach.inv_T_theta1, inv_T_theta2: fits.sp_new_approach.inv_T_theta2}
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
