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
# What is fitted to what, and why (examples/717_certification/README.md):
# - sp_<cond>: seed Eq. 4 on q/col_pos (0.3-10 rad/s) for CAP and zeta_sp. The 717 has an
#   unaugmented tab-driven elevator, so q/col_pos IS Eq. 4 plus a transport delay (the
#   rational part is exactly fourth order): the fitted omega_sp, zeta_sp are the airframe's.
#   Phugoid and numerator zeros fixed at the airframe values, as the seed fixes them for the
#   TIFS fits (these records hold no pull-and-release). 1/T_theta2 is fixed too: the seed
#   gets it from the simultaneous nz fit (Eq. 5), but nz at the c.g. has a zero at s = 0 and
#   a right-half-plane zero that the registered Eq. 5 form cannot express, and on q alone a
#   free 1/T_theta2 trades against omega_sp (measured on these records: approach omega_sp
#   +12 %, n/alpha +36 %). n/alpha = (V/g)(1/T_theta2) with V = the condition's V_tas_mps.
# - e2e_<cond>: Eq. 4 on the end-to-end q/col_force (feel system included) for the equivalent
#   time delay the pilot sees, with the same fixed values (the convention of the truth's
#   end-to-end equivalent parameters).
# - theta_<cond>: theta/col_force taken directly for bandwidth and phase delay (seed:
#   "Bandwidth parameters were taken directly from the appropriate frequency responses"),
#   from 0.3 rad/s: the sweeps start at 0.37 rad/s nominal, and below about 0.25 rad/s the
#   estimate is not a response to the input (its phase is off by up to 190 deg near the
#   phugoid while the coherence stays high), so the lowest -180 deg crossing would be false.
# Whole records (no segments): the two sweeps are separated by 12 s of trim flown
# continuously; analysing the record as one piece avoids the artificial join that cutting out
# the trim would make (measured with joins: zeta_sp 0.01-0.035 higher in three records,
# costs up to 5 times larger).
# q and theta lag 0.020 s (IRU synchronisation, README): removed with the channel delay
# before any equivalent delay is fitted.
# Categories (MIL-STD-1797A flight phases, as in truth.yaml): climb and cruise B, approach
# and landing C. The shipped bandwidth Level regions exist for Categories A and C only
# (unverified recollection, criteria.md s5); the Category B bandwidth checks therefore report
# w_BW and tau_p without a Level (not evaluated, reason given).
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
    description: original certification sweeps, climb (clean, climb power)
    file: ../examples/717_certification/climb.csv
    sample_rate_hz: 50
    channels:
      Fcc:   {column: col_force, units: lb}
      dcc:   {column: col_pos, units: in}
      q:     {column: q, units: deg/s, delay: 0.02}      # IRU synchronisation offset
      theta: {column: theta, units: deg, delay: 0.02}
    condition: {config: climb, configuration: "clean, climb power", altitude_ft: 15000, V_tas_mps: 150.0, weight_lb: 110000, cg_percent_mac: 22.0}
  cruise:
    description: original certification sweeps, cruise (clean, cruise)
    file: ../examples/717_certification/cruise.csv
    sample_rate_hz: 50
    channels:
      Fcc:   {column: col_force, units: lb}
      dcc:   {column: col_pos, units: in}
      q:     {column: q, units: deg/s, delay: 0.02}      # IRU synchronisation offset
      theta: {column: theta, units: deg, delay: 0.02}
    condition: {config: cruise, configuration: "clean, cruise", altitude_ft: 31000, V_tas_mps: 230.0, weight_lb: 105000, cg_percent_mac: 22.0}
  approach:
    description: original certification sweeps, approach (flaps 18, gear up)
    file: ../examples/717_certification/approach.csv
    sample_rate_hz: 50
    channels:
      Fcc:   {column: col_force, units: lb}
      dcc:   {column: col_pos, units: in}
      q:     {column: q, units: deg/s, delay: 0.02}      # IRU synchronisation offset
      theta: {column: theta, units: deg, delay: 0.02}
    condition: {config: approach, configuration: "flaps 18, gear up", altitude_ft: 6000, V_tas_mps: 85.0, weight_lb: 100000, cg_percent_mac: 22.0}
  landing:
    description: original certification sweeps, landing (flaps 40, gear down)
    file: ../examples/717_certification/landing.csv
    sample_rate_hz: 50
    channels:
      Fcc:   {column: col_force, units: lb}
      dcc:   {column: col_pos, units: in}
      q:     {column: q, units: deg/s, delay: 0.02}      # IRU synchronisation offset
      theta: {column: theta, units: deg, delay: 0.02}
    condition: {config: landing, configuration: "flaps 40, gear down", altitude_ft: 1500, V_tas_mps: 72.0, weight_lb: 98000, cg_percent_mac: 22.0}
