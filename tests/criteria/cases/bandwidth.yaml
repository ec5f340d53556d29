# Bandwidth. theta/F = e^(-tau s)/s: w_180 = pi/(2 tau), w_BW,phase = pi/(4 tau), w_BW,gain =
# w_180 / 10^(6/20), tau_p = tau/2. Level regions, Category A only: the NASA Dryden
# BandwidthCrit.m curves (Hoh and Hodgkinson, AGARD-CP-333), tagged unverified, so verdicts on
# them are advisory: L1 the source's loop (6.5, 0) ... (6.6, 0.035), (6.8, 0.04), (8.8, 0.06),
# (11.2, 0); L2 its line (1.0, 0) ... (2.6, 0.14), (3.4, 0.15), closed along tau_p = 0.15 s.
# region_point cases place (w_BW rad/s, tau_p s) in them directly.
criterion: bandwidth
cases:
- name: 'L1 left edge: on 6.5'
  options:
    category: A
  region_point: [6.5, 0.01]
  expect:
    level: 1
- name: 'L1 left edge: just right of 6.5'
  options:
    category: A
  region_point: [6.51, 0.01]
  expect:
    level: 1
- name: 'L1 left edge: just left of 6.5'
  options:
    category: A
  region_point: [6.49, 0.01]
  expect:
    level: 2
- name: 'L1 curve at 6.7: on 0.0375'
  options:
    category: A
  region_point: [6.7, 0.0375]
  expect:
    level: 1
- name: 'L1 curve at 6.7: just below'
  options:
    category: A
  region_point: [6.7, 0.037]
  expect:
    level: 1
- name: 'L1 curve at 6.7: just above'
  options:
    category: A
  region_point: [6.7, 0.038]
  expect:
    level: 2
- name: 'L1 top: on (8.8, 0.06)'
  options:
    category: A
  region_point: [8.8, 0.06]
  expect:
    level: 1
- name: 'L1 top: just below 0.06'
  options:
    category: A
  region_point: [8.8, 0.059]
  expect:
    level: 1
- name: 'L1 top: just above 0.06'
  options:
    category: A
  region_point: [8.8, 0.061]
  expect:
    level: 2
- name: 'L1 closing segment at 10: on 0.03'
  options:
    category: A
  region_point: [10.0, 0.03]
  expect:
    level: 1
- name: 'L1 closing segment at 10: just below'
  options:
    category: A
  region_point: [10.0, 0.029]
  expect:
    level: 1
- name: 'L1 closing segment at 10: just above'
  options:
    category: A
  region_point: [10.0, 0.031]
  expect:
    level: 2
- name: beyond 11.2 rad/s the source's L1 region ends
  options:
    category: A
  region_point: [11.3, 0.0]
  expect:
    level: 2
- name: the former 6.5 / 0.15 rectangle's corner is L2 now
  options:
    category: A
  region_point: [7.0, 0.14]
  expect:
    level: 2
- name: 'L2 left edge: on 1.0'
  options:
    category: A
  region_point: [1.0, 0.05]
  expect:
    level: 2
- name: 'L2 left edge: just right of 1.0'
  options:
    category: A
  region_point: [1.01, 0.05]
  expect:
    level: 2
- name: 'L2 left edge: just left of 1.0'
  options:
    category: A
  region_point: [0.99, 0.05]
  expect:
    level: 3
- name: 'L2 curve at 3.0: on 0.145'
  options:
    category: A
  region_point: [3.0, 0.145]
  expect:
    level: 2
- name: 'L2 curve at 3.0: just below'
  options:
    category: A
  region_point: [3.0, 0.144]
  expect:
    level: 2
- name: 'L2 curve at 3.0: just above'
  options:
    category: A
  region_point: [3.0, 0.146]
  expect:
    level: 3
- name: 'L2 top at 5: on 0.15'
  options:
    category: A
  region_point: [5.0, 0.15]
  expect:
    level: 2
