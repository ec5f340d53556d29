# yaml-language-server: $schema=../docs/fqcheck-spec.schema.json
# MD-11 with LASE vs MD-10 at the same flight condition: same type rating.
# Seed paper, 'MD-10/MD-11 Same Type Rating'. Example data: examples/md11_md10_str
# (generated; the truth of every record is in examples/md11_md10_str/README.md and truth.yaml).
#
# Each record follows the seed's procedure (a sweep, the phugoid pull-and-release, the repeat
# sweep), and each aircraft is identified from its own data only; nothing below is taken from
# the generator's truth.
# - phugoid.<aircraft>: omega_ph, zeta_ph from the free response of theta after the release
#   (from 3 s after it, when the short-period transient is over, to the start of the repeat
#   sweep; times read off the col_force trace).
# - sp_<aircraft>: seed Eqs. 4 and 5 fitted simultaneously to q/col_pos and nz/col_pos (shared
#   denominator and one delay, share: [tau]: the data are synchronous; the MD-11 record is
#   the closed loop with LASE, so this is the augmented
#   aircraft the column drives) for its pitch zeros; phugoid fixed from the pull-and-release,
#   nz's zero at s = 0 fixed (structural: a held column leaves 1 g flight once the phugoid
#   has settled), its tail-lift zero searched on the right half plane.
# - md11, md10: seed Eq. 4 on the end-to-end q/col_force (0.3-10 rad/s), the response the
#   pilot feels and the one compared; phugoid and both pitch zeros fixed at each aircraft's
#   values identified above, K, omega_sp, zeta_sp, tau free. CAP is read from these
#   end-to-end equivalent systems (omega_sp of q/col_force, 1/T_theta2 with its standard
#   error from sp_<aircraft>), so that the comparison puts the two CAPs side by side.
# Whole records (no segments): sweeps, pull-and-release and trim were flown continuously.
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
    description: MD-11 with LASE, aft c.g. (sweep, pull-and-release, repeat sweep)
    file: ../examples/md11_md10_str/md11_lase.csv
    sample_rate_hz: 50
    channels:
      Fcc:   {column: col_force, units: lb}
      dcc:   {column: col_pos, units: in}
      q:     {column: q, units: deg/s}
      theta: {column: theta, units: deg}
      nz:    {column: nz, units: g}
    condition: {config: approach flaps 15, altitude_ft: 10000, V_tas_mps: 140.0, weight_lb: 430000, cg_percent_mac: 32.0}
  md10:
    description: MD-10 (DC-10 converted), dedicated flight-test aircraft (sweep, pull-and-release, repeat sweep)
    file: ../examples/md11_md10_str/md10.csv
    sample_rate_hz: 50
    channels:
      Fcc:   {column: col_force, units: lb}
      dcc:   {column: col_pos, units: in}
      q:     {column: q, units: deg/s}
      theta: {column: theta, units: deg}
      nz:    {column: nz, units: g}
    condition: {config: approach flaps 15, altitude_ft: 10000, V_tas_mps: 140.0, weight_lb: 400000, cg_percent_mac: 25.0}
phugoid:
  md11: {dataset: md11, channel: theta, release: 128.1, end: 255.0}
  md10: {dataset: md10, channel: theta, release: 127.2, end: 254.2}
responses:
  q_md11:     {dataset: md11, input: Fcc, output: q, omega: {min: 0.2, max: 12}}
  theta_md11: {dataset: md11, input: Fcc, output: theta, omega: {min: 0.2, max: 12}}
  qx_md11:    {dataset: md11, input: dcc, output: q}
  nzx_md11:   {dataset: md11, input: dcc, output: nz}
  q_md10:     {dataset: md10, input: Fcc, output: q, omega: {min: 0.2, max: 12}}
  theta_md10: {dataset: md10, input: Fcc, output: theta, omega: {min: 0.2, max: 12}}
  qx_md10:    {dataset: md10, input: dcc, output: q}
  nzx_md10:   {dataset: md10, input: dcc, output: nz}
fits:
  # the aircraft the column drives: q and nz to column position (seed Eqs. 4 and 5)
  sp_md11:
    responses: [qx_md11, nzx_md11]
    form: [pitch_rate_4th, normal_accel_4th]
    range: [0.3, 10]
    share: [tau]                  # one airframe delay: q and nz are synchronous
    fixed: {omega_ph: phugoid.md11.omega, zeta_ph: phugoid.md11.zeta, inv_T_nz2: 0.0}
    bounds: &nz_rhp {inv_T_nz1: [-50, -0.3]}
  sp_md10:
    responses: [qx_md10, nzx_md10]
    form: [pitch_rate_4th, normal_accel_4th]
    range: [0.3, 10]
    share: [tau]                  # one airframe delay: q and nz are synchronous
    fixed: {omega_ph: phugoid.md10.omega, zeta_ph: phugoid.md10.zeta, inv_T_nz2: 0.0}
    bounds: *nz_rhp
  # seed Eq. 4, end to end q/Fcc; phugoid and numerator roots as identified above
  md11:
    response: q_md11
    form: pitch_rate_4th
    range: [0.3, 10]
    fixed: {omega_ph: phugoid.md11.omega, zeta_ph: phugoid.md11.zeta,
            inv_T_theta1: fits.sp_md11.inv_T_theta1, inv_T_theta2: fits.sp_md11.inv_T_theta2}
  md10:
    response: q_md10
    form: pitch_rate_4th
    range: [0.3, 10]
    fixed: {omega_ph: phugoid.md10.omega, zeta_ph: phugoid.md10.zeta,
            inv_T_theta1: fits.sp_md10.inv_T_theta1, inv_T_theta2: fits.sp_md10.inv_T_theta2}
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
