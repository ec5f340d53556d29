# Spiral minimum time to double, T_2 = ln2 / (-inv_T_S): MIL-F-8785C 3.3.1.3 Table VIII (the
# same in MIL-STD-1797A Table XXV): A and C 12 s, B 20 s; Level 2 8 s; Level 3 4 s.
criterion: spiral
cases:
- name: stable spiral L1
  options:
    category: A
  params:
    inv_T_S: 0.02
  expect:
    level: 1
    passed: true
- name: A on 12 s
  options:
    category: A
  params:
    inv_T_S: -0.057762265046662105
  expect:
    level: 1
  values:
    time_to_double: 12.0
- name: A 11.9 s L2
  options:
    category: A
  params:
    inv_T_S: -0.05824766223192818
  expect:
    level: 2
    passed: false
- name: B 12 s L2
  options:
    category: B
  params:
    inv_T_S: -0.057762265046662105
  expect:
    level: 2
- name: B on 20 s
  options:
    category: B
  params:
    inv_T_S: -0.03465735902799726
  expect:
    level: 1
    source_contains: Table XXV
- name: B on 20 s (8785C)
  options:
    category: B
    standard: MIL-F-8785C
  params:
    inv_T_S: -0.03465735902799726
  expect:
    level: 1
    source_contains: Table VIII
- name: on 8 s L2
  options:
    category: C
  params:
    inv_T_S: -0.08664339756999316
  expect:
    level: 2
- name: 7.9 s L3
  options:
    category: C
  params:
    inv_T_S: -0.08774014943796775
  expect:
    level: 3
- name: on 4 s L3
  options:
    category: C
  params:
    inv_T_S: -0.17328679513998632
  expect:
    level: 3
- name: 3.9 s beyond
  options:
    category: C
  params:
    inv_T_S: -0.17773004629742187
  expect:
    level: 4
- name: missing
  params: {}
  expect:
    evaluated: false
