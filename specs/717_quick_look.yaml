# yaml-language-server: $schema=../docs/fqcheck-spec.schema.json
# A quick look at a test point that should be re-flown: one short sweep in turbulence,
# with a column-force transducer that clips. Example data: examples/717_quick_look
# (generated; truth in its README.md and truth.yaml). The report's data-quality
# section says what is wrong with the record and why the fit is not to be trusted.
# theta is declared without its sensor delay (truth.yaml: q and theta are both logged
# 0.02 s late; only q's delay is declared): the timing check of q against d(theta)/dt
# finds the 0.02 s skew between them and names the delay to declare.
fqcheck: 1
title: Boeing 717 quick look, cruise test point
aircraft: Boeing 717-200 (example data)
purpose: >-
  Decide whether the cruise sweep of this flight can be analysed or must be re-flown:
  identify q/Fcc and fit seed Eq. 4 over the flying-qualities band 0.1-10 rad/s.
data_date: example data (generated)
settings:
  category: B
  aircraft_class: III
datasets:
  cruise:
    file: ../examples/717_quick_look/cruise_short.csv
    sample_rate_hz: 50
    channels:
      Fcc: {column: col_force, units: lb}
      dcc: {column: col_pos, units: in}
      q:   {column: q, units: deg/s, delay: 0.02}
      theta: {column: theta, units: deg}
    segments: [[1.0, 62.9]]
    condition: {config: cruise, altitude_ft: 31000, V_tas_mps: 230.0}
responses:
  q_cruise: {dataset: cruise, input: Fcc, output: q}
fits:
  q_cruise:
    response: q_cruise
    form: pitch_rate_4th
    range: [0.1, 10]
    # Nothing is fixed: this record holds no pull-and-release (the pilot was interrupted)
    # and no campaign result to take the phugoid or the zeros from. With a 58 s record the
    # phugoid (about 0.05 rad/s) and 1/T_theta1 are out of reach: the fit must say so.
checks:
  - {criterion: muad, fit: q_cruise}
  - {criterion: equivalent_time_delay, fit: q_cruise}
timing_checks:
  - {dataset: cruise, input: theta, output: q, relation: derivative, band: [0.5, 10],
     tolerance_s: 0.005}
