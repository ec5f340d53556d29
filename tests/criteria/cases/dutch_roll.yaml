# Dutch roll minima zeta_d / zeta_d omega_d / omega_d: MIL-F-8785C 3.3.1.1 Table VI (the same in
# MIL-STD-1797A Table XL): A (CO, GA) IV 0.4 / - / 1.0; A I, IV 0.19 / 0.35 / 1.0; A II, III
# 0.19 / 0.35 / 0.4; B 0.08 / 0.15 / 0.4; C I, II-C, IV 0.08 / 0.15 / 1.0; C II-L, III 0.08 /
# 0.10 / 0.4; L2 0.02 / 0.05 / 0.4; L3 0 / - / 0.4. Footnotes: zeta_d omega_d minimum + 0.014,
# 0.009, 0.005 x (omega_d^2 |phi/beta|_d - 20) when that exceeds 20 (rad/s)^2; Class III never
# needs more than zeta_d 0.7.
criterion: dutch_roll
cases:
- name: A I L1
  options:
    category: A
    aircraft_class: I
  params:
    zeta_d: 0.2
    omega_d: 2.0
  expect:
    level: 1
  values:
    zeta_omega_d: 0.4
- name: A I on zeta 0.19
  options:
    category: A
    aircraft_class: I
  params:
    zeta_d: 0.19
    omega_d: 2.0
  expect:
    level: 1
- name: A I just below zeta 0.19
  options:
    category: A
    aircraft_class: I
  params:
    zeta_d: 0.189
    omega_d: 2.0
  expect:
    level: 2
    passed: false
- name: A I on zeta omega 0.35
  options:
    category: A
    aircraft_class: I
  params:
    zeta_d: 0.25
    omega_d: 1.4
  expect:
    level: 1
- name: A I just below zeta omega 0.35
  options:
    category: A
    aircraft_class: I
  params:
    zeta_d: 0.25
    omega_d: 1.39
  expect:
    level: 2
- name: A II omega 0.5 L1
  options:
    category: A
    aircraft_class: II
  params:
    zeta_d: 0.8
    omega_d: 0.5
  expect:
    level: 1
- name: A I omega 0.5 L2
  options:
    category: A
    aircraft_class: I
  params:
    zeta_d: 0.8
    omega_d: 0.5
  expect:
    level: 2
- name: A IV needs the flight phase (CO/GA row)
  options:
    category: A
    aircraft_class: IV
  params:
    zeta_d: 0.3
    omega_d: 1.5
  expect:
    evaluated: false
    reason_contains: flight_phase
- name: CO IV on zeta 0.4
  options:
    category: A
    aircraft_class: IV
    flight_phase: CO
  params:
    zeta_d: 0.4
    omega_d: 2.0
  expect:
    level: 1
    source_contains: CO and GA
- name: CO IV just above zeta 0.4
  options:
    category: A
    aircraft_class: IV
    flight_phase: CO
  params:
    zeta_d: 0.41
    omega_d: 2.0
  expect:
    level: 1
- name: CO IV just below zeta 0.4
  options:
    category: A
    aircraft_class: IV
    flight_phase: CO
  params:
    zeta_d: 0.39
    omega_d: 2.0
  expect:
    level: 2
- name: CO IV on omega 1.0
  options:
    category: A
    aircraft_class: IV
    flight_phase: CO
  params:
    zeta_d: 0.5
    omega_d: 1.0
  expect:
    level: 1
- name: CO IV just above omega 1.0
  options:
    category: A
    aircraft_class: IV
    flight_phase: CO
  params:
    zeta_d: 0.5
    omega_d: 1.01
  expect:
    level: 1
- name: CO IV just below omega 1.0
  options:
    category: A
    aircraft_class: IV
    flight_phase: CO
  params:
    zeta_d: 0.5
    omega_d: 0.99
  expect:
    level: 2
- name: GA IV zeta 0.3 is L2
  options:
    category: A
    aircraft_class: IV
    flight_phase: GA
  params:
    zeta_d: 0.3
    omega_d: 1.5
  expect:
    level: 2
- name: TF IV takes the general Class IV row
  options:
    category: A
    aircraft_class: IV
    flight_phase: TF
  params:
    zeta_d: 0.3
    omega_d: 1.5
  expect:
    level: 1
- name: CO I takes the Class I row
  options:
    category: A
    aircraft_class: I
    flight_phase: CO
  params:
    zeta_d: 0.3
    omega_d: 1.5
  expect:
    level: 1
- name: B L1 on minima
  options:
    category: B
  params:
    zeta_d: 0.08
    omega_d: 1.875
  expect:
    level: 1
- name: C III on minima
  options:
    category: C
    aircraft_class: III
  params:
    zeta_d: 0.08
    omega_d: 1.25
  expect:
    level: 1
- name: C I same point L2
  options:
    category: C
    aircraft_class: I
  params:
    zeta_d: 0.08
    omega_d: 1.25
  expect:
    level: 2
- name: C II-C on zeta omega 0.15
  options:
    category: C
    aircraft_class: II-C
  params:
    zeta_d: 0.1
    omega_d: 1.5
  expect:
    level: 1
- name: C II-C just above zeta omega 0.15
  options:
    category: C
    aircraft_class: II-C
  params:
    zeta_d: 0.1
    omega_d: 1.51
  expect:
    level: 1
- name: C II-C just below zeta omega 0.15
  options:
    category: C
    aircraft_class: II-C
  params:
    zeta_d: 0.1
    omega_d: 1.49
  expect:
    level: 2
- name: C II-C on omega 1.0
  options:
    category: C
    aircraft_class: II-C
  params:
    zeta_d: 0.2
    omega_d: 1.0
  expect:
    level: 1
