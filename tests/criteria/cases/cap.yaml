# CAP = omega_sp^2 / (n/alpha) with n/alpha given (g/rad), so CAP is exact; one case goes
# through V/g * 1/T_theta2. Truth: MIL-F-8785C 3.2.2.1.1 Figures 1-3 (CAP lines 0.28/0.16 A,
# 0.085/0.038 B, 0.16/0.036 C; Levels 2 and 3 share the lower line; Category A frequency floors
# 1.0 and 0.6 rad/s; Category C, Classes I, II-C, IV: n/alpha >= 1.8 g/rad for Levels 1-2 and
# omega_sp >= 0.6 rad/s) and Table IV (zeta_sp); MIL-STD-1797A App. A 4.2.1.2 as the Dryden
# CapCrit.m / ShortPeriodCrit.m and SIDPAC give it (Category B Level 3 zeta_sp 0.10, Category
# C Level 2 CAP 0.05, no Category A Level 3 floor). Default standard MIL-STD-1797A.
criterion: cap
cases:
- name: A L1 centre
  options:
    category: A
  params:
    zeta_sp: 0.7
    omega_sp: 2.0
  n_alpha: 10.0
  expect:
    level: 1
    passed: true
  values:
    cap: 0.4
- name: A CAP on L1 low 0.28
  options:
    category: A
  params:
    zeta_sp: 0.7
    omega_sp: 1.6733200530681511
  n_alpha: 10.0
  expect:
    level: 1
    passed: true
- name: A CAP just above 0.28
  options:
    category: A
  params:
    zeta_sp: 0.7
    omega_sp: 1.6763054614240211
  n_alpha: 10.0
  expect:
    level: 1
- name: A CAP just below 0.28
  options:
    category: A
  params:
    zeta_sp: 0.7
    omega_sp: 1.6703293088490065
  n_alpha: 10.0
  expect:
    level: 2
    passed: false
- name: A CAP on L1 high 3.6
  options:
    category: A
  params:
    zeta_sp: 0.7
    omega_sp: 6.0
  n_alpha: 10.0
  expect:
    level: 1
- name: A CAP just above 3.6
  options:
    category: A
  params:
    zeta_sp: 0.7
    omega_sp: 6.008327554319921
  n_alpha: 10.0
  expect:
    level: 2
- name: A zeta on 0.35
  options:
    category: A
  params:
    zeta_sp: 0.35
    omega_sp: 2.0
  n_alpha: 10.0
  expect:
    level: 1
    margin: 0.0
- name: A zeta just below 0.35
  options:
    category: A
  params:
    zeta_sp: 0.349
    omega_sp: 2.0
  n_alpha: 10.0
  expect:
    level: 2
    passed: false
- name: A zeta just above 1.30
  options:
    category: A
  params:
    zeta_sp: 1.301
    omega_sp: 2.0
  n_alpha: 10.0
  expect:
    level: 2
- name: A CAP on 0.16 is L2 (1797A)
  options:
    category: A
    standard: MIL-STD-1797A
  params:
    zeta_sp: 0.7
    omega_sp: 1.2649110640673518
  n_alpha: 10.0
  expect:
    level: 2
- name: A CAP just above 0.16 is L2 (1797A)
  options:
    category: A
    standard: MIL-STD-1797A
  params:
    zeta_sp: 0.7
    omega_sp: 1.2688577540449522
  n_alpha: 10.0
  expect:
    level: 2
- name: A CAP just below 0.16 is beyond L3 (1797A)
  options:
    category: A
    standard: MIL-STD-1797A
  params:
    zeta_sp: 0.7
    omega_sp: 1.2609520212918492
  n_alpha: 10.0
  expect:
    level: 4
- name: A CAP on 0.16 with L3 damping is L3 (1797A)
  options:
    category: A
    standard: MIL-STD-1797A
  params:
    zeta_sp: 0.2
    omega_sp: 1.2649110640673518
  n_alpha: 10.0
  expect:
    level: 3
- name: A CAP just below 0.16 with L3 damping is beyond (1797A)
  options:
    category: A
    standard: MIL-STD-1797A
  params:
    zeta_sp: 0.2
    omega_sp: 1.2609520212918492
  n_alpha: 10.0
  expect:
    level: 4
