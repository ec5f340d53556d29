# zeta_sp limits of the CAP table: MIL-F-8785C 3.2.2.1.2 Table IV (Level 3 0.15 in every
# category); MIL-STD-1797A App. A 4.2.1.2 as the Dryden CapCrit.m gives it (Category B Level 3
# 0.10). Each reading is the other's named alternative.
criterion: zeta_sp
cases:
- name: A 0.7 L1
  options:
    category: A
  params:
    zeta_sp: 0.7
  expect:
    level: 1
    passed: true
    margin: 0.35
- name: A on 0.35
  options:
    category: A
  params:
    zeta_sp: 0.35
  expect:
    level: 1
- name: A just below 0.35
  options:
    category: A
  params:
    zeta_sp: 0.3499
  expect:
    level: 2
    passed: false
- name: A on 1.30
  options:
    category: A
  params:
    zeta_sp: 1.3
  expect:
    level: 1
- name: A just above 1.30
  options:
    category: A
  params:
    zeta_sp: 1.3001
  expect:
    level: 2
- name: A 2.01 L3
  options:
    category: A
  params:
    zeta_sp: 2.01
  expect:
    level: 3
- name: A 0.149 beyond
  options:
    category: A
  params:
    zeta_sp: 0.149
  expect:
    level: 4
- name: B 0.30 L1
  options:
    category: B
  params:
    zeta_sp: 0.3
  expect:
    level: 1
- name: B 0.299 L2
  options:
    category: B
  params:
    zeta_sp: 0.299
  expect:
    level: 2
- name: B on 0.10 is L3 (1797A)
  options:
    category: B
  params:
    zeta_sp: 0.1
  expect:
    level: 3
    alternatives:
      mil-f-8785c-reading: 4
- name: B just above 0.10 is L3 (1797A)
  options:
    category: B
  params:
    zeta_sp: 0.101
  expect:
    level: 3
- name: B just below 0.10 is beyond L3 (1797A)
  options:
    category: B
  params:
    zeta_sp: 0.099
  expect:
    level: 4
    alternatives: {}
- name: B on 0.15 is L3 (8785C)
  options:
    category: B
    standard: MIL-F-8785C
  params:
    zeta_sp: 0.15
  expect:
    level: 3
    alternatives: {}
    source_contains: Table IV
- name: B just above 0.15 is L3 (8785C)
  options:
    category: B
    standard: MIL-F-8785C
  params:
    zeta_sp: 0.151
  expect:
    level: 3
- name: B just below 0.15 is beyond L3 (8785C), L3 under the 1797A alternative
  options:
    category: B
    standard: MIL-F-8785C
  params:
    zeta_sp: 0.149
  expect:
    level: 4
    alternatives:
      mil-std-1797a-reading: 3
- name: C 0.25 L2
  options:
    category: C
  params:
    zeta_sp: 0.25
  expect:
    level: 2
- name: C 0.249 L3
  options:
    category: C
  params:
    zeta_sp: 0.249
  expect:
    level: 3
- name: missing
  params: {}
  expect:
    evaluated: false
    passed: false
