# omega_sp floors. MIL-F-8785C 3.2.2.1.1: Figure 1 (Category A) 1.0 rad/s for Level 1 and 0.6
# rad/s shared by Levels 2 and 3 (below it worse than Level 3); Figure 3 (Category C) 0.6 rad/s
# for Classes I, II-C and IV. MIL-STD-1797A App. A 4.2.1.2 (Dryden ShortPeriodCrit.m, SIDPAC
# wn_lim [1.0, 0.6, 0]): no Level 3 floor. No floor for Category B, nor for Category C Classes
# II-L and III.
criterion: omega_sp
cases:
- name: A 2.0 L1
  options:
    category: A
  params:
    omega_sp: 2.0
  expect:
    level: 1
    margin: 1.0
- name: A on 1.0
  options:
    category: A
  params:
    omega_sp: 1.0
  expect:
    level: 1
- name: A just above 1.0
  options:
    category: A
  params:
    omega_sp: 1.01
  expect:
    level: 1
- name: A just below 1.0
  options:
    category: A
  params:
    omega_sp: 0.999
  expect:
    level: 2
    passed: false
- name: A on 0.6
  options:
    category: A
  params:
    omega_sp: 0.6
  expect:
    level: 2
- name: A just above 0.6
  options:
    category: A
  params:
    omega_sp: 0.601
  expect:
    level: 2
- name: 'A just below 0.6 is L3 (1797A: no L3 floor)'
  options:
    category: A
  params:
    omega_sp: 0.599
  expect:
    level: 3
    alternatives:
      mil-f-8785c-reading: 4
- name: A just below 0.6 is beyond L3 (8785C Figure 1)
  options:
    category: A
    standard: MIL-F-8785C
  params:
    omega_sp: 0.599
  expect:
    level: 4
    alternatives:
      mil-std-1797a-reading: 3
- name: A on 0.6 is L2 under both
  options:
    category: A
    standard: MIL-F-8785C
  params:
    omega_sp: 0.6
  expect:
    level: 2
    alternatives: {}
- name: C IV on 0.6 is L1
  options:
    category: C
    aircraft_class: IV
  params:
    omega_sp: 0.6
  expect:
    level: 1
    source_contains: Figure 3
- name: C IV just above 0.6 is L1
  options:
    category: C
    aircraft_class: IV
  params:
    omega_sp: 0.61
  expect:
    level: 1
- name: C IV just below 0.6 is beyond L3
  options:
    category: C
    aircraft_class: IV
  params:
    omega_sp: 0.59
  expect:
    level: 4
- name: C I just below 0.6 is beyond L3
  options:
    category: C
    aircraft_class: I
  params:
    omega_sp: 0.59
  expect:
    level: 4
- name: C II-C just below 0.6 is beyond L3
  options:
    category: C
    aircraft_class: II-C
  params:
    omega_sp: 0.59
  expect:
    level: 4
- name: C III has no floors
  options:
    category: C
    aircraft_class: III
  params:
    omega_sp: 0.7
  expect:
    evaluated: false
    reason_contains: Class III
- name: C II-L has no floors
  options:
    category: C
    aircraft_class: II-L
  params:
    omega_sp: 0.7
  expect:
    evaluated: false
- name: C II must say II-C or II-L
  options:
    category: C
    aircraft_class: II
  params:
    omega_sp: 0.7
  expect:
    evaluated: false
    reason_contains: II-C (carrier-based)
- name: B has no floors
  options:
    category: B
  params:
    omega_sp: 2.0
  expect:
    evaluated: false
    reason_contains: Category B
