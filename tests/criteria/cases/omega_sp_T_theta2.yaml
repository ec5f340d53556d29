# omega_sp T_theta2 with zeta_sp and tau, Class III transport (criteria.md s4, [1src]).
criterion: omega_sp_T_theta2
cases:
  - {name: C L1, options: {category: C, aircraft_class: III},
     params: {zeta_sp: 0.7, omega_sp: 1.5, inv_T_theta2: 1.0, tau: 0.08}, expect: {level: 1}, values: {omega_sp_T_theta2: 1.5}}
  - {name: C on 1.4, options: {category: C, aircraft_class: III},
     params: {zeta_sp: 0.7, omega_sp: 1.4, inv_T_theta2: 1.0, tau: 0.08}, expect: {level: 1}}
  - {name: C just below 1.4, options: {category: C, aircraft_class: III},
     params: {zeta_sp: 0.7, omega_sp: 1.39, inv_T_theta2: 1.0, tau: 0.08}, expect: {level: 2, passed: false}}
  - {name: C below 0.7 L3, options: {category: C, aircraft_class: III},
     params: {zeta_sp: 0.7, omega_sp: 0.69, inv_T_theta2: 1.0, tau: 0.08}, expect: {level: 3}}
  - {name: C tau 0.21 L3, options: {category: C, aircraft_class: III},
     params: {zeta_sp: 0.7, omega_sp: 1.5, inv_T_theta2: 1.0, tau: 0.21}, expect: {level: 3}}
  - {name: C tau 0.26 beyond, options: {category: C, aircraft_class: III},
     params: {zeta_sp: 0.7, omega_sp: 1.5, inv_T_theta2: 1.0, tau: 0.26}, expect: {level: 4}}
  - {name: B on 1.0, options: {category: B, aircraft_class: III},
     params: {zeta_sp: 0.7, omega_sp: 2.0, inv_T_theta2: 2.0, tau: 0.1}, expect: {level: 1}}
  - {name: B 0.99 L2, options: {category: B, aircraft_class: III},
     params: {zeta_sp: 0.7, omega_sp: 1.98, inv_T_theta2: 2.0, tau: 0.1}, expect: {level: 2}}
  - {name: B zeta 0.29 L2, options: {category: B, aircraft_class: III},
     params: {zeta_sp: 0.29, omega_sp: 2.0, inv_T_theta2: 1.0, tau: 0.1}, expect: {level: 2}}
  - {name: A not covered, options: {category: A},
     params: {zeta_sp: 0.7, omega_sp: 2.0, inv_T_theta2: 1.0, tau: 0.1}, expect: {evaluated: false}}
  - {name: missing tau, options: {category: C}, params: {zeta_sp: 0.7, omega_sp: 2.0, inv_T_theta2: 1.0},
     expect: {evaluated: false, reason_contains: tau}}
