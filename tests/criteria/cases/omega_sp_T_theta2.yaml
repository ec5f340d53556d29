# omega_sp T_theta2 with zeta_sp and tau (T_theta2 = 1 s here, so omega_sp T_theta2 =
# omega_sp). Truth: MIL-STD-1797A App. A 4.2.1.2 as the Dryden PitchRespCrit.m codes it:
# A L1 zeta 0.35-1.3, >= 1.5; L2 0.25-2.0, >= 1.0. B L1 0.3-2.0, >= 1.0; L2 0.2-2.0, >= 0.6.
# C L1 0.35-1.3, >= 1.25 (fqcheck shipped 1.4, no source); C L2 the region (2, 0.7), (0.4, 0.7),
# (0.25, 1.1): at zeta 0.3 the line is 0.7 + 0.4 (0.4 - 0.3)/0.15 = 0.9667. L3 zeta 0.1-5,
# >= 0.1. tau <= 0.10 / 0.20 / 0.25 s (SIDPAC). SIDPAC milstd.m's one set (>= 1.85 / >= 1.0,
# L3 zeta 0.15) is the named alternative in Categories A and C.
criterion: omega_sp_T_theta2
cases:
- name: C L1
  options:
    category: C
    aircraft_class: III
  params:
    zeta_sp: 0.7
    omega_sp: 1.5
    inv_T_theta2: 1.0
    tau: 0.08
  expect:
    level: 1
  values:
    omega_sp_T_theta2: 1.5
- name: C on 1.25 is L1
  options:
    category: C
    aircraft_class: III
  params:
    zeta_sp: 0.7
    omega_sp: 1.25
    inv_T_theta2: 1.0
    tau: 0.08
  expect:
    level: 1
    alternatives:
      sidpac-reading: 2
    source_contains: MIL-STD-1797A
- name: C just above 1.25 is L1
  options:
    category: C
    aircraft_class: III
  params:
    zeta_sp: 0.7
    omega_sp: 1.26
    inv_T_theta2: 1.0
    tau: 0.08
  expect:
    level: 1
- name: C just below 1.25 is L2
  options:
    category: C
    aircraft_class: III
  params:
    zeta_sp: 0.7
    omega_sp: 1.24
    inv_T_theta2: 1.0
    tau: 0.08
  expect:
    level: 2
    passed: false
- name: C 1.39 (below the former 1.4) is L1
  options:
    category: C
    aircraft_class: III
  params:
    zeta_sp: 0.7
    omega_sp: 1.39
    inv_T_theta2: 1.0
    tau: 0.08
  expect:
    level: 1
- name: 'C kink at zeta 0.4: on 0.7 is L2'
  options:
    category: C
    aircraft_class: III
  params:
    zeta_sp: 0.4
    omega_sp: 0.7
    inv_T_theta2: 1.0
    tau: 0.08
  expect:
    level: 2
- name: 'C kink at zeta 0.4: just above 0.7 is L2'
  options:
    category: C
    aircraft_class: III
  params:
    zeta_sp: 0.4
    omega_sp: 0.71
    inv_T_theta2: 1.0
    tau: 0.08
  expect:
    level: 2
- name: 'C kink at zeta 0.4: just below 0.7 is L3'
  options:
    category: C
    aircraft_class: III
  params:
    zeta_sp: 0.4
    omega_sp: 0.69
    inv_T_theta2: 1.0
    tau: 0.08
  expect:
    level: 3
- name: 'C kink at zeta 0.3: on 0.9667 is L2'
  options:
    category: C
    aircraft_class: III
  params:
    zeta_sp: 0.3
    omega_sp: 0.9666666666666668
    inv_T_theta2: 1.0
    tau: 0.08
  expect:
    level: 2
- name: 'C kink at zeta 0.3: just above is L2, L3 under the SIDPAC box'
  options:
    category: C
    aircraft_class: III
  params:
    zeta_sp: 0.3
    omega_sp: 0.98
    inv_T_theta2: 1.0
    tau: 0.08
  expect:
    level: 2
    alternatives:
      sidpac-reading: 3
- name: 'C kink at zeta 0.3: just below is L3'
  options:
    category: C
    aircraft_class: III
  params:
    zeta_sp: 0.3
    omega_sp: 0.955
    inv_T_theta2: 1.0
    tau: 0.08
  expect:
    level: 3
- name: 'C kink at zeta 0.3: the former flat 0.7 line would have said L2'
  options:
    category: C
    aircraft_class: III
  params:
    zeta_sp: 0.3
    omega_sp: 0.8
    inv_T_theta2: 1.0
    tau: 0.08
  expect:
    level: 3
- name: C kink corner zeta 0.25, 1.1 is L2
  options:
    category: C
    aircraft_class: III
  params:
    zeta_sp: 0.25
    omega_sp: 1.1
    inv_T_theta2: 1.0
    tau: 0.08
  expect:
    level: 2
- name: C kink corner zeta just below 0.25 is L3
  options:
    category: C
    aircraft_class: III
  params:
    zeta_sp: 0.249
    omega_sp: 1.2
    inv_T_theta2: 1.0
    tau: 0.08
  expect:
    level: 3
- name: C L3 zeta on 0.10
  options:
    category: C
    aircraft_class: III
  params:
    zeta_sp: 0.1
    omega_sp: 0.5
    inv_T_theta2: 1.0
    tau: 0.08
  expect:
    level: 3
    alternatives:
      sidpac-reading: 4
- name: C L3 zeta just above 0.10
  options:
    category: C
    aircraft_class: III
  params:
    zeta_sp: 0.101
    omega_sp: 0.5
    inv_T_theta2: 1.0
    tau: 0.08
  expect:
    level: 3
