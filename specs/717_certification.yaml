# yaml-language-server: $schema=../docs/fqcheck-spec.schema.json
# Boeing 717 original certification: CAP, short-period damping, equivalent time delay and
# bandwidth / phase delay in climb, cruise, approach and landing.
# Seed paper, 'Boeing 717 / Original Certification': "sweeps were performed in four flight
# conditions representative of climb, cruise, approach, and landing configurations ...
# analyzed to produce the CAP and bandwidth parameters ... The primary interest was to
# demonstrate that the aircraft meets the phase delay requirements of the bandwidth criterion
# and that the equivalent time delay is within acceptable limits."
# Example data: examples/717_certification (generated; truth in its README.md and truth.yaml).
#
# Every record follows the seed's procedure: a sweep, the phugoid pull-and-release, the repeat
# sweep. Nothing in the fits below is taken from the generator's truth: each fixed value is a
# structural zero or a result this campaign identifies.
# - phugoid.<cond>: omega_ph, zeta_ph from the free response of theta after the release (time
#   domain, seed: "analyzed in the time domain ... then ... fixed at legitimate values"), from
#   3 s after the release (the short-period transient is over) to the start of the repeat
#   sweep; the times are read off the col_force trace.
# - sp_<cond>: seed Eqs. 4 and 5 fitted simultaneously to q/col_pos and nz/col_pos (shared
#   denominator), 0.3-10 rad/s, for CAP, n/alpha and zeta_sp. The 717 has an unaugmented
#   tab-driven elevator, so q/col_pos IS Eq. 4 plus a transport delay. The phugoid is fixed
#   from phugoid.<cond>; 1/T_theta1, 1/T_theta2, omega_sp, zeta_sp, both gains and the delay
#   are free: the nz response shares the short-period denominator, which constrains the
#   trade of 1/T_theta2 against omega_sp that a fit of q alone has. One delay for both
#   (share: [tau]): q's IRU lag is removed and nz is synchronous, so both see the airframe's
#   one transport delay. nz at the c.g.: a zero at s = 0 (a held column leaves 1 g flight
#   once the phugoid has settled: structural, fixed) and a right-half-plane zero from the
#   tail lift (searched on negative values). n/alpha = (V/g)(1/T_theta2) with V = the
#   condition's V_tas_mps.
# - e2e_<cond>: Eq. 4 on the end-to-end q/col_force (feel system included) for the equivalent
#   time delay the pilot sees; the phugoid and both pitch zeros are the values identified
#   above (phugoid.<cond>, fits.sp_<cond>.inv_T_theta1/2), K, omega_sp, zeta_sp, tau free.
# - theta_<cond>: theta/col_force taken directly for bandwidth and phase delay (seed:
#   "Bandwidth parameters were taken directly from the appropriate frequency responses"),
#   from 0.3 rad/s: the sweeps start at 0.37 rad/s nominal, and below about 0.25 rad/s the
#   estimate is not a response to the input (its phase is off by up to 190 deg near the
#   phugoid while the coherence stays high), so the lowest -180 deg crossing would be false.
# The fit range starts at 0.3 rad/s: from 0.1 or 0.2 rad/s the approach and landing fits
# (phugoid 0.16-0.19 rad/s) cost 100-190 and their 1/T_theta2 halves (measured on a first
# realisation of these records).
# Whole records (no segments): the sweeps, the pull-and-release and the trim between them
# were flown continuously and the pull is an input like any other; cutting the record would
# make artificial joins (measured on the former sweep-only records: zeta_sp 0.01-0.035 higher,
# costs up to 5x).
# q and theta lag 0.020 s (IRU synchronisation offset from the instrumentation calibration,
# README): removed with the channel delay before any equivalent delay is fitted.
# Categories (MIL-STD-1797A flight phases): climb and cruise B, approach and landing C. The
# shipped bandwidth Level regions exist for Categories A and C only (unverified recollection,
# criteria.md s5); the Category B bandwidth checks therefore report w_BW and tau_p without a
# Level (not evaluated, reason given).
fqcheck: 1
title: Boeing 717 original certification
aircraft: Boeing 717-200 (example data)
purpose: >-
  Show the short-term pitch dynamics against the military-derived criteria the seed used for
  company verification: CAP and short-period damping, the end-to-end equivalent time delay,
  and the bandwidth criterion's phase delay, in climb, cruise, approach and landing.
data_date: example data (generated)
settings:
  coherence_threshold: 0.6
  cost: {convention: seed}        # seed Eq. 3: K = 0.02, 20 log-spaced points
  aircraft_class: III