- name: A CAP on 0.16 is L2 (8785C)
  options:
    category: A
    standard: MIL-F-8785C
  params:
    zeta_sp: 0.7
    omega_sp: 1.2649110640673518
  n_alpha: 10.0
  expect:
    level: 2
- name: A CAP just above 0.16 is L2 (8785C)
  options:
    category: A
    standard: MIL-F-8785C
  params:
    zeta_sp: 0.7
    omega_sp: 1.2688577540449522
  n_alpha: 10.0
  expect:
    level: 2
- name: A CAP just below 0.16 is beyond L3 (8785C)
  options:
    category: A
    standard: MIL-F-8785C
  params:
    zeta_sp: 0.7
    omega_sp: 1.2609520212918492
  n_alpha: 10.0
  expect:
    level: 4
- name: A CAP on 0.16 with L3 damping is L3 (8785C)
  options:
    category: A
    standard: MIL-F-8785C
  params:
    zeta_sp: 0.2
    omega_sp: 1.2649110640673518
  n_alpha: 10.0
  expect:
    level: 3
- name: A CAP just below 0.16 with L3 damping is beyond (8785C)
  options:
    category: A
    standard: MIL-F-8785C
  params:
    zeta_sp: 0.2
    omega_sp: 1.2609520212918492
  n_alpha: 10.0
  expect:
    level: 4
- name: A zeta 0.15 is L3
  options:
    category: A
  params:
    zeta_sp: 0.15
    omega_sp: 2.0
  n_alpha: 10.0
  expect:
    level: 3
- name: A zeta 0.149 beyond L3
  options:
    category: A
  params:
    zeta_sp: 0.149
    omega_sp: 2.0
  n_alpha: 10.0
  expect:
    level: 4
    passed: false
- name: A L2 passes when Level 2 required
  options:
    category: A
    required_level: 2
  params:
    zeta_sp: 0.3
    omega_sp: 2.0
  n_alpha: 10.0
  expect:
    level: 2
    passed: true
- name: A omega on the 1.0 floor is L1
  options:
    category: A
  params:
    zeta_sp: 0.7
    omega_sp: 1.0
  n_alpha: 2.0
  expect:
    level: 1
- name: A omega just above 1.0 is L1
  options:
    category: A
  params:
    zeta_sp: 0.7
    omega_sp: 1.01
  n_alpha: 2.0
  expect:
    level: 1
- name: A omega just below 1.0 with L1 CAP is L2
  options:
    category: A
  params:
    zeta_sp: 0.7
    omega_sp: 0.99
  n_alpha: 2.0
  expect:
    level: 2
- name: A omega 0.55 under the 0.6 floor is L3 (1797A), beyond (8785C alternative)
  options:
    category: A
  params:
    zeta_sp: 0.7
    omega_sp: 0.55
  n_alpha: 1.5
  expect:
    level: 3
    alternatives:
      mil-f-8785c-reading: 4
- name: A omega 0.55 under the 0.6 floor is beyond L3 (8785C)
  options:
    category: A
    standard: MIL-F-8785C
  params:
    zeta_sp: 0.7
    omega_sp: 0.55
  n_alpha: 1.5
  expect:
    level: 4
    alternatives:
      mil-std-1797a-reading: 3
    source_contains: MIL-F-8785C
- name: A omega on 0.6 is L2 (8785C)
  options:
    category: A
    standard: MIL-F-8785C
  params:
    zeta_sp: 0.7
    omega_sp: 0.6
  n_alpha: 1.2
  expect:
    level: 2
- name: A omega just above 0.6 is L2 (8785C)
  options:
    category: A
    standard: MIL-F-8785C
  params:
    zeta_sp: 0.7
    omega_sp: 0.61
  n_alpha: 1.2
  expect:
    level: 2
- name: B CAP on 0.085
  options:
    category: B
  params:
    zeta_sp: 1.0
    omega_sp: 0.9219544457292888
  n_alpha: 10.0
  expect:
    level: 1
- name: B CAP just above 0.085
  options:
    category: B
  params:
    zeta_sp: 1.0
    omega_sp: 0.9273618495495703
  n_alpha: 10.0
  expect:
    level: 1
