# MUAD envelopes as the NASA Dryden LoesBound.m codes them (no delay terms): upper / lower gain
# +16.93 / -6.62 dB at 0.1 rad/s, +2.74 / -1.65 at 1; upper phase 30.05 / 15.65 / 20.37 deg and
# lower -13.66 / -16.98 / -40.04 deg at 1 / 3 / 10 rad/s (computed from the polynomials and
# checked against the audit of the shipped numbers). A point 0.04 dB / 0.06 deg inside or
# outside a tabled value.
criterion: muad
cases:
- name: zero mismatch passes
  mismatch:
    omega: [0.1, 0.3, 1.0, 3.0, 10.0]
    dgain_db: 0.0
    dphase_deg: 0.0
  expect:
    passed: true
    level: null
    advisory: false
  values:
    n_outside: 0
- name: upper gain at 1 rad/s just inside (2.74)
  mismatch:
    omega: [1.0]
    dgain_db: 2.7
    dphase_deg: 0.0
  expect:
    passed: true
- name: upper gain at 1 rad/s just outside
  mismatch:
    omega: [1.0]
    dgain_db: 2.78
    dphase_deg: 0.0
  expect:
    passed: false
  values:
    n_outside: 1
    worst_gain_excursion_omega: 1.0
- name: lower gain at 0.1 rad/s just inside (-6.62)
  mismatch:
    omega: [0.1]
    dgain_db: -6.58
    dphase_deg: 0.0
  expect:
    passed: true
- name: lower gain at 0.1 rad/s just outside
  mismatch:
    omega: [0.1]
    dgain_db: -6.66
    dphase_deg: 0.0
  expect:
    passed: false
- name: upper phase at 1 rad/s just inside (30.05)
  mismatch:
    omega: [1.0]
    dgain_db: 0.0
    dphase_deg: 29.99
  expect:
    passed: true
- name: upper phase at 1 rad/s just outside
  mismatch:
    omega: [1.0]
    dgain_db: 0.0
    dphase_deg: 30.11
  expect:
    passed: false
- name: upper phase at 3 rad/s just inside (15.65)
  mismatch:
    omega: [3.0]
    dgain_db: 0.0
    dphase_deg: 15.59
  expect:
    passed: true
- name: upper phase at 3 rad/s just outside (the former delay term allowed 16.66)
  mismatch:
    omega: [3.0]
    dgain_db: 0.0
    dphase_deg: 15.71
  expect:
    passed: false
- name: upper phase at 10 rad/s just inside (20.37)
  mismatch:
    omega: [10.0]
    dgain_db: 0.0
    dphase_deg: 20.31
  expect:
    passed: true
- name: upper phase at 10 rad/s just outside
  mismatch:
    omega: [10.0]
    dgain_db: 0.0
    dphase_deg: 20.43
  expect:
    passed: false
- name: lower phase at 1 rad/s just inside (-13.66)
  mismatch:
    omega: [1.0]
    dgain_db: 0.0
    dphase_deg: -13.6
  expect:
    passed: true
- name: lower phase at 1 rad/s just outside
  mismatch:
    omega: [1.0]
    dgain_db: 0.0
    dphase_deg: -13.72
  expect:
    passed: false
- name: lower phase at 10 rad/s just inside (-40.04)
  mismatch:
    omega: [10.0]
    dgain_db: 0.0
    dphase_deg: -39.98
  expect:
    passed: true
- name: lower phase at 10 rad/s just outside (the former delay term allowed -44.17)
  mismatch:
    omega: [10.0]
    dgain_db: 0.0
    dphase_deg: -40.1
  expect:
    passed: false
- name: a company set may add the delay term back
  overrides:
    muad.upper_phase.exponent_s: 0.0059
  mismatch:
    omega: [3.0]
    dgain_db: 0.0
    dphase_deg: 16.6
  expect:
    passed: true
    boundary_set: spec
- name: outside the band is ignored
  mismatch:
    omega: [1.0, 20.0]
    dgain_db: [0.0, 10.0]
    dphase_deg: 0.0
  expect:
    passed: true
  values:
    n_points: 1
- name: no overlap with 0.1-10
  mismatch:
    omega: [20.0, 50.0]
    dgain_db: 0.0
    dphase_deg: 0.0
  expect:
    evaluated: false
    passed: false
    reason_contains: overlap
- name: no mismatch given
  expect:
    evaluated: false
    reason_contains: mismatch
