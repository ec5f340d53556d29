# theta/F = e^(-tau s)/s: w_180 = pi/(2 tau), w_BW,phase = pi/(4 tau), w_BW,gain =
# w_180 / 10^(6/20), tau_p = tau/2. Level regions [unverified]: Cat A L1 w_BW >= 6.5, tau_p <= 0.15;
# L2 w_BW >= 4.0, tau_p <= 0.20; Cat C L1 2.5 / 0.15, L2 1.5 / 0.20.
criterion: bandwidth
cases:
  - {name: tau 0.1 Cat A L1, options: {category: A}, response: {num: [1.0], den: [1.0, 0.0], delay: 0.1, output: theta},
     expect: {level: 1, unverified: true}, rel: 1.0e-4,
     values: {omega_180: 15.707963267948966, omega_bw_phase: 7.853981633974483, omega_bw: 7.853981633974483, tau_p: 0.05, gain_limited: 0}}
  - {name: w_BW just above 6.5, options: {category: A}, response: {num: [1.0], den: [1.0, 0.0], delay: 0.1204, output: theta},
     expect: {level: 1}}
  - {name: w_BW just below 6.5, options: {category: A}, response: {num: [1.0], den: [1.0, 0.0], delay: 0.1212, output: theta},
     expect: {level: 2, passed: false}}
  - {name: tau 0.2 below L2 w_BW 4.0, options: {category: A}, response: {num: [1.0], den: [1.0, 0.0], delay: 0.2, output: theta},
     expect: {level: 3}}
  - {name: C tau_p just under 0.15, options: {category: C}, response: {num: [1.0], den: [1.0, 0.0], delay: 0.298, output: theta},
     expect: {level: 1}, values: {tau_p: 0.149}, rel: 1.0e-4}
  - {name: C tau_p just over 0.15, options: {category: C}, response: {num: [1.0], den: [1.0, 0.0], delay: 0.302, output: theta},
     expect: {level: 2}, values: {tau_p: 0.151}, rel: 1.0e-4}
  - {name: from pitch rate (q/F = e^-0.1s), options: {category: A}, response: {num: [1.0], den: [1.0], delay: 0.1, output: q},
     expect: {level: 1}, rel: 1.0e-4, values: {omega_180: 15.707963267948966, tau_p: 0.05}}
  - {name: company polygon overrides, options: {category: A},
     overrides: {bandwidth.A.level_1.region: [[8.0, -1.0], [8.0, 0.1], [100.0, 0.1], [100.0, -1.0]]},
     response: {num: [1.0], den: [1.0, 0.0], delay: 0.1, output: theta}, expect: {level: 2, boundary_set: spec}}
  - {name: no -180 crossing, response: {num: [1.0], den: [1.0, 0.0], delay: 0.0, output: theta},
     expect: {evaluated: false, passed: false, reason_contains: "-180"}}
  - {name: 2 w_180 beyond data, response: {num: [1.0], den: [1.0, 0.0], delay: 0.1, output: theta, omega: [0.1, 20.0, 200]},
     expect: {evaluated: false, reason_contains: "2 w_180"}}
  - {name: incoherent data dropped, response: {num: [1.0], den: [1.0, 0.0], delay: 0.1, output: theta, coherence: 0.5},
     expect: {evaluated: false, reason_contains: coherence}}
  - {name: Cat B has no regions, options: {category: B}, response: {num: [1.0], den: [1.0, 0.0], delay: 0.1, output: theta},
     expect: {evaluated: false, reason_contains: Category B}}
  - {name: no response, expect: {evaluated: false}}
