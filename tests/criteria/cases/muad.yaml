# Truth: the derived envelope table of criteria.md s3 (upper/lower gain dB, phase deg at
# 0.1, 0.3, 1, 3, 10 rad/s). A point 0.04 dB / 0.06 deg inside or outside a tabled value.
criterion: muad
cases:
  - {name: zero mismatch passes, mismatch: {omega: [0.1, 0.3, 1.0, 3.0, 10.0], dgain_db: 0.0, dphase_deg: 0.0},
     expect: {passed: true, level: null}, values: {n_outside: 0}}
  - {name: upper gain at 1 rad/s just inside (2.74), mismatch: {omega: [1.0], dgain_db: 2.70, dphase_deg: 0.0},
     expect: {passed: true}}
  - {name: upper gain at 1 rad/s just outside, mismatch: {omega: [1.0], dgain_db: 2.78, dphase_deg: 0.0},
     expect: {passed: false}, values: {n_outside: 1, worst_gain_excursion_omega: 1.0}}
  - {name: lower gain at 0.1 rad/s just inside (-6.62), mismatch: {omega: [0.1], dgain_db: -6.58, dphase_deg: 0.0},
     expect: {passed: true}}
  - {name: lower gain at 0.1 rad/s just outside, mismatch: {omega: [0.1], dgain_db: -6.66, dphase_deg: 0.0},
     expect: {passed: false}}
  - {name: upper phase at 3 rad/s just inside (16.66), mismatch: {omega: [3.0], dgain_db: 0.0, dphase_deg: 16.60},
     expect: {passed: true}}
  - {name: upper phase at 3 rad/s just outside, mismatch: {omega: [3.0], dgain_db: 0.0, dphase_deg: 16.72},
     expect: {passed: false}}
  - {name: lower phase at 10 rad/s just inside (-44.17), mismatch: {omega: [10.0], dgain_db: 0.0, dphase_deg: -44.11},
     expect: {passed: true}}
  - {name: lower phase at 10 rad/s just outside, mismatch: {omega: [10.0], dgain_db: 0.0, dphase_deg: -44.23},
     expect: {passed: false}}
  - {name: outside the band is ignored, mismatch: {omega: [1.0, 20.0], dgain_db: [0.0, 10.0], dphase_deg: 0.0},
     expect: {passed: true}, values: {n_points: 1}}
  - {name: no overlap with 0.1-10, mismatch: {omega: [20.0, 50.0], dgain_db: 0.0, dphase_deg: 0.0},
     expect: {evaluated: false, passed: false, reason_contains: overlap}}
  - {name: no mismatch given, expect: {evaluated: false, reason_contains: mismatch}}