- name: C II-C just above omega 1.0
  options:
    category: C
    aircraft_class: II-C
  params:
    zeta_d: 0.2
    omega_d: 1.01
  expect:
    level: 1
- name: C II-C just below omega 1.0
  options:
    category: C
    aircraft_class: II-C
  params:
    zeta_d: 0.2
    omega_d: 0.99
  expect:
    level: 2
- name: C II-L on zeta omega 0.10
  options:
    category: C
    aircraft_class: II-L
  params:
    zeta_d: 0.1
    omega_d: 1.0
  expect:
    level: 1
- name: C II-L just above zeta omega 0.10
  options:
    category: C
    aircraft_class: II-L
  params:
    zeta_d: 0.1
    omega_d: 1.01
  expect:
    level: 1
- name: C II-L just below zeta omega 0.10
  options:
    category: C
    aircraft_class: II-L
  params:
    zeta_d: 0.1
    omega_d: 0.99
  expect:
    level: 2
- name: C II-L omega 0.5 is L1
  options:
    category: C
    aircraft_class: II-L
  params:
    zeta_d: 0.3
    omega_d: 0.5
  expect:
    level: 1
- name: C II must say II-C or II-L
  options:
    category: C
    aircraft_class: II
  params:
    zeta_d: 0.2
    omega_d: 1.5
  expect:
    evaluated: false
    reason_contains: II-L (land-based)
- name: A II-C uses the Class II row
  options:
    category: A
    aircraft_class: II-C
  params:
    zeta_d: 0.8
    omega_d: 0.5
  expect:
    level: 1
- name: 'phi/beta: L1 minimum raised to 0.406, on it'
  options:
    category: A
    aircraft_class: I
  params:
    zeta_d: 0.203
    omega_d: 2.0
    phi_beta_d: 6.0
  expect:
    level: 1
- name: 'phi/beta: just above the raised 0.406'
  options:
    category: A
    aircraft_class: I
  params:
    zeta_d: 0.204
    omega_d: 2.0
    phi_beta_d: 6.0
  expect:
    level: 1
- name: 'phi/beta: just below the raised 0.406 is L2'
  options:
    category: A
    aircraft_class: I
  params:
    zeta_d: 0.202
    omega_d: 2.0
    phi_beta_d: 6.0
  expect:
    level: 2
- name: 'phi/beta: L2 minimum raised to 0.086, on it'
  options:
    category: A
    aircraft_class: I
  params:
    zeta_d: 0.043
    omega_d: 2.0
    phi_beta_d: 6.0
  expect:
    level: 2
- name: 'phi/beta: just below the raised 0.086 is L3'
  options:
    category: A
    aircraft_class: I
  params:
    zeta_d: 0.042
    omega_d: 2.0
    phi_beta_d: 6.0
  expect:
    level: 3
- name: 'phi/beta: L3 minimum raised to 0.02, on it'
  options:
    category: A
    aircraft_class: I
  params:
    zeta_d: 0.01
    omega_d: 2.0
    phi_beta_d: 6.0
  expect:
    level: 3
- name: 'phi/beta: just above the raised 0.02'
  options:
    category: A
    aircraft_class: I
  params:
    zeta_d: 0.0101
    omega_d: 2.0
    phi_beta_d: 6.0
  expect:
    level: 3
- name: 'phi/beta: just below the raised 0.02 is beyond L3'
  options:
    category: A
    aircraft_class: I
  params:
    zeta_d: 0.0099
    omega_d: 2.0
    phi_beta_d: 6.0
  expect:
    level: 4
- name: 'phi/beta: product on 20 raises nothing'
  options:
    category: A
    aircraft_class: I
  params:
    zeta_d: 0.19
    omega_d: 2.0
    phi_beta_d: 5.0
  expect:
    level: 1
- name: 'phi/beta: without it the reason says up to which ratio'
  options:
    category: A
    aircraft_class: I
  params:
    zeta_d: 0.19
    omega_d: 2.0
  expect:
    level: 1
    reason_contains: '|phi/beta|_d <= 5'
- name: A III zeta 0.7 is enough at low omega
  options:
    category: A
    aircraft_class: III
  params:
    zeta_d: 0.7
    omega_d: 0.45
  expect:
    level: 1
- name: A III zeta just above 0.7
  options:
    category: A
    aircraft_class: III
  params:
    zeta_d: 0.71
    omega_d: 0.45
  expect:
    level: 1
- name: A III zeta just below 0.7 is L2
  options:
    category: A
    aircraft_class: III
  params:
    zeta_d: 0.69
    omega_d: 0.45
  expect:
    level: 2
- name: A II zeta 0.7 at the same omega is L2 (no cap)
  options:
    category: A
    aircraft_class: II
  params:
    zeta_d: 0.7
    omega_d: 0.45
  expect:
    level: 2
- name: L3 low damping
  options:
    category: A
  params:
    zeta_d: 0.01
    omega_d: 1.0
  expect:
    level: 3
- name: negative damping beyond
  options:
    category: A
  params:
    zeta_d: -0.01
    omega_d: 1.0
  expect:
    level: 4
- name: omega 0.39 beyond
  options:
    category: B
  params:
    zeta_d: 0.5
    omega_d: 0.39
  expect:
    level: 4
- name: MIL-F-8785C Table VI cited
  options:
    category: B
    standard: MIL-F-8785C
  params:
    zeta_d: 0.5
    omega_d: 1.0
  expect:
    level: 1
    source_contains: Table VI
- name: MIL-STD-1797A Table XL cited
  options:
    category: B
  params:
    zeta_d: 0.5
    omega_d: 1.0
  expect:
    level: 1
    source_contains: Table XL
- name: missing omega_d
  params:
    zeta_d: 0.2
  expect:
    evaluated: false
    reason_contains: omega_d
