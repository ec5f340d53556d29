# DB/q_ss = T_theta2 - 2 zeta_sp/omega_sp - tau; q_m/q_ss from python-control's step response
# (independent of the module's scipy path). Satisfactory region (Gibson, AGARD-CP-333, as TU
# Delft AE4301 and Hendarko ICAS 2002 give it): (0, 1), (0, 3), (0.055, 3), (0.3, 1); the
# slanted edge at q_m/q_ss 2 lies at DB/q_ss 0.055 + 0.245/2 = 0.1775 s.
criterion: dropback
cases:
- name: 'corner (0.055, 3): on'
  region_point: [0.055, 3.0]
  region: dropback.satisfactory.region
  expect:
    passed: true
- name: 'corner: just inside'
  region_point: [0.054, 2.99]
  region: dropback.satisfactory.region
  expect:
    passed: true
- name: 'corner: just outside (the former 0.06 said inside)'
  region_point: [0.058, 2.99]
  region: dropback.satisfactory.region
  expect:
    passed: false
- name: 'slanted edge at q_m/q_ss 2: on DB 0.1775'
  region_point: [0.1775, 2.0]
  region: dropback.satisfactory.region
  expect:
    passed: true
- name: 'slanted edge at 2: just inside'
  region_point: [0.176, 2.0]
  region: dropback.satisfactory.region
  expect:
    passed: true
- name: 'slanted edge at 2: just outside'
  region_point: [0.179, 2.0]
  region: dropback.satisfactory.region
  expect:
    passed: false
- name: q_m/q_ss on 1.0
  region_point: [0.1, 1.0]
  region: dropback.satisfactory.region
  expect:
    passed: true
- name: q_m/q_ss just below 1.0
  region_point: [0.1, 0.99]
  region: dropback.satisfactory.region
  expect:
    passed: false
- name: q_m/q_ss just above 3.0
  region_point: [0.02, 3.01]
  region: dropback.satisfactory.region
  expect:
    passed: false
- name: DB just below 0
  region_point: [-0.001, 2.0]
  region: dropback.satisfactory.region
  expect:
    passed: false
- name: DB 0.45 too large
  params:
    inv_T_theta2: 0.8
    zeta_sp: 0.7
    omega_sp: 2.0
    tau: 0.1
  expect:
    passed: false
    level: null
    advisory: false
    boundary_confidence: 1src
  values:
    db_over_qss: 0.45
    db_over_qss_simulated: 0.45
    qm_over_qss: 1.61325
  rel: 0.0001
- name: just outside the slanted edge
  params:
    inv_T_theta2: 1.25
    zeta_sp: 0.7
    omega_sp: 3.0
    tau: 0.1
  expect:
    passed: false
  values:
    db_over_qss: 0.233333
    qm_over_qss: 1.57259
  rel: 0.0001
- name: just inside the slanted edge
  params:
    inv_T_theta2: 1.25
    zeta_sp: 0.7
    omega_sp: 3.0
    tau: 0.105
  expect:
    passed: true
  values:
    db_over_qss: 0.228333
  rel: 0.0001
- name: on the DB = 0 edge
  params:
    inv_T_theta2: 2.0
    zeta_sp: 0.7
    omega_sp: 3.5
    tau: 0.1
  expect:
    passed: true
  values:
    qm_over_qss: 1.32426
  rel: 0.0001
- name: negative dropback
  params:
    inv_T_theta2: 3.0
    zeta_sp: 0.5
    omega_sp: 2.0
    tau: 0.0
  expect:
    passed: false
  values:
    db_over_qss: -0.166667
    qm_over_qss: 1.2171
  rel: 0.0001
- name: uncertain near the edge
  params:
    inv_T_theta2: [1.25, 0.02]
    zeta_sp: 0.7
    omega_sp: 3.0
    tau: 0.105
  expect:
    passed: true
    level_uncertain: true
- name: missing tau
  params:
    inv_T_theta2: 1.25
    zeta_sp: 0.7
    omega_sp: 3.0
  expect:
    evaluated: false
    reason_contains: tau