responses:
  q_climb:     {dataset: climb, input: dcc, output: q}
  qF_climb:    {dataset: climb, input: Fcc, output: q}
  theta_climb: {dataset: climb, input: Fcc, output: theta, omega: {min: 0.3}}
  q_cruise:     {dataset: cruise, input: dcc, output: q}
  qF_cruise:    {dataset: cruise, input: Fcc, output: q}
  theta_cruise: {dataset: cruise, input: Fcc, output: theta, omega: {min: 0.3}}
  q_approach:     {dataset: approach, input: dcc, output: q}
  qF_approach:    {dataset: approach, input: Fcc, output: q}
  theta_approach: {dataset: approach, input: Fcc, output: theta, omega: {min: 0.3}}
  q_landing:     {dataset: landing, input: dcc, output: q}
  qF_landing:    {dataset: landing, input: Fcc, output: q}
  theta_landing: {dataset: landing, input: Fcc, output: theta, omega: {min: 0.3}}
fits:
  sp_climb:
    response: q_climb
    form: pitch_rate_4th
    range: [0.3, 10]
    fixed: {omega_ph: 0.09, zeta_ph: 0.06, inv_T_theta1: 0.021901, inv_T_theta2: 0.95}
  e2e_climb:
    response: qF_climb
    form: pitch_rate_4th
    range: [0.3, 10]
    fixed: {omega_ph: 0.09, zeta_ph: 0.06, inv_T_theta1: 0.021901, inv_T_theta2: 0.95}
  sp_cruise:
    response: q_cruise
    form: pitch_rate_4th
    range: [0.3, 10]
    fixed: {omega_ph: 0.055, zeta_ph: 0.04, inv_T_theta1: 0.0086868, inv_T_theta2: 0.72}
  e2e_cruise:
    response: qF_cruise
    form: pitch_rate_4th
    range: [0.3, 10]
    fixed: {omega_ph: 0.055, zeta_ph: 0.04, inv_T_theta1: 0.0086868, inv_T_theta2: 0.72}
  sp_approach:
    response: q_approach
    form: pitch_rate_4th
    range: [0.3, 10]
    fixed: {omega_ph: 0.16, zeta_ph: 0.08, inv_T_theta1: 0.065467, inv_T_theta2: 0.85}
  e2e_approach:
    response: qF_approach
    form: pitch_rate_4th
    range: [0.3, 10]
    fixed: {omega_ph: 0.16, zeta_ph: 0.08, inv_T_theta1: 0.065467, inv_T_theta2: 0.85}
  sp_landing:
    response: q_landing
    form: pitch_rate_4th
    range: [0.3, 10]
    fixed: {omega_ph: 0.19, zeta_ph: 0.1, inv_T_theta1: 0.10501, inv_T_theta2: 0.78}
  e2e_landing:
    response: qF_landing
    form: pitch_rate_4th
    range: [0.3, 10]
    fixed: {omega_ph: 0.19, zeta_ph: 0.1, inv_T_theta1: 0.10501, inv_T_theta2: 0.78}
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