datasets:
  climb:
    description: original certification sweeps and pull-and-release, climb (clean, climb power)
    file: ../examples/717_certification/climb.csv
    sample_rate_hz: 50
    channels:
      Fcc:   {column: col_force, units: lb}
      dcc:   {column: col_pos, units: in}
      q:     {column: q, units: deg/s, delay: 0.02}      # IRU synchronisation offset
      theta: {column: theta, units: deg, delay: 0.02}
      nz:    {column: nz, units: g}
    condition: {config: climb, configuration: "clean, climb power", altitude_ft: 15000, V_tas_mps: 150.0, weight_lb: 110000, cg_percent_mac: 22.0}
  cruise:
    description: original certification sweeps and pull-and-release, cruise (clean, cruise)
    file: ../examples/717_certification/cruise.csv
    sample_rate_hz: 50
    channels:
      Fcc:   {column: col_force, units: lb}
      dcc:   {column: col_pos, units: in}
      q:     {column: q, units: deg/s, delay: 0.02}      # IRU synchronisation offset
      theta: {column: theta, units: deg, delay: 0.02}
      nz:    {column: nz, units: g}
    condition: {config: cruise, configuration: "clean, cruise", altitude_ft: 31000, V_tas_mps: 230.0, weight_lb: 105000, cg_percent_mac: 22.0}
  approach:
    description: original certification sweeps and pull-and-release, approach (flaps 18, gear up)
    file: ../examples/717_certification/approach.csv
    sample_rate_hz: 50
    channels:
      Fcc:   {column: col_force, units: lb}
      dcc:   {column: col_pos, units: in}
      q:     {column: q, units: deg/s, delay: 0.02}      # IRU synchronisation offset
      theta: {column: theta, units: deg, delay: 0.02}
      nz:    {column: nz, units: g}
    condition: {config: approach, configuration: "flaps 18, gear up", altitude_ft: 6000, V_tas_mps: 85.0, weight_lb: 100000, cg_percent_mac: 22.0}
  landing:
    description: original certification sweeps and pull-and-release, landing (flaps 40, gear down)
    file: ../examples/717_certification/landing.csv
    sample_rate_hz: 50
    channels:
      Fcc:   {column: col_force, units: lb}
      dcc:   {column: col_pos, units: in}
      q:     {column: q, units: deg/s, delay: 0.02}      # IRU synchronisation offset
      theta: {column: theta, units: deg, delay: 0.02}
      nz:    {column: nz, units: g}
    condition: {config: landing, configuration: "flaps 40, gear down", altitude_ft: 1500, V_tas_mps: 72.0, weight_lb: 98000, cg_percent_mac: 22.0}
phugoid:
  climb: {dataset: climb, channel: theta, release: 129.6, end: 266.6}
  cruise: {dataset: cruise, channel: theta, release: 128.7, end: 325.7}
  approach: {dataset: approach, channel: theta, release: 127.5, end: 214.4}
  landing: {dataset: landing, channel: theta, release: 129.8, end: 206.7}
responses:
  q_climb:     {dataset: climb, input: dcc, output: q}
  nz_climb:    {dataset: climb, input: dcc, output: nz}
  qF_climb:    {dataset: climb, input: Fcc, output: q}
  theta_climb: {dataset: climb, input: Fcc, output: theta, omega: {min: 0.3}}
  q_cruise:     {dataset: cruise, input: dcc, output: q}
  nz_cruise:    {dataset: cruise, input: dcc, output: nz}
  qF_cruise:    {dataset: cruise, input: Fcc, output: q}
  theta_cruise: {dataset: cruise, input: Fcc, output: theta, omega: {min: 0.3}}
  q_approach:     {dataset: approach, input: dcc, output: q}
  nz_approach:    {dataset: approach, input: dcc, output: nz}
  qF_approach:    {dataset: approach, input: Fcc, output: q}
  theta_approach: {dataset: approach, input: Fcc, output: theta, omega: {min: 0.3}}
  q_landing:     {dataset: landing, input: dcc, output: q}
  nz_landing:    {dataset: landing, input: dcc, output: nz}
  qF_landing:    {dataset: landing, input: Fcc, output: q}
  theta_landing: {dataset: landing, input: Fcc, output: theta, omega: {min: 0.3}}
