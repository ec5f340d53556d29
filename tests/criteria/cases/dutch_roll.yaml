# MIL-F-8785C Dutch roll minima zeta_d / zeta_d omega_d / omega_d (criteria.md s7).
criterion: dutch_roll
cases:
  - {name: A I L1, options: {category: A, aircraft_class: I}, params: {zeta_d: 0.2, omega_d: 2.0}, expect: {level: 1},
     values: {zeta_omega_d: 0.4}}
  - {name: A I on zeta 0.19, options: {category: A, aircraft_class: I}, params: {zeta_d: 0.19, omega_d: 2.0}, expect: {level: 1}}
  - {name: A I just below zeta 0.19, options: {category: A, aircraft_class: I}, params: {zeta_d: 0.189, omega_d: 2.0},
     expect: {level: 2, passed: false}}
  - {name: A I on zeta omega 0.35, options: {category: A, aircraft_class: I}, params: {zeta_d: 0.25, omega_d: 1.4}, expect: {level: 1}}
  - {name: A I just below zeta omega 0.35, options: {category: A, aircraft_class: I}, params: {zeta_d: 0.25, omega_d: 1.39},
     expect: {level: 2}}
  - {name: A II omega 0.5 L1, options: {category: A, aircraft_class: II}, params: {zeta_d: 0.8, omega_d: 0.5}, expect: {level: 1}}
  - {name: A I omega 0.5 L2, options: {category: A, aircraft_class: I}, params: {zeta_d: 0.8, omega_d: 0.5}, expect: {level: 2}}
  - {name: B L1 on minima, options: {category: B}, params: {zeta_d: 0.08, omega_d: 1.875}, expect: {level: 1}}
  - {name: C III on minima, options: {category: C, aircraft_class: III}, params: {zeta_d: 0.08, omega_d: 1.25}, expect: {level: 1}}
  - {name: C I same point L2, options: {category: C, aircraft_class: I}, params: {zeta_d: 0.08, omega_d: 1.25}, expect: {level: 2}}
  - {name: L3 low damping, options: {category: A}, params: {zeta_d: 0.01, omega_d: 1.0}, expect: {level: 3}}
  - {name: negative damping beyond, options: {category: A}, params: {zeta_d: -0.01, omega_d: 1.0}, expect: {level: 4}}
  - {name: omega 0.39 beyond, options: {category: B}, params: {zeta_d: 0.5, omega_d: 0.39}, expect: {level: 4}}
  - {name: missing omega_d, params: {zeta_d: 0.2}, expect: {evaluated: false, reason_contains: omega_d}}
