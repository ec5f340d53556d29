# Neal-Smith closure (pilot delay 0.3 s, w_BW 3.0 rad/s Categories A and C). The compensation
# and resonance values are those of the independent brute-force closure (brentq on K_p for
# each compensation angle on a 0.1 deg grid) in test_neal_smith.py, which repeats these
# parameters; at (21.5 deg, 0.935 dB) the optimum sits on the droop limit, where the 0.1 deg
# grid reads 0.03 dB high, hence the 4 % tolerance there. Level
# regions: the 'new' lines of the NASA Dryden NealSmithCrit.m, tagged unverified (advisory):
# L1 (-30, -5), (-15, 3), (30, 3), (45, 2), (90, -17) dB; L2 from (-30, 12.1875) to (90, 5.4375).
# At 3.5 rad/s (NASA-CR-179654's upper fighter value) the same aircraft read (35.1 deg, 3.13 dB),
# (70.3, 8.55), (-14.9, 14.26).
criterion: neal_smith
cases:
- name: 'L1 flat 3 dB at 0 deg: on'
  options:
    category: A
  region_point: [0.0, 3.0]
  expect:
    level: 1
- name: 'L1 flat 3 dB at 0 deg: just below'
  options:
    category: A
  region_point: [0.0, 2.99]
  expect:
    level: 1
- name: 'L1 flat 3 dB at 0 deg: just above'
  options:
    category: A
  region_point: [0.0, 3.01]
  expect:
    level: 2
- name: 'L1 at -20 deg: on 0.333 dB'
  options:
    category: A
  region_point: [-20.0, 0.33333333333333304]
  expect:
    level: 1
- name: 'L1 at -20 deg: just below'
  options:
    category: A
  region_point: [-20.0, 0.32]
  expect:
    level: 1
- name: 'L1 at -20 deg: just above (the former flat 3 dB said L1)'
  options:
    category: A
  region_point: [-20.0, 0.35]
  expect:
    level: 2
- name: 'L1 at +40 deg: on 2.333 dB'
  options:
    category: A
  region_point: [40.0, 2.3333333333333335]
  expect:
    level: 1
- name: 'L1 at +40 deg: just below'
  options:
    category: A
  region_point: [40.0, 2.32]
  expect:
    level: 1
- name: 'L1 at +40 deg: just above'
  options:
    category: A
  region_point: [40.0, 2.35]
  expect:
    level: 2
- name: 'L2 at 0 deg: on 10.5 dB'
  options:
    category: A
  region_point: [0.0, 10.5]
  expect:
    level: 2
- name: 'L2 at 0 deg: just below'
  options:
    category: A
  region_point: [0.0, 10.49]
  expect:
    level: 2
- name: 'L2 at 0 deg: just above (the former 9 dB said L3 below it)'
  options:
    category: A
  region_point: [0.0, 10.51]
  expect:
    level: 3
- name: 'L2 at +60 deg: on 7.125 dB'
  options:
    category: A
  region_point: [60.0, 7.125]
  expect:
    level: 2
- name: 'L2 at +60 deg: just below'
  options:
    category: A
  region_point: [60.0, 7.11]
  expect:
    level: 2
- name: 'L2 at +60 deg: just above'
  options:
    category: A
  region_point: [60.0, 7.14]
  expect:
    level: 3
- name: 'L2 at -30 deg: on 12.1875 dB'
  options:
    category: A
  region_point: [-30.0, 12.1875]
  expect:
    level: 2
- name: L2 left of -30 deg is L3
  options:
    category: A
  region_point: [-30.5, 0.0]
  expect:
    level: 3
- name: 'w_BW 3.0: L1, advisory; L2 at the 3.5 rad/s alternative'
  options:
    category: A
  params:
    inv_T_theta2: 1.5
    zeta_sp: 0.7
    omega_sp: 4.0
    tau: 0.05
  rel: 0.04
  expect:
    level: 1
    passed: true
    unverified: true
    advisory: true
    alternatives:
      cr-179654-upper: 2
  values:
    compensation_deg: 21.5
    resonance_db: 0.935
    omega_bw: 3.0
- name: compensation 61 deg is L2; L3 at 3.5 rad/s
  options:
    category: A
  params:
    inv_T_theta2: 0.8
    zeta_sp: 0.7
    omega_sp: 2.0
    tau: 0.1
  rel: 0.01
  expect:
    level: 2
    advisory: true
    alternatives:
      cr-179654-upper: 3
  values:
    compensation_deg: 61.1
    resonance_db: 3.875
- name: lag -22 deg is L2; L3 at 3.5 rad/s
  options:
    category: A
  params:
    inv_T_theta2: 1.2
    zeta_sp: 0.5
    omega_sp: 5.0
    tau: 0.02
  rel: 0.01
  expect:
    level: 2
    alternatives:
      cr-179654-upper: 3
  values:
    compensation_deg: -22.4
    resonance_db: 9.1
- name: company L1 region makes it count
  options:
    category: A
  overrides:
    neal_smith.level_1.region: [[-20.0, -10.0], [-20.0, 4.0], [40.0, 4.0], [40.0, -10.0]]
    neal_smith.level_2.region: [[-40.0, -10.0], [-40.0, 9.0], [70.0, 9.0], [70.0, -10.0]]
  params:
    inv_T_theta2: 1.5
    zeta_sp: 0.7
    omega_sp: 4.0
    tau: 0.05
  expect:
    level: 1
    boundary_set: spec
    advisory: false
- name: from a frequency response
  options:
    category: A
  response:
    num: [1.0, 1.5]
    den: [1.0, 5.6, 16.0, 0.0]
    delay: 0.05
    output: theta
    omega: [0.01, 100.0, 1500]
  rel: 0.04
  expect:
    level: 1
  values:
    compensation_deg: 21.5
    resonance_db: 0.935
- name: Cat C uses the landing 3.0 rad/s
  options:
    category: C
  params:
    inv_T_theta2: 1.5
    zeta_sp: 0.7
    omega_sp: 4.0
    tau: 0.05
  expect:
    evaluated: true
    source_contains: NASA-CR
  values:
    omega_bw: 3.0
- name: Cat B needs a bandwidth frequency
  options:
    category: B
  params:
    inv_T_theta2: 1.5
    zeta_sp: 0.7
    omega_sp: 4.0
    tau: 0.05
  expect:
    evaluated: false
    reason_contains: neal_smith_omega_bw
- name: Cat B with w_BW given
  options:
    category: B
    neal_smith_omega_bw: 2.0
  params:
    inv_T_theta2: 1.5
    zeta_sp: 0.7
    omega_sp: 4.0
    tau: 0.05
  expect:
    evaluated: true
  values:
    omega_bw: 2.0
- name: nothing to close the loop on
  params:
    zeta_sp: 0.7
  expect:
    evaluated: false
    passed: false
