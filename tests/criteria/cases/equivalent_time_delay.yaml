# tau <= 0.10 / 0.20 / 0.25 s: MIL-STD-1797A App. A 4.2.1.2 (SIDPAC tau_lim), the same numbers
# on the roll axis (Table XXVII). MIL-F-8785C sets none here, so they hold under both standards.
criterion: equivalent_time_delay
cases:
- name: 0.05 L1
  params:
    tau: 0.05
  expect:
    level: 1
    passed: true
    margin: 0.05
    source_contains: App. A 4.2.1.2
- name: on 0.10
  params:
    tau: 0.1
  expect:
    level: 1
- name: just below 0.10
  params:
    tau: 0.0999
  expect:
    level: 1
- name: just above 0.10
  params:
    tau: 0.1001
  expect:
    level: 2
    passed: false
- name: on 0.20
  params:
    tau: 0.2
  expect:
    level: 2
- name: just above 0.20
  params:
    tau: 0.2001
  expect:
    level: 3
- name: on 0.25
  params:
    tau: 0.25
  expect:
    level: 3
- name: just above 0.25
  params:
    tau: 0.2501
  expect:
    level: 4
    passed: false
- name: the same under MIL-F-8785C (1797A numbers kept)
  params:
    tau: 0.15
  expect:
    level: 2
    source_contains: MIL-STD-1797A
  options:
    standard: MIL-F-8785C
- name: seed alias T_theta
  params:
    T_theta: 0.15
  expect:
    level: 2
- name: L2 required
  params:
    tau: 0.15
  expect:
    level: 2
    passed: true
    margin: 0.05
  options:
    required_level: 2
- name: uncertain near 0.10
  params:
    tau: [0.095, 0.01]
  expect:
    level: 1
    level_uncertain: true
- name: certain
  params:
    tau: [0.05, 0.01]
  expect:
    level: 1
    level_uncertain: false
- name: missing
  params:
    K: 1.0
  expect:
    evaluated: false
    reason_contains: tau