fits:
  sp_climb:
    responses: [q_climb, nz_climb]
    form: [pitch_rate_4th, normal_accel_4th]
    range: [0.3, 10]
    share: [tau]                  # one airframe delay: q and nz are synchronous
    fixed: {omega_ph: phugoid.climb.omega, zeta_ph: phugoid.climb.zeta, inv_T_nz2: 0.0}
    bounds: {inv_T_nz1: [-50, -0.3]}
  e2e_climb:
    response: qF_climb
    form: pitch_rate_4th
    range: [0.3, 10]
    fixed: {omega_ph: phugoid.climb.omega, zeta_ph: phugoid.climb.zeta,
            inv_T_theta1: fits.sp_climb.inv_T_theta1, inv_T_theta2: fits.sp_climb.inv_T_theta2}
  sp_cruise:
    responses: [q_cruise, nz_cruise]
    form: [pitch_rate_4th, normal_accel_4th]
    range: [0.3, 10]
    share: [tau]                  # one airframe delay: q and nz are synchronous
    fixed: {omega_ph: phugoid.cruise.omega, zeta_ph: phugoid.cruise.zeta, inv_T_nz2: 0.0}
    bounds: {inv_T_nz1: [-50, -0.3]}
  e2e_cruise:
    response: qF_cruise
    form: pitch_rate_4th
    range: [0.3, 10]
    fixed: {omega_ph: phugoid.cruise.omega, zeta_ph: phugoid.cruise.zeta,
            inv_T_theta1: fits.sp_cruise.inv_T_theta1, inv_T_theta2: fits.sp_cruise.inv_T_theta2}
  sp_approach:
    responses: [q_approach, nz_approach]
    form: [pitch_rate_4th, normal_accel_4th]
    range: [0.3, 10]
    share: [tau]                  # one airframe delay: q and nz are synchronous
    fixed: {omega_ph: phugoid.approach.omega, zeta_ph: phugoid.approach.zeta, inv_T_nz2: 0.0}
    bounds: {inv_T_nz1: [-50, -0.3]}
  e2e_approach:
    response: qF_approach
    form: pitch_rate_4th
    range: [0.3, 10]
    fixed: {omega_ph: phugoid.approach.omega, zeta_ph: phugoid.approach.zeta,
            inv_T_theta1: fits.sp_approach.inv_T_theta1, inv_T_theta2: fits.sp_approach.inv_T_theta2}
  sp_landing:
    responses: [q_landing, nz_landing]
    form: [pitch_rate_4th, normal_accel_4th]
    range: [0.3, 10]
    share: [tau]                  # one airframe delay: q and nz are synchronous
    fixed: {omega_ph: phugoid.landing.omega, zeta_ph: phugoid.landing.zeta, inv_T_nz2: 0.0}
    bounds: {inv_T_nz1: [-50, -0.3]}
  e2e_landing:
    response: qF_landing
    form: pitch_rate_4th
    range: [0.3, 10]
    fixed: {omega_ph: phugoid.landing.omega, zeta_ph: phugoid.landing.zeta,
            inv_T_theta1: fits.sp_landing.inv_T_theta1, inv_T_theta2: fits.sp_landing.inv_T_theta2}
checks:
  - {id: cap_climb, criterion: cap, fit: sp_climb, category: B}
  - {id: zeta_sp_climb, criterion: zeta_sp, fit: sp_climb, category: B}
  - {id: delay_climb, criterion: equivalent_time_delay, fit: e2e_climb, category: B}
  - {id: bandwidth_climb, criterion: bandwidth, response: theta_climb, category: B}
  - {id: cap_cruise, criterion: cap, fit: sp_cruise, category: B}
  - {id: zeta_sp_cruise, criterion: zeta_sp, fit: sp_cruise, category: B}
  - {id: delay_cruise, criterion: equivalent_time_delay, fit: e2e_cruise, category: B}
  - {id: bandwidth_cruise, criterion: bandwidth, response: theta_cruise, category: B}
  - {id: cap_approach, criterion: cap, fit: sp_approach, category: C}
  - {id: zeta_sp_approach, criterion: zeta_sp, fit: sp_approach, category: C}
  - {id: delay_approach, criterion: equivalent_time_delay, fit: e2e_approach, category: C}
  - {id: bandwidth_approach, criterion: bandwidth, response: theta_approach, category: C}
  - {id: cap_landing, criterion: cap, fit: sp_landing, category: C}
  - {id: zeta_sp_landing, criterion: zeta_sp, fit: sp_landing, category: C}
  - {id: delay_landing, criterion: equivalent_time_delay, fit: e2e_landing, category: C}
  - {id: bandwidth_landing, criterion: bandwidth, response: theta_landing, category: C}
