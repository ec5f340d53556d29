# CAP = omega_sp^2 / (n/alpha); truth: the CAP/zeta_sp table of criteria.md s4.
# n_alpha given directly (g/rad) so CAP is exact; one case goes through V/g * 1/T_theta2.
criterion: cap
cases:
  - {name: A L1 centre, options: {category: A}, params: {zeta_sp: 0.7, omega_sp: 2.0}, n_alpha: 10.0,
     expect: {level: 1, passed: true}, values: {cap: 0.4}}
  - {name: A CAP on L1 low 0.28, options: {category: A}, params: {zeta_sp: 0.7, omega_sp: 1.6733200530681511},
     n_alpha: 10.0, expect: {level: 1, passed: true}, values: {cap: 0.28}}
  - {name: A CAP just below 0.28, options: {category: A}, params: {zeta_sp: 0.7, omega_sp: 1.6703293088490065},
     n_alpha: 10.0, expect: {level: 2, passed: false}, values: {cap: 0.279}}
  - {name: A CAP on L1 high 3.6, options: {category: A}, params: {zeta_sp: 0.7, omega_sp: 6.0}, n_alpha: 10.0,
     expect: {level: 1, passed: true}}
  - {name: A CAP just above 3.6, options: {category: A}, params: {zeta_sp: 0.7, omega_sp: 6.008327554319921},
     n_alpha: 10.0, expect: {level: 2}}
  - {name: A zeta on 0.35, options: {category: A}, params: {zeta_sp: 0.35, omega_sp: 2.0}, n_alpha: 10.0,
     expect: {level: 1, margin: 0.0}}
  - {name: A zeta just below 0.35, options: {category: A}, params: {zeta_sp: 0.349, omega_sp: 2.0}, n_alpha: 10.0,
     expect: {level: 2, passed: false}}
  - {name: A zeta just above 1.30, options: {category: A}, params: {zeta_sp: 1.301, omega_sp: 2.0}, n_alpha: 10.0,
     expect: {level: 2}}
  - {name: A CAP just below L2 0.16 -> L3, options: {category: A}, params: {zeta_sp: 0.7, omega_sp: 1.2609520212918492},
     n_alpha: 10.0, expect: {level: 3}, values: {cap: 0.159}}
  - {name: A CAP 0.16 is L2, options: {category: A}, params: {zeta_sp: 0.7, omega_sp: 1.2649110640673518},
     n_alpha: 10.0, expect: {level: 2}}
  - {name: A zeta 0.15 is L3, options: {category: A}, params: {zeta_sp: 0.15, omega_sp: 2.0}, n_alpha: 10.0,
     expect: {level: 3}}
  - {name: A zeta 0.149 beyond L3, options: {category: A}, params: {zeta_sp: 0.149, omega_sp: 2.0}, n_alpha: 10.0,
     expect: {level: 4, passed: false}}
  - {name: A L2 passes when Level 2 required, options: {category: A, required_level: 2},
     params: {zeta_sp: 0.3, omega_sp: 2.0}, n_alpha: 10.0, expect: {level: 2, passed: true}}
  - {name: B CAP on 0.085, options: {category: B}, params: {zeta_sp: 1.0, omega_sp: 0.9219544457292887}, n_alpha: 10.0,
     expect: {level: 1}}
  - {name: B CAP just below 0.085, options: {category: B}, params: {zeta_sp: 1.0, omega_sp: 0.916515138991168}, n_alpha: 10.0,
     expect: {level: 2}, values: {cap: 0.084}}
  - {name: B zeta 2.0 is L1, options: {category: B}, params: {zeta_sp: 2.0, omega_sp: 2.0}, n_alpha: 10.0,
     expect: {level: 1}}
  - {name: B zeta 2.01 is L3, options: {category: B}, params: {zeta_sp: 2.01, omega_sp: 2.0}, n_alpha: 10.0,
     expect: {level: 3}}
  - {name: B CAP 0.038 is L2, options: {category: B}, params: {zeta_sp: 1.0, omega_sp: 0.6164414002968976}, n_alpha: 10.0,
     expect: {level: 2}}
  - {name: B zeta 0.12 beyond L3 with default 0.15 (unverified), options: {category: B},
     params: {zeta_sp: 0.12, omega_sp: 2.0}, n_alpha: 10.0, expect: {level: 4, unverified: true}}
  - {name: B zeta 0.12 is L3 with the alternative 0.10, options: {category: B},
     boundary_sets: [mil-std-1797a, mil-std-1797a-alternative],
     params: {zeta_sp: 0.12, omega_sp: 2.0}, n_alpha: 10.0, expect: {level: 3}}
  - {name: C CAP 0.16 is L1, options: {category: C}, params: {zeta_sp: 0.7, omega_sp: 1.2649110640673518}, n_alpha: 10.0,
     expect: {level: 1}}
  - {name: C CAP 0.159 is L2, options: {category: C}, params: {zeta_sp: 0.7, omega_sp: 1.2609520212918492}, n_alpha: 10.0,
     expect: {level: 2}}
  - {name: C CAP 0.05 is L2, options: {category: C}, params: {zeta_sp: 0.7, omega_sp: 0.7071067811865476}, n_alpha: 10.0,
     expect: {level: 2}}
  - {name: C CAP 0.049 is L3, options: {category: C}, params: {zeta_sp: 0.7, omega_sp: 0.7}, n_alpha: 10.0,
     expect: {level: 3}}
  - {name: C CAP 0.05 is L3 with the alternative 0.096, options: {category: C},
     boundary_sets: [mil-std-1797a, mil-std-1797a-alternative],
     params: {zeta_sp: 0.7, omega_sp: 0.7071067811865476}, n_alpha: 10.0, expect: {level: 3}}
  - {name: n/alpha from V and 1/T_theta2, options: {category: A},
     params: {zeta_sp: 0.7, omega_sp: 2.0, inv_T_theta2: 0.8}, V_tas_mps: 100.0,
     expect: {level: 1}, values: {n_alpha: 8.157729703823426, cap: 0.4903325}}
  - {name: company criteria override, options: {category: A}, overrides: {cap.A.level_1.cap: [0.5, 3.6]},
     params: {zeta_sp: 0.7, omega_sp: 2.0}, n_alpha: 10.0, expect: {level: 2, boundary_set: spec}}
  - {name: zeta near boundary is level-uncertain, options: {category: A},
     params: {zeta_sp: [0.36, 0.02], omega_sp: [2.0, 0.05]}, n_alpha: 10.0,
     expect: {level: 1, level_uncertain: true}}
  - {name: zeta far from boundary is level-certain, options: {category: A},
     params: {zeta_sp: [0.7, 0.02], omega_sp: [2.0, 0.05]}, n_alpha: 10.0,
     expect: {level: 1, level_uncertain: false}}
  - {name: no V_tas and no n_alpha, params: {zeta_sp: 0.7, omega_sp: 2.0, inv_T_theta2: 0.8},
     expect: {evaluated: false, passed: false, reason_contains: V_tas}}
  - {name: missing omega_sp, params: {zeta_sp: 0.7}, n_alpha: 10.0,
     expect: {evaluated: false, reason_contains: omega_sp}}
