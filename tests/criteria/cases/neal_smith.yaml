# Neal-Smith closure (pilot delay 0.3 s, w_BW 3.5 rad/s Cat A [unverified]); the compensation
# and resonance values are confirmed by the independent brute-force closure (brentq on K_p for
# each compensation angle) in test_neal_smith.py. Level regions [unverified]: L1 -20..40 deg,
# <= 3 dB; L2 -40..70 deg, <= 9 dB.
criterion: neal_smith
cases:
  - {name: resonance just over 3 dB is L2, options: {category: A},
     params: {inv_T_theta2: 1.5, zeta_sp: 0.7, omega_sp: 4.0, tau: 0.05},
     expect: {level: 2, passed: false, unverified: true}, rel: 1.0e-2,
     values: {compensation_deg: 35.1, resonance_db: 3.12, omega_bw: 3.5}}
  - {name: company L1 region to 4 dB makes it L1, options: {category: A},
     overrides: {neal_smith.level_1.region: [[-20.0, -10.0], [-20.0, 4.0], [40.0, 4.0], [40.0, -10.0]]},
     params: {inv_T_theta2: 1.5, zeta_sp: 0.7, omega_sp: 4.0, tau: 0.05}, expect: {level: 1, boundary_set: spec}}
  - {name: compensation just over 70 deg is L3, options: {category: A},
     params: {inv_T_theta2: 0.8, zeta_sp: 0.7, omega_sp: 2.0, tau: 0.1},
     expect: {level: 3}, rel: 1.0e-2, values: {compensation_deg: 70.3, resonance_db: 8.55}}
  - {name: from a frequency response, options: {category: A},
     response: {num: [1.0, 1.5], den: [1.0, 5.6, 16.0, 0.0], delay: 0.05, output: theta, omega: [0.01, 100.0, 1500]},
     expect: {level: 2}, rel: 1.0e-2, values: {compensation_deg: 35.1, resonance_db: 3.12}}
  - {name: Cat C needs a bandwidth frequency, options: {category: C},
     params: {inv_T_theta2: 1.5, zeta_sp: 0.7, omega_sp: 4.0, tau: 0.05}, expect: {evaluated: false, reason_contains: neal_smith_omega_bw}}
  - {name: Cat C with w_BW given, options: {category: C, neal_smith_omega_bw: 2.0},
     params: {inv_T_theta2: 1.5, zeta_sp: 0.7, omega_sp: 4.0, tau: 0.05}, expect: {evaluated: true}, values: {omega_bw: 2.0}}
  - {name: nothing to close the loop on, params: {zeta_sp: 0.7}, expect: {evaluated: false, passed: false}}
