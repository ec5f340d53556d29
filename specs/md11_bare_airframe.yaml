# yaml-language-server: $schema=../docs/fqcheck-spec.schema.json
# MD-11 bare airframe from 10 Hz databus data, and the simulation model against flight.
# Seed paper, 'MD-11 Low-Altitude Stability Enhancement (LASE) / Model Validation'.
# Example data: examples/md11_bare_airframe (generated; the truth of every record is in
# examples/md11_bare_airframe/README.md and truth.yaml).
fqcheck: 1
title: MD-11 bare airframe and model validation (databus data)
aircraft: MD-11, production aircraft before delivery (example data)
purpose: >-
  Identify the MD-11 bare-airframe pitch dynamics from piloted sweeps recorded on the
  standard databus (10 Hz, noisy column force): a simultaneous LOES fit of q/elevator
  (seed Eq. 4) and nz/elevator (seed Eq. 5) with the phugoid fixed at the values of the
  pull-and-release flown between the sweeps and the delay fixed at zero; then drive the
  simulation model with the recorded elevator, analyse it exactly like the flight data,
  and compare the two.
data_date: example data (generated)
settings:
  coherence_threshold: 0.6
  cost: {convention: seed}        # seed Eq. 3: K = 0.02, 20 log-spaced points
  category: B
  aircraft_class: III
datasets:
  flight:
    description: sweep, pull-and-release, repeat sweep (one record, 10 Hz databus)
    file: ../examples/md11_bare_airframe/sweeps_and_phugoid.csv
    sample_rate_hz: 10
    channels:
      Fcc:      {column: col_force, units: lb}
      elevator: {column: elevator, units: deg}
      q:        {column: q, units: deg/s}
      nz:       {column: nz, units: g}
    segments: [[3.0, 118.0], [274.4, 389.2]]      # the two sweeps, concatenated
    condition: {config: cruise-climb clean, altitude_ft: 15000, V_tas_mps: 165.0, weight_lb: 480000, cg_percent_mac: 32.0}
  pull_release:
    description: the pull-and-release between the sweeps
    file: ../examples/md11_bare_airframe/sweeps_and_phugoid.csv
    sample_rate_hz: 10
    channels:
      q: {column: q, units: deg/s}
    segments: [[121.0, 276.3]]
    condition: {config: cruise-climb clean, altitude_ft: 15000, V_tas_mps: 165.0}
  # The simulation model of the airframe (examples/md11_bare_airframe/truth.yaml:
  # q/elevator and nz/elevator) driven by the recorded elevator of the same sweeps.
  sim_q:
    simulate:
      model:
        num: [0.3755880055, 0.3273932418, 0.006921921617, 0.0]
        den: [1.0, 1.1352, 1.5812, 0.024065625, 0.0112890625]
      input: {dataset: flight, channel: elevator}
      output: q
  sim_nz:
    simulate:
      model:
        num: [-0.002673796791, -0.0006557735937, 0.0945269309, 0.001112831289, 0.0]
        den: [1.0, 1.1352, 1.5812, 0.024065625, 0.0112890625]
      input: {dataset: flight, channel: elevator}
      output: nz
phugoid:
  flight: {dataset: pull_release, channel: q, release: 126.389, end: 276.0}
responses:
  q_flight:  {dataset: flight, input: elevator, output: q, omega: {min: 0.2, max: 10}}
  nz_flight: {dataset: flight, input: elevator, output: nz, omega: {min: 0.2, max: 10}}
  q_sim:     {dataset: sim_q, input: elevator, output: q, omega: {min: 0.2, max: 10}}
  nz_sim:    {dataset: sim_nz, input: elevator, output: nz, omega: {min: 0.2, max: 10}}
fits:
  # seed Eqs. 4 and 5 simultaneously (shared denominator); phugoid from the
  # pull-and-release, delay fixed at zero (bare airframe, data synchronised). nz at the
  # c.g. has a zero at s = 0 (a held elevator leaves 1 g flight once the phugoid has
  # settled) and a right-half-plane zero from the tail lift: inv_T_nz2 is fixed at 0 and
  # inv_T_nz1 is searched on the right half plane (negative values). The range stops at
  # 6 rad/s: the 10 Hz databus nz is not coherent above about 3 rad/s and q above 6.
  flight:
    responses: [q_flight, nz_flight]
    form: [pitch_rate_4th, normal_accel_4th]
    range: [0.5, 6]
    fixed: &bare {omega_ph: phugoid.flight.omega, zeta_ph: phugoid.flight.zeta, tau: 0.0,
                  inv_T_nz2: 0.0}
    bounds: &nz_rhp {inv_T_nz1: [-50, -0.3]}
  # the simulation model analysed exactly like the flight data
  model:
    responses: [q_sim, nz_sim]
    form: [pitch_rate_4th, normal_accel_4th]
    range: [0.5, 6]
    fixed: *bare
    bounds: *nz_rhp
checks:
  - {criterion: muad, fit: flight}
  - {criterion: muad, fit: model}
comparisons:
  # the model is valid when its responses match flight inside MUAD and no LOES parameter
  # differs by more than the data resolve
  - id: model_vs_flight
    kind: model_validation
    baseline: flight
    candidate: model
