# Lateral-directional criteria of MIL-F-8785C (criteria.md s7, [2src]).
# Keys carry category and class only where the number depends on them.
set: mil-f-8785c
title: MIL-F-8785C lateral-directional (Dutch roll, roll mode, spiral)
boundaries:
  dutch_roll.A.I.level_1.zeta_d: {value: [0.19, null], units: "-", confidence: 2src,
    source: "MIL-F-8785C Dutch roll min zeta_d, Cat A Class I, Level 1 (criteria.md s7)"}
  dutch_roll.A.I.level_1.zeta_omega_d: {value: [0.35, null], units: "rad/s", confidence: 2src,
    source: "MIL-F-8785C Dutch roll min zeta_d omega_d, Cat A Class I, Level 1 (criteria.md s7)"}
  dutch_roll.A.I.level_1.omega_d: {value: [1.0, null], units: "rad/s", confidence: 2src,
    source: "MIL-F-8785C Dutch roll min omega_d, Cat A Class I, Level 1 (criteria.md s7)"}
  dutch_roll.A.IV.level_1.zeta_d: {value: [0.19, null], units: "-", confidence: 2src,
    source: "MIL-F-8785C Dutch roll min zeta_d, Cat A Class IV, Level 1 (criteria.md s7)"}
  dutch_roll.A.IV.level_1.zeta_omega_d: {value: [0.35, null], units: "rad/s", confidence: 2src,
    source: "MIL-F-8785C Dutch roll min zeta_d omega_d, Cat A Class IV, Level 1 (criteria.md s7)"}
  dutch_roll.A.IV.level_1.omega_d: {value: [1.0, null], units: "rad/s", confidence: 2src,
    source: "MIL-F-8785C Dutch roll min omega_d, Cat A Class IV, Level 1 (criteria.md s7)"}
  dutch_roll.A.II.level_1.zeta_d: {value: [0.19, null], units: "-", confidence: 2src,
    source: "MIL-F-8785C Dutch roll min zeta_d, Cat A Class II, Level 1 (criteria.md s7)"}
  dutch_roll.A.II.level_1.zeta_omega_d: {value: [0.35, null], units: "rad/s", confidence: 2src,
    source: "MIL-F-8785C Dutch roll min zeta_d omega_d, Cat A Class II, Level 1 (criteria.md s7)"}
  dutch_roll.A.II.level_1.omega_d: {value: [0.4, null], units: "rad/s", confidence: 2src,
    source: "MIL-F-8785C Dutch roll min omega_d, Cat A Class II, Level 1 (criteria.md s7)"}
  dutch_roll.A.III.level_1.zeta_d: {value: [0.19, null], units: "-", confidence: 2src,
    source: "MIL-F-8785C Dutch roll min zeta_d, Cat A Class III, Level 1 (criteria.md s7)"}
  dutch_roll.A.III.level_1.zeta_omega_d: {value: [0.35, null], units: "rad/s", confidence: 2src,
    source: "MIL-F-8785C Dutch roll min zeta_d omega_d, Cat A Class III, Level 1 (criteria.md s7)"}
  dutch_roll.A.III.level_1.omega_d: {value: [0.4, null], units: "rad/s", confidence: 2src,
    source: "MIL-F-8785C Dutch roll min omega_d, Cat A Class III, Level 1 (criteria.md s7)"}
  dutch_roll.C.I.level_1.zeta_d: {value: [0.08, null], units: "-", confidence: 2src,
    source: "MIL-F-8785C Dutch roll min zeta_d, Cat C Class I, Level 1 (criteria.md s7)"}
  dutch_roll.C.I.level_1.zeta_omega_d: {value: [0.15, null], units: "rad/s", confidence: 2src,
    source: "MIL-F-8785C Dutch roll min zeta_d omega_d, Cat C Class I, Level 1 (criteria.md s7)"}
  dutch_roll.C.I.level_1.omega_d: {value: [1.0, null], units: "rad/s", confidence: 2src,
    source: "MIL-F-8785C Dutch roll min omega_d, Cat C Class I, Level 1 (criteria.md s7)"}
  dutch_roll.C.IV.level_1.zeta_d: {value: [0.08, null], units: "-", confidence: 2src,
    source: "MIL-F-8785C Dutch roll min zeta_d, Cat C Class IV, Level 1 (criteria.md s7)"}
  dutch_roll.C.IV.level_1.zeta_omega_d: {value: [0.15, null], units: "rad/s", confidence: 2src,
    source: "MIL-F-8785C Dutch roll min zeta_d omega_d, Cat C Class IV, Level 1 (criteria.md s7)"}
  dutch_roll.C.IV.level_1.omega_d: {value: [1.0, null], units: "rad/s", confidence: 2src,
    source: "MIL-F-8785C Dutch roll min omega_d, Cat C Class IV, Level 1 (criteria.md s7)"}
  dutch_roll.C.II.level_1.zeta_d: {value: [0.08, null], units: "-", confidence: 2src,
    source: "MIL-F-8785C Dutch roll min zeta_d, Cat C Class II, Level 1 (criteria.md s7)"}
  dutch_roll.C.II.level_1.zeta_omega_d: {value: [0.1, null], units: "rad/s", confidence: 2src,
    source: "MIL-F-8785C Dutch roll min zeta_d omega_d, Cat C Class II, Level 1 (criteria.md s7)"}
  dutch_roll.C.II.level_1.omega_d: {value: [0.4, null], units: "rad/s", confidence: 2src,
    source: "MIL-F-8785C Dutch roll min omega_d, Cat C Class II, Level 1 (criteria.md s7)"}
  dutch_roll.C.III.level_1.zeta_d: {value: [0.08, null], units: "-", confidence: 2src,
    source: "MIL-F-8785C Dutch roll min zeta_d, Cat C Class III, Level 1 (criteria.md s7)"}
  dutch_roll.C.III.level_1.zeta_omega_d: {value: [0.1, null], units: "rad/s", confidence: 2src,
    source: "MIL-F-8785C Dutch roll min zeta_d omega_d, Cat C Class III, Level 1 (criteria.md s7)"}
  dutch_roll.C.III.level_1.omega_d: {value: [0.4, null], units: "rad/s", confidence: 2src,
    source: "MIL-F-8785C Dutch roll min omega_d, Cat C Class III, Level 1 (criteria.md s7)"}
  dutch_roll.B.level_1.zeta_d: {value: [0.08, null], units: "-", confidence: 2src,
    source: "MIL-F-8785C Dutch roll min zeta_d, Cat B, Level 1 (criteria.md s7)"}
  dutch_roll.B.level_1.zeta_omega_d: {value: [0.15, null], units: "rad/s", confidence: 2src,
    source: "MIL-F-8785C Dutch roll min zeta_d omega_d, Cat B, Level 1 (criteria.md s7)"}
  dutch_roll.B.level_1.omega_d: {value: [0.4, null], units: "rad/s", confidence: 2src,
    source: "MIL-F-8785C Dutch roll min omega_d, Cat B, Level 1 (criteria.md s7)"}
  dutch_roll.level_2.zeta_d: {value: [0.02, null], units: "-", confidence: 2src,
    source: "MIL-F-8785C Dutch roll min zeta_d, Level 2 (criteria.md s7)"}
  dutch_roll.level_2.zeta_omega_d: {value: [0.05, null], units: "rad/s", confidence: 2src,
    source: "MIL-F-8785C Dutch roll min zeta_d omega_d, Level 2 (criteria.md s7)"}
  dutch_roll.level_2.omega_d: {value: [0.4, null], units: "rad/s", confidence: 2src,
    source: "MIL-F-8785C Dutch roll min omega_d, Level 2 (criteria.md s7)"}
  dutch_roll.level_3.zeta_d: {value: [0.0, null], units: "-", confidence: 2src,
    source: "MIL-F-8785C Dutch roll min zeta_d, Level 3 (criteria.md s7)"}
  dutch_roll.level_3.omega_d: {value: [0.4, null], units: "rad/s", confidence: 2src,
    source: "MIL-F-8785C Dutch roll min omega_d, Level 3 (criteria.md s7)"}
  roll_mode.A.I.level_1.T_R: {value: [null, 1.0], units: "s", confidence: 2src,
    source: "MIL-F-8785C roll mode max T_R, Cat A Class I, Level 1 (criteria.md s7)"}
  roll_mode.A.IV.level_1.T_R: {value: [null, 1.0], units: "s", confidence: 2src,
    source: "MIL-F-8785C roll mode max T_R, Cat A Class IV, Level 1 (criteria.md s7)"}
  roll_mode.A.II.level_1.T_R: {value: [null, 1.4], units: "s", confidence: 2src,
    source: "MIL-F-8785C roll mode max T_R, Cat A Class II, Level 1 (criteria.md s7)"}
  roll_mode.A.III.level_1.T_R: {value: [null, 1.4], units: "s", confidence: 2src,
    source: "MIL-F-8785C roll mode max T_R, Cat A Class III, Level 1 (criteria.md s7)"}
  roll_mode.C.I.level_1.T_R: {value: [null, 1.0], units: "s", confidence: 2src,
    source: "MIL-F-8785C roll mode max T_R, Cat C Class I, Level 1 (criteria.md s7)"}
  roll_mode.C.IV.level_1.T_R: {value: [null, 1.0], units: "s", confidence: 2src,
    source: "MIL-F-8785C roll mode max T_R, Cat C Class IV, Level 1 (criteria.md s7)"}
  roll_mode.C.II.level_1.T_R: {value: [null, 1.4], units: "s", confidence: 2src,
    source: "MIL-F-8785C roll mode max T_R, Cat C Class II, Level 1 (criteria.md s7)"}
  roll_mode.C.III.level_1.T_R: {value: [null, 1.4], units: "s", confidence: 2src,
    source: "MIL-F-8785C roll mode max T_R, Cat C Class III, Level 1 (criteria.md s7)"}
  roll_mode.B.level_1.T_R: {value: [null, 1.4], units: "s", confidence: 2src,
    source: "MIL-F-8785C roll mode max T_R, Cat B, Level 1 (criteria.md s7)"}
  roll_mode.A.I.level_2.T_R: {value: [null, 1.4], units: "s", confidence: unverified,
    source: "MIL-F-8785C roll mode max T_R, Cat A Class I, Level 2 (criteria.md s7)",
    note: "the reference gives Level 2 as '1.4 or 3.0' [2src]; which classes get 1.4 (here Cat A/C Class I, IV) is recollection of the MIL-F-8785C table"}
  roll_mode.A.IV.level_2.T_R: {value: [null, 1.4], units: "s", confidence: unverified,
    source: "MIL-F-8785C roll mode max T_R, Cat A Class IV, Level 2 (criteria.md s7)",
    note: "the reference gives Level 2 as '1.4 or 3.0' [2src]; which classes get 1.4 (here Cat A/C Class I, IV) is recollection of the MIL-F-8785C table"}
  roll_mode.C.I.level_2.T_R: {value: [null, 1.4], units: "s", confidence: unverified,
    source: "MIL-F-8785C roll mode max T_R, Cat C Class I, Level 2 (criteria.md s7)",
    note: "the reference gives Level 2 as '1.4 or 3.0' [2src]; which classes get 1.4 (here Cat A/C Class I, IV) is recollection of the MIL-F-8785C table"}
  roll_mode.C.IV.level_2.T_R: {value: [null, 1.4], units: "s", confidence: unverified,
    source: "MIL-F-8785C roll mode max T_R, Cat C Class IV, Level 2 (criteria.md s7)",
    note: "the reference gives Level 2 as '1.4 or 3.0' [2src]; which classes get 1.4 (here Cat A/C Class I, IV) is recollection of the MIL-F-8785C table"}
  roll_mode.level_2.T_R: {value: [null, 3.0], units: "s", confidence: unverified,
    source: "MIL-F-8785C roll mode max T_R, Level 2 (criteria.md s7)",
    note: "the reference gives Level 2 as '1.4 or 3.0' [2src]; which classes get 1.4 (here Cat A/C Class I, IV) is recollection of the MIL-F-8785C table"}
  roll_mode.level_3.T_R: {value: [null, 10.0], units: "s", confidence: 2src,
    source: "MIL-F-8785C roll mode max T_R, Level 3 (criteria.md s7)"}
  spiral.A.level_1.time_to_double: {value: [12, null], units: "s", confidence: 2src,
    source: "MIL-F-8785C spiral min time to double, Cat A, Level 1 (criteria.md s7)"}
  spiral.B.level_1.time_to_double: {value: [20, null], units: "s", confidence: 2src,
    source: "MIL-F-8785C spiral min time to double, Cat B, Level 1 (criteria.md s7)"}
  spiral.C.level_1.time_to_double: {value: [12, null], units: "s", confidence: 2src,
    source: "MIL-F-8785C spiral min time to double, Cat C, Level 1 (criteria.md s7)"}
  spiral.level_2.time_to_double: {value: [8, null], units: "s", confidence: 2src,
    source: "MIL-F-8785C spiral min time to double, Level 2 (criteria.md s7)"}
  spiral.level_3.time_to_double: {value: [4, null], units: "s", confidence: 2src,
    source: "MIL-F-8785C spiral min time to double, Level 3 (criteria.md s7)"}