- name: B CAP just below 0.085
  options:
    category: B
  params:
    zeta_sp: 1.0
    omega_sp: 0.9165151389911681
  n_alpha: 10.0
  expect:
    level: 2
  values:
    cap: 0.084
- name: B zeta 2.0 is L1
  options:
    category: B
  params:
    zeta_sp: 2.0
    omega_sp: 2.0
  n_alpha: 10.0
  expect:
    level: 1
- name: B zeta 2.01 is L3
  options:
    category: B
  params:
    zeta_sp: 2.01
    omega_sp: 2.0
  n_alpha: 10.0
  expect:
    level: 3
- name: B CAP 0.038 is L2
  options:
    category: B
  params:
    zeta_sp: 1.0
    omega_sp: 0.6164414002968976
  n_alpha: 10.0
  expect:
    level: 2
- name: B CAP just above 0.038 is L2
  options:
    category: B
  params:
    zeta_sp: 1.0
    omega_sp: 0.6244997998398398
  n_alpha: 10.0
  expect:
    level: 2
- name: B CAP just below 0.038 is beyond L3 (8785C Figure 2 L3 line)
  options:
    category: B
  params:
    zeta_sp: 1.0
    omega_sp: 0.6082762530298219
  n_alpha: 10.0
  expect:
    level: 4
    source_contains: Figure 2
- name: B zeta 0.12 is L3 under 1797A, beyond under the 8785C alternative
  options:
    category: B
  params:
    zeta_sp: 0.12
    omega_sp: 2.0
  n_alpha: 10.0
  expect:
    level: 3
    alternatives:
      mil-f-8785c-reading: 4
- name: B zeta 0.12 is beyond L3 under 8785C, L3 under the 1797A alternative
  options:
    category: B
    standard: MIL-F-8785C
  params:
    zeta_sp: 0.12
    omega_sp: 2.0
  n_alpha: 10.0
  expect:
    level: 4
    alternatives:
      mil-std-1797a-reading: 3
- name: B zeta far from both readings has no alternative
  options:
    category: B
  params:
    zeta_sp: 0.7
    omega_sp: 2.0
  n_alpha: 10.0
  expect:
    level: 1
    alternatives: {}
- name: C CAP 0.16 is L1
  options:
    category: C
  params:
    zeta_sp: 0.7
    omega_sp: 1.2649110640673518
  n_alpha: 10.0
  expect:
    level: 1
- name: C CAP 0.159 is L2
  options:
    category: C
  params:
    zeta_sp: 0.7
    omega_sp: 1.2609520212918492
  n_alpha: 10.0
  expect:
    level: 2
- name: C CAP on 0.05 is L2 (1797A)
  options:
    category: C
  params:
    zeta_sp: 0.7
    omega_sp: 0.7071067811865476
  n_alpha: 10.0
  expect:
    level: 2
    alternatives: {}
- name: C CAP just above 0.05 is L2 (1797A)
  options:
    category: C
  params:
    zeta_sp: 0.7
    omega_sp: 0.714142842854285
  n_alpha: 10.0
  expect:
    level: 2
- name: C CAP 0.049 is L3 (1797A), L2 under the 8785C 0.036 alternative
  options:
    category: C
  params:
    zeta_sp: 0.7
    omega_sp: 0.7
  n_alpha: 10.0
  expect:
    level: 3
    alternatives:
      mil-f-8785c-reading: 2
- name: C CAP on 0.036 is L2 (8785C)
  options:
    category: C
    standard: MIL-F-8785C
  params:
    zeta_sp: 0.7
    omega_sp: 0.6
  n_alpha: 10.0
  expect:
    level: 2
    alternatives:
      mil-std-1797a-reading: 3
- name: C CAP just above 0.036 is L2 (8785C)
  options:
    category: C
    standard: MIL-F-8785C
  params:
    zeta_sp: 0.7
    omega_sp: 0.6082762530298219
  n_alpha: 10.0
  expect:
    level: 2
- name: C CAP just below 0.036 is beyond L3 (8785C Figure 3 L3 line)
  options:
    category: C
    standard: MIL-F-8785C
  params:
    zeta_sp: 0.7
    omega_sp: 0.5916079783099616
  n_alpha: 10.0
  expect:
    level: 4
