# DB/q_ss = T_theta2 - 2 zeta_sp/omega_sp - tau; q_m/q_ss from python-control's step
# response (independent of the module's scipy path); satisfactory polygon (0,1),(0,3),(0.06,3),(0.3,1).
criterion: dropback
cases:
  - {name: DB 0.45 too large, params: {inv_T_theta2: 0.8, zeta_sp: 0.7, omega_sp: 2.0, tau: 0.1},
     expect: {passed: false, level: null}, values: {db_over_qss: 0.45, db_over_qss_simulated: 0.45, qm_over_qss: 1.61325}, rel: 1.0e-4}
  - {name: just outside the slanted edge, params: {inv_T_theta2: 1.25, zeta_sp: 0.7, omega_sp: 3.0, tau: 0.1},
     expect: {passed: false}, values: {db_over_qss: 0.233333, qm_over_qss: 1.57259}, rel: 1.0e-4}
  - {name: just inside the slanted edge, params: {inv_T_theta2: 1.25, zeta_sp: 0.7, omega_sp: 3.0, tau: 0.105},
     expect: {passed: true}, values: {db_over_qss: 0.228333}, rel: 1.0e-4}
  - {name: on the DB = 0 edge, params: {inv_T_theta2: 2.0, zeta_sp: 0.7, omega_sp: 3.5, tau: 0.1},
     expect: {passed: true}, values: {qm_over_qss: 1.32426}, rel: 1.0e-4}
  - {name: negative dropback, params: {inv_T_theta2: 3.0, zeta_sp: 0.5, omega_sp: 2.0, tau: 0.0},
     expect: {passed: false}, values: {db_over_qss: -0.166667, qm_over_qss: 1.21710}, rel: 1.0e-4}
  - {name: uncertain near the edge, params: {inv_T_theta2: [1.25, 0.02], zeta_sp: 0.7, omega_sp: 3.0, tau: 0.105},
     expect: {passed: true, level_uncertain: true}}
  - {name: missing tau, params: {inv_T_theta2: 1.25, zeta_sp: 0.7, omega_sp: 3.0},
     expect: {evaluated: false, reason_contains: tau}}
