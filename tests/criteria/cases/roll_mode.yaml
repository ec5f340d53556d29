# Roll-mode T_R maxima: MIL-F-8785C 3.3.1.2 Table VII (the same in MIL-STD-1797A Table XXIV):
# A I, IV 1.0 / 1.4; A II, III 1.4 / 3.0; B 1.4 / 3.0; C I, II-C, IV 1.0 / 1.4; C II-L, III
# 1.4 / 3.0; Level 3 10 s.
criterion: roll_mode
cases:
- name: A I on 1.0
  options:
    category: A
    aircraft_class: I
  params:
    inv_T_R: 1.0
  expect:
    level: 1
  values:
    T_R: 1.0
- name: A I just over 1.0
  options:
    category: A
    aircraft_class: I
  params:
    inv_T_R: 0.9900000000009899
  expect:
    level: 2
    passed: false
    unverified: false
- name: A II on 1.4
  options:
    category: A
    aircraft_class: II
  params:
    inv_T_R: 0.7142857142857143
  expect:
    level: 1
- name: A I T_R 2 L3
  options:
    category: A
    aircraft_class: I
  params:
    inv_T_R: 0.5
  expect:
    level: 3
- name: A I on 1.4 is L2
  options:
    category: A
    aircraft_class: I
  params:
    inv_T_R: 0.7142857142857143
  expect:
    level: 2
- name: A I just over 1.4 is L3
  options:
    category: A
    aircraft_class: I
  params:
    inv_T_R: 0.7092198581560284
  expect:
    level: 3
- name: B T_R 1.5 L2
  options:
    category: B
  params:
    inv_T_R: 0.6666666666666666
  expect:
    level: 2
- name: B T_R 3.0 L2
  options:
    category: B
  params:
    inv_T_R: 0.3333333333333333
  expect:
    level: 2
- name: B T_R just over 3.0 L3
  options:
    category: B
  params:
    inv_T_R: 0.33222591362126247
  expect:
    level: 3
- name: on 10 L3
  options:
    category: B
  params:
    inv_T_R: 0.1
  expect:
    level: 3
- name: just over 10 beyond
  options:
    category: B
  params:
    inv_T_R: 0.0990000000099
  expect:
    level: 4
- name: C II-C on 1.0 is L1
  options:
    category: C
    aircraft_class: II-C
  params:
    inv_T_R: 1.0
  expect:
    level: 1
- name: C II-C just under 1.0 is L1
  options:
    category: C
    aircraft_class: II-C
  params:
    inv_T_R: 1.0101010101010102
  expect:
    level: 1
- name: C II-C just over 1.0 is L2
  options:
    category: C
    aircraft_class: II-C
  params:
    inv_T_R: 0.9900990099009901
  expect:
    level: 2
- name: C II-C on 1.4 is L2
  options:
    category: C
    aircraft_class: II-C
  params:
    inv_T_R: 0.7142857142857143
  expect:
    level: 2
- name: C II-C just over 1.4 is L3
  options:
    category: C
    aircraft_class: II-C
  params:
    inv_T_R: 0.7092198581560284
  expect:
    level: 3
- name: C II-L on 1.4 is L1
  options:
    category: C
    aircraft_class: II-L
  params:
    inv_T_R: 0.7142857142857143
  expect:
    level: 1
- name: C II-L just over 1.4 is L2
  options:
    category: C
    aircraft_class: II-L
  params:
    inv_T_R: 0.7092198581560284
  expect:
    level: 2
- name: C II-L on 3.0 is L2
  options:
    category: C
    aircraft_class: II-L
  params:
    inv_T_R: 0.3333333333333333
  expect:
    level: 2
- name: C II-L just over 3.0 is L3
  options:
    category: C
    aircraft_class: II-L
  params:
    inv_T_R: 0.33222591362126247
  expect:
    level: 3
- name: C II must say II-C or II-L
  options:
    category: C
    aircraft_class: II
  params:
    inv_T_R: 0.8333333333333334
  expect:
    evaluated: false
    reason_contains: II-C
- name: A II-C uses the Class II row
  options:
    category: A
    aircraft_class: II-C
  params:
    inv_T_R: 0.7142857142857143
  expect:
    level: 1
- name: divergent roll beyond
  options:
    category: A
  params:
    inv_T_R: -0.5
  expect:
    level: 4
- name: missing
  params: {}
  expect:
    evaluated: false
