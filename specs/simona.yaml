# yaml-language-server: $schema=../docs/fqcheck-spec.schema.json
# TU Delft SIMONA Research Simulator: control column and motion-system delay.
# Seed paper, 'Delft University of Technology SIMONA Research Simulator'. Example data:
# examples/simona (generated; the truth of every record is in examples/simona/README.md
# and truth.yaml).
fqcheck: 1
title: TU Delft SIMONA control column and motion system
aircraft: SIMONA Research Simulator, GLT model (example data)
purpose: >-
  Identify the control column (feel system) dynamics from piloted sweeps with the
  zero-over-second-order form of seed Eq. 6 over 0.3-30 rad/s, and the motion system's
  equivalent time delay from computer-generated sweeps with a first-over-first form whose
  pole and zero are fixed at 100 rad/s, only the delay free, over 0.3-10 rad/s.
data_date: example data (generated)
settings:
  coherence_threshold: 0.6
  cost: {convention: seed}        # seed Eq. 3: K = 0.02, 20 log-spaced points
  category: C
  aircraft_class: III
datasets:
  column:
    description: two piloted sweeps of the control column (feel system)
    file: ../examples/simona/column_sweeps.csv
    sample_rate_hz: 50
    channels:
      Fcc: {column: col_force, units: lb}
      dcc: {column: col_pos, units: in}
    segments: [[2.0, 118.9], [124.9, 247.9]]   # two sweeps with 2 s of trim either side
    condition: {config: control column, device: SIMONA}
  motion_pitch:
    description: computer-generated pitch-rate command sweeps and the platform's pitch rate
    file: ../examples/simona/motion_pitch.csv
    sample_rate_hz: 50
    channels:
      q_cmd:      {column: q_command, units: deg/s}
      q_platform: {column: q_platform, units: deg/s}
    segments: [[3.0, 247.0], [253.0, 497.0]]
    condition: {config: motion system, axis: pitch, device: SIMONA}
responses:
  column: {dataset: column, input: Fcc, output: dcc, omega: {min: 0.2, max: 40}}
  motion_pitch: {dataset: motion_pitch, input: q_cmd, output: q_platform,
                 omega: {min: 0.2, max: 12}}
fits:
  # seed Eq. 6: K e^(-T s) / (s^2 + 2 zeta omega s + omega^2), 0.3-30 rad/s
  column: {response: column, form: second_order, range: [0.3, 30]}
  # seed: "a first- over first-order low-order system ... with both the pole and zero
  # fixed at 100 rad/s ... only the time delay was free": the gain is fixed at 1 too
  # (deg/s per deg/s; the platform reproduces the commanded rate, gain 0 dB).
  motion_pitch:
    response: motion_pitch
    form: first_over_first
    range: [0.3, 10]
    fixed: {K: 1.0, zero: 100.0, pole: 100.0}
checks:
  - {criterion: muad, fit: column}
  - {criterion: muad, fit: motion_pitch}