- name: 'L2 top at 5: just below'
  options:
    category: A
  region_point: [5.0, 0.149]
  expect:
    level: 2
- name: 'L2 top at 5: just above'
  options:
    category: A
  region_point: [5.0, 0.151]
  expect:
    level: 3
- name: tau 0.1 Cat A is L1, advisory
  options:
    category: A
  response:
    num: [1.0]
    den: [1.0, 0.0]
    delay: 0.1
    output: theta
  expect:
    level: 1
    unverified: true
    advisory: true
    boundary_confidence: unverified
  rel: 0.0001
  values:
    omega_180: 15.707963267948966
    omega_bw_phase: 7.853981633974483
    omega_bw: 7.853981633974483
    tau_p: 0.05
    gain_limited: 0
- name: tau 0.2 is L2 (w_BW 3.93, tau_p 0.1), advisory, never fails the claim
  options:
    category: A
    required_level: 1
  response:
    num: [1.0]
    den: [1.0, 0.0]
    delay: 0.2
    output: theta
  expect:
    level: 2
    passed: false
    advisory: true
    reason_contains: ADVISORY
- name: 'the spec can opt in: enforce_unverified'
  options:
    category: A
    enforce_unverified: true
  response:
    num: [1.0]
    den: [1.0, 0.0]
    delay: 0.2
    output: theta
  expect:
    level: 2
    passed: false
    advisory: false
    boundary_confidence: unverified
- name: from pitch rate (q/F = e^-0.1s)
  options:
    category: A
  response:
    num: [1.0]
    den: [1.0]
    delay: 0.1
    output: q
  expect:
    level: 1
  rel: 0.0001
  values:
    omega_180: 15.707963267948966
    tau_p: 0.05
- name: company polygon overrides, not advisory
  options:
    category: A
  overrides:
    bandwidth.A.level_1.region: [[8.0, -1.0], [8.0, 0.1], [100.0, 0.1], [100.0, -1.0]]
  response:
    num: [1.0]
    den: [1.0, 0.0]
    delay: 0.1
    output: theta
  expect:
    level: 2
    boundary_set: spec
    advisory: true
- name: company polygons for Cat C
  options:
    category: C
  overrides:
    bandwidth.C.level_1.region: [[2.5, -1.0], [2.5, 0.15], [100.0, 0.15], [100.0, -1.0]]
    bandwidth.C.level_2.region: [[1.5, -1.0], [1.5, 0.2], [100.0, 0.2], [100.0, -1.0]]
  response:
    num: [1.0]
    den: [1.0, 0.0]
    delay: 0.1
    output: theta
  expect:
    level: 1
    boundary_set: spec
    advisory: false
    boundary_confidence: spec
- name: no -180 crossing
  response:
    num: [1.0]
    den: [1.0, 0.0]
    delay: 0.0
    output: theta
  expect:
    evaluated: false
    passed: false
    reason_contains: '-180'
- name: 2 w_180 beyond data
  response:
    num: [1.0]
    den: [1.0, 0.0]
    delay: 0.1
    output: theta
    omega: [0.1, 20.0, 200]
  expect:
    evaluated: false
    reason_contains: 2 w_180
- name: incoherent data dropped
  response:
    num: [1.0]
    den: [1.0, 0.0]
    delay: 0.1
    output: theta
    coherence: 0.5
  expect:
    evaluated: false
    reason_contains: coherence
- name: Cat B has no regions in any source
  options:
    category: B
  response:
    num: [1.0]
    den: [1.0, 0.0]
    delay: 0.1
    output: theta
  expect:
    evaluated: false
    reason_contains: Category B
- name: Cat C has no regions in any source
  options:
    category: C
  response:
    num: [1.0]
    den: [1.0, 0.0]
    delay: 0.1
    output: theta
  expect:
    evaluated: false
    reason_contains: Category C
- name: no response
  expect:
    evaluated: false
