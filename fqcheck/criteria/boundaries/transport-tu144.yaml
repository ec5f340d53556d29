# omega_sp T_theta2 criterion for Class III transports, Cat B and C, with the damping and
# equivalent-delay limits it comes with (criteria.md s4: NASA CR on Tu-144 flight test).
set: transport-tu144
title: omega_sp T_theta2 criterion, Class III transport (NASA CR, Tu-144 flight test)
source: "NASA CR on Tu-144 flight test (criteria.md s4)"
boundaries:
  omega_sp_T_theta2.B.level_1.zeta_sp: {value: [0.30, 2.0], units: "-", confidence: 1src}
  omega_sp_T_theta2.B.level_1.tau: {value: [null, 0.10], units: s, confidence: 1src}
  omega_sp_T_theta2.B.level_1.omega_sp_T_theta2: {value: [1.0, null], units: "-", confidence: 1src,
    note: "other sources use 1.85, 1.5, 1.25 [unverified]"}
  omega_sp_T_theta2.B.level_2.zeta_sp: {value: [0.20, 2.0], units: "-", confidence: 1src}
  omega_sp_T_theta2.B.level_2.tau: {value: [null, 0.20], units: s, confidence: 1src}
  omega_sp_T_theta2.B.level_2.omega_sp_T_theta2: {value: [0.6, null], units: "-", confidence: 1src,
    note: "other sources use 1.85, 1.5, 1.25 [unverified]"}
  omega_sp_T_theta2.B.level_3.tau: {value: [null, 0.25], units: s, confidence: 1src}
  omega_sp_T_theta2.C.level_1.zeta_sp: {value: [0.35, 1.30], units: "-", confidence: 1src}
  omega_sp_T_theta2.C.level_1.tau: {value: [null, 0.10], units: s, confidence: 1src}
  omega_sp_T_theta2.C.level_1.omega_sp_T_theta2: {value: [1.4, null], units: "-", confidence: 1src,
    note: "other sources use 1.85, 1.5, 1.25 [unverified]"}
  omega_sp_T_theta2.C.level_2.zeta_sp: {value: [0.25, 2.0], units: "-", confidence: 1src}
  omega_sp_T_theta2.C.level_2.tau: {value: [null, 0.20], units: s, confidence: 1src}
  omega_sp_T_theta2.C.level_2.omega_sp_T_theta2: {value: [0.7, null], units: "-", confidence: 1src,
    note: "other sources use 1.85, 1.5, 1.25 [unverified]"}
  omega_sp_T_theta2.C.level_3.tau: {value: [null, 0.25], units: s, confidence: 1src}