- name: C CAP just below 0.036 is beyond L3 (1797A keeps the 8785C L3 line)
  options:
    category: C
  params:
    zeta_sp: 0.7
    omega_sp: 0.5916079783099616
  n_alpha: 10.0
  expect:
    level: 4
    source_contains: MIL-F-8785C
- name: C I n/alpha on 1.8 is L1
  options:
    category: C
    aircraft_class: I
  params:
    zeta_sp: 0.7
    omega_sp: 1.0
  n_alpha: 1.8
  expect:
    level: 1
- name: C I n/alpha just above 1.8 is L1
  options:
    category: C
    aircraft_class: I
  params:
    zeta_sp: 0.7
    omega_sp: 1.0
  n_alpha: 1.81
  expect:
    level: 1
- name: C I n/alpha just below 1.8 is L3
  options:
    category: C
    aircraft_class: I
  params:
    zeta_sp: 0.7
    omega_sp: 1.0
  n_alpha: 1.79
  expect:
    level: 3
- name: C II-C n/alpha just below 1.8 is L3
  options:
    category: C
    aircraft_class: II-C
  params:
    zeta_sp: 0.7
    omega_sp: 1.0
  n_alpha: 1.79
  expect:
    level: 3
- name: C II-L has no n/alpha floor
  options:
    category: C
    aircraft_class: II-L
  params:
    zeta_sp: 0.7
    omega_sp: 1.0
  n_alpha: 1.0
  expect:
    level: 1
- name: C III has no n/alpha floor
  options:
    category: C
    aircraft_class: III
  params:
    zeta_sp: 0.7
    omega_sp: 1.0
  n_alpha: 1.0
  expect:
    level: 1
- name: C IV omega on 0.6 is L1
  options:
    category: C
    aircraft_class: IV
  params:
    zeta_sp: 0.7
    omega_sp: 0.6
  n_alpha: 2.0
  expect:
    level: 1
- name: C IV omega just above 0.6 is L1
  options:
    category: C
    aircraft_class: IV
  params:
    zeta_sp: 0.7
    omega_sp: 0.61
  n_alpha: 2.0
  expect:
    level: 1
- name: C IV omega just below 0.6 is beyond L3
  options:
    category: C
    aircraft_class: IV
  params:
    zeta_sp: 0.7
    omega_sp: 0.59
  n_alpha: 2.0
  expect:
    level: 4
- name: C III omega 0.59 has no floor
  options:
    category: C
    aircraft_class: III
  params:
    zeta_sp: 0.7
    omega_sp: 0.59
  n_alpha: 2.0
  expect:
    level: 1
- name: n/alpha from V and 1/T_theta2
  options:
    category: A
  params:
    zeta_sp: 0.7
    omega_sp: 2.0
    inv_T_theta2: 0.8
  V_tas_mps: 100.0
  expect:
    level: 1
  values:
    n_alpha: 8.157729703823426
    cap: 0.4903325
- name: company criteria override
  options:
    category: A
  overrides:
    cap.A.level_1.cap: [0.5, 3.6]
  params:
    zeta_sp: 0.7
    omega_sp: 2.0
  n_alpha: 10.0
  expect:
    level: 2
    boundary_set: spec
    advisory: false
- name: zeta near boundary is level-uncertain
  options:
    category: A
  params:
    zeta_sp: [0.36, 0.02]
    omega_sp: [2.0, 0.05]
  n_alpha: 10.0
  expect:
    level: 1
    level_uncertain: true
- name: zeta far from boundary is level-certain
  options:
    category: A
  params:
    zeta_sp: [0.7, 0.02]
    omega_sp: [2.0, 0.05]
  n_alpha: 10.0
  expect:
    level: 1
    level_uncertain: false
    advisory: false
- name: no V_tas and no n_alpha
  params:
    zeta_sp: 0.7
    omega_sp: 2.0
    inv_T_theta2: 0.8
  expect:
    evaluated: false
    passed: false
    reason_contains: V_tas
- name: missing omega_sp
  params:
    zeta_sp: 0.7
  n_alpha: 10.0
  expect:
    evaluated: false
    reason_contains: omega_sp