- name: C L3 zeta just below 0.10 is beyond
  options:
    category: C
    aircraft_class: III
  params:
    zeta_sp: 0.099
    omega_sp: 0.5
    inv_T_theta2: 1.0
    tau: 0.08
  expect:
    level: 4
- name: C L3 omega T on 0.1
  options:
    category: C
    aircraft_class: III
  params:
    zeta_sp: 0.7
    omega_sp: 0.1
    inv_T_theta2: 1.0
    tau: 0.08
  expect:
    level: 3
- name: C L3 omega T just above 0.1
  options:
    category: C
    aircraft_class: III
  params:
    zeta_sp: 0.7
    omega_sp: 0.101
    inv_T_theta2: 1.0
    tau: 0.08
  expect:
    level: 3
- name: C L3 omega T just below 0.1 is beyond
  options:
    category: C
    aircraft_class: III
  params:
    zeta_sp: 0.7
    omega_sp: 0.099
    inv_T_theta2: 1.0
    tau: 0.08
  expect:
    level: 4
- name: C tau 0.21 L3
  options:
    category: C
    aircraft_class: III
  params:
    zeta_sp: 0.7
    omega_sp: 1.5
    inv_T_theta2: 1.0
    tau: 0.21
  expect:
    level: 3
- name: C tau 0.26 beyond
  options:
    category: C
    aircraft_class: III
  params:
    zeta_sp: 0.7
    omega_sp: 1.5
    inv_T_theta2: 1.0
    tau: 0.26
  expect:
    level: 4
- name: B on 1.0
  options:
    category: B
    aircraft_class: III
  params:
    zeta_sp: 0.7
    omega_sp: 1.0
    inv_T_theta2: 1.0
    tau: 0.1
  expect:
    level: 1
- name: B just above 1.0
  options:
    category: B
    aircraft_class: III
  params:
    zeta_sp: 0.7
    omega_sp: 1.01
    inv_T_theta2: 1.0
    tau: 0.1
  expect:
    level: 1
- name: B 0.99 L2
  options:
    category: B
    aircraft_class: III
  params:
    zeta_sp: 0.7
    omega_sp: 0.99
    inv_T_theta2: 1.0
    tau: 0.1
  expect:
    level: 2
- name: B on 0.6 is L2
  options:
    category: B
    aircraft_class: III
  params:
    zeta_sp: 0.7
    omega_sp: 0.6
    inv_T_theta2: 1.0
    tau: 0.08
  expect:
    level: 2
- name: B just above 0.6 is L2
  options:
    category: B
    aircraft_class: III
  params:
    zeta_sp: 0.7
    omega_sp: 0.61
    inv_T_theta2: 1.0
    tau: 0.08
  expect:
    level: 2
- name: B just below 0.6 is L3
  options:
    category: B
    aircraft_class: III
  params:
    zeta_sp: 0.7
    omega_sp: 0.59
    inv_T_theta2: 1.0
    tau: 0.08
  expect:
    level: 3
- name: B zeta 0.29 L2
  options:
    category: B
    aircraft_class: III
  params:
    zeta_sp: 0.29
    omega_sp: 2.0
    inv_T_theta2: 1.0
    tau: 0.1
  expect:
    level: 2
- name: A on 1.5 is L1, L2 under the SIDPAC 1.85
  options:
    category: A
  params:
    zeta_sp: 0.7
    omega_sp: 1.5
    inv_T_theta2: 1.0
    tau: 0.08
  expect:
    level: 1
    alternatives:
      sidpac-reading: 2
- name: A just above 1.5 is L1
  options:
    category: A
  params:
    zeta_sp: 0.7
    omega_sp: 1.51
    inv_T_theta2: 1.0
    tau: 0.08
  expect:
    level: 1
- name: A just below 1.5 is L2
  options:
    category: A
  params:
    zeta_sp: 0.7
    omega_sp: 1.49
    inv_T_theta2: 1.0
    tau: 0.08
  expect:
    level: 2
- name: A on 1.0 is L2
  options:
    category: A
  params:
    zeta_sp: 0.7
    omega_sp: 1.0
    inv_T_theta2: 1.0
    tau: 0.08
  expect:
    level: 2
- name: A just above 1.0 is L2
  options:
    category: A
  params:
    zeta_sp: 0.7
    omega_sp: 1.01
    inv_T_theta2: 1.0
    tau: 0.08
  expect:
    level: 2
- name: A just below 1.0 is L3
  options:
    category: A
  params:
    zeta_sp: 0.7
    omega_sp: 0.99
    inv_T_theta2: 1.0
    tau: 0.08
  expect:
    level: 3
- name: A zeta on 0.35 is L1
  options:
    category: A
  params:
    zeta_sp: 0.35
    omega_sp: 2.0
    inv_T_theta2: 1.0
    tau: 0.08
  expect:
    level: 1
- name: A zeta just below 0.35 is L2
  options:
    category: A
  params:
    zeta_sp: 0.349
    omega_sp: 2.0
    inv_T_theta2: 1.0
    tau: 0.08
  expect:
    level: 2
- name: applied to Class I says so
  options:
    category: C
    aircraft_class: I
  params:
    zeta_sp: 0.7
    omega_sp: 1.5
    inv_T_theta2: 1.0
    tau: 0.08
  expect:
    level: 1
- name: missing tau
  options:
    category: C
  params:
    zeta_sp: 0.7
    omega_sp: 2.0
    inv_T_theta2: 1.0
  expect:
    evaluated: false
    reason_contains: tau
