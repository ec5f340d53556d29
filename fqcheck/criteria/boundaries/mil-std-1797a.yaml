# MIL-STD-1797A, Flying Qualities of Piloted Aircraft (30 January 1990; reinstated by Notice
# 3, 2004), as read by the secondary sources named in `confirmed_by` (ids of _sources.yaml).
# The document's distribution is restricted; no copy was read here. Short-term pitch
# response: App. A 4.2.1.2 (CAP and zeta_sp, omega_sp floors, omega_sp T_theta2, equivalent
# time delay). Lateral-directional: 4.5.1.1 (Table XXIV), 4.5.1.2 (Table XXV), 4.6.1.1
# (Table XL), the same numbers as MIL-F-8785C. Numbers only MIL-F-8785C gives (the Category
# C short-period floors, the Level 3 CAP floors of Categories B and C, the Dutch roll CO/GA
# row and |phi/beta| footnote) stay in force from that set and cite it.
# level_n = the region where the Level is n or better; a number's alternatives are the
# other readings where sources disagree. Each number has cases at, just inside and just
# outside it in tests/criteria/cases.
set: mil-std-1797a
title: 'MIL-STD-1797A (1990): short-term pitch, Dutch roll, roll mode, spiral'
document: MIL-STD-1797A
edition: 30 Jan 1990 with Notice 3, 2004
boundaries:
  cap.A.level_1.cap:
    value: [0.28, 3.6]
    units: 1/(g s^2)
    ref: App. A 4.2.1.2 (A), short-term pitch response, CAP
    confirmed_by: [Regan, TUD]
    confidence: 2src
  cap.A.level_2.cap:
    value: [0.16, 10.0]
    units: 1/(g s^2)
    ref: App. A 4.2.1.2 (A), short-term pitch response, CAP
    confirmed_by: [Regan, TUD]
    confidence: 2src
  cap.B.level_1.cap:
    value: [0.085, 3.6]
    units: 1/(g s^2)
    ref: App. A 4.2.1.2 (A), short-term pitch response, CAP
    confirmed_by: [Regan, TUD]
    confidence: 2src
  cap.B.level_2.cap:
    value: [0.038, 10.0]
    units: 1/(g s^2)
    ref: App. A 4.2.1.2 (A), short-term pitch response, CAP
    confirmed_by: [Regan, TUD]
    confidence: 2src
  cap.C.level_1.cap:
    value: [0.16, 3.6]
    units: 1/(g s^2)
    ref: App. A 4.2.1.2 (A), short-term pitch response, CAP
    confirmed_by: [Regan, TUD]
    confidence: 2src
  cap.C.level_2.cap:
    value: [0.05, 10.0]
    units: 1/(g s^2)
    ref: App. A 4.2.1.2 (A), short-term pitch response, CAP
    confirmed_by: [Regan, TUD]
    confidence: 2src
    alternatives: [{name: mil-f-8785c-reading, value: [0.036, 10.0], document: MIL-F-8785C, edition: 5
          November 1980, ref: '3.2.2.1.1, Figure 3 (Category C)', confirmed_by: [8785C-T], confidence: 1src,
        note: the one reading taken off the MIL-F-8785C figure itself}]
  cap.A.level_3.cap:
    value: [0.16, null]
    units: 1/(g s^2)
    ref: App. A 4.2.1.2 (A), short-term pitch response, omega_sp vs n/alpha (Category A)
    confirmed_by: [Regan]
    confidence: 1src
    note: the Level 3 line of the Dryden ShortPeriodCrit.m is the CAP 0.16 line; MIL-F-8785C Figure 1
      draws the same
  cap.A.level_1.zeta_sp:
    value: [0.35, 1.3]
    units: '-'
    ref: App. A 4.2.1.2 (A), short-term pitch response, zeta_sp
    confirmed_by: [Regan, SIDPAC]
    confidence: 2src
  cap.A.level_2.zeta_sp:
    value: [0.25, 2.0]
    units: '-'
    ref: App. A 4.2.1.2 (A), short-term pitch response, zeta_sp
    confirmed_by: [Regan, SIDPAC]
    confidence: 2src
  cap.A.level_3.zeta_sp:
    value: [0.15, null]
    units: '-'
    ref: App. A 4.2.1.2 (A), short-term pitch response, zeta_sp
    confirmed_by: [Regan, SIDPAC]
    confidence: 2src
  cap.B.level_1.zeta_sp:
    value: [0.3, 2.0]
    units: '-'
    ref: App. A 4.2.1.2 (A), short-term pitch response, zeta_sp
    confirmed_by: [Regan]
    confidence: 1src
  cap.B.level_2.zeta_sp:
    value: [0.2, 2.0]
    units: '-'
    ref: App. A 4.2.1.2 (A), short-term pitch response, zeta_sp
    confirmed_by: [Regan]
    confidence: 1src
  cap.B.level_3.zeta_sp:
    value: [0.1, null]
    units: '-'
    ref: App. A 4.2.1.2 (A), short-term pitch response, zeta_sp
    confirmed_by: [Regan]
    confidence: 1src
    note: the Dryden CapCrit.m gives 0.10 for Category B (0.15 for A and C); MIL-F-8785C Table IV gives
      0.15
    alternatives: [{name: mil-f-8785c-reading, value: [0.15, null], document: MIL-F-8785C, edition: 5
          November 1980, ref: '3.2.2.1.2, Table IV', confirmed_by: [8785C-T, 8785C-V], confidence: 2src}]
  cap.C.level_1.zeta_sp:
    value: [0.35, 1.3]
    units: '-'
    ref: App. A 4.2.1.2 (A), short-term pitch response, zeta_sp
    confirmed_by: [Regan, SIDPAC]
    confidence: 2src
  cap.C.level_2.zeta_sp:
    value: [0.25, 2.0]
    units: '-'
    ref: App. A 4.2.1.2 (A), short-term pitch response, zeta_sp
    confirmed_by: [Regan, SIDPAC]
    confidence: 2src
  cap.C.level_3.zeta_sp:
    value: [0.15, null]
    units: '-'
    ref: App. A 4.2.1.2 (A), short-term pitch response, zeta_sp
    confirmed_by: [Regan]
    confidence: 1src
  omega_sp.A.level_1.omega_sp:
    value: [1.0, null]
    units: rad/s
    ref: App. A 4.2.1.2 (A), short-term pitch response, omega_sp vs n/alpha (Category A)
    confirmed_by: [Regan, SIDPAC]
    confidence: 2src
  omega_sp.A.level_2.omega_sp:
    value: [0.6, null]
    units: rad/s
    ref: App. A 4.2.1.2 (A), short-term pitch response, omega_sp vs n/alpha (Category A)
    confirmed_by: [Regan, SIDPAC]
    confidence: 2src
  omega_sp.A.level_3.omega_sp:
    value: [0.0, null]
    units: rad/s
    ref: App. A 4.2.1.2 (A), short-term pitch response, omega_sp vs n/alpha (Category A)
    confirmed_by: [Regan, SIDPAC]
    confidence: 2src
    note: no Level 3 frequency floor (SIDPAC wn_lim 0; the Dryden Level 3 line has none)
    alternatives: [{name: mil-f-8785c-reading, value: [0.6, null], document: MIL-F-8785C, edition: 5 November
          1980, ref: '3.2.2.1.1, Figure 1 (Category A)', confirmed_by: [8785C-T], confidence: 1src, note: 'the
          Figure 1 floor is shared by Levels 2 and 3: below 0.6 rad/s is worse than Level 3'}]
  omega_sp_T_theta2.A.level_1.zeta_sp:
    value: [0.35, 1.3]
    units: '-'
    ref: App. A 4.2.1.2 (A), omega_sp T_theta2 vs zeta_sp
    confirmed_by: [Regan]
    confidence: 1src
  omega_sp_T_theta2.A.level_1.omega_sp_T_theta2:
    value: [1.5, null]
    units: '-'
    ref: App. A 4.2.1.2 (A), omega_sp T_theta2 vs zeta_sp
    confirmed_by: [Regan]
    confidence: 1src
    alternatives: [{name: sidpac-reading, value: [1.85, null], document: MIL-STD-1797A, edition: '30 Jan
          1990 with Notice 3, 2004', ref: 'App. A 4.2.1.2 (A), omega_sp T_theta2 vs zeta_sp', confirmed_by: [
          SIDPAC], confidence: 1src, note: 'SIDPAC milstd.m gives one set without category (zeta_sp as
          Categories A and C): omega_sp T_theta2 >= 1.85 (Level 1), >= 1.0 (Level 2)'}]
  omega_sp_T_theta2.A.level_2.zeta_sp:
    value: [0.25, 2.0]
    units: '-'
    ref: App. A 4.2.1.2 (A), omega_sp T_theta2 vs zeta_sp
    confirmed_by: [Regan]
    confidence: 1src
  omega_sp_T_theta2.A.level_2.omega_sp_T_theta2:
    value: [1.0, null]
    units: '-'
    ref: App. A 4.2.1.2 (A), omega_sp T_theta2 vs zeta_sp
    confirmed_by: [Regan, SIDPAC]
    confidence: 2src
  omega_sp_T_theta2.A.level_3.zeta_sp:
    value: [0.1, 5.0]
    units: '-'
    ref: App. A 4.2.1.2 (A), omega_sp T_theta2 vs zeta_sp
    confirmed_by: [Regan]
    confidence: 1src
    alternatives: [{name: sidpac-reading, value: [0.15, 10.0], document: MIL-STD-1797A, edition: '30 Jan
          1990 with Notice 3, 2004', ref: 'App. A 4.2.1.2 (A), omega_sp T_theta2 vs zeta_sp', confirmed_by: [
          SIDPAC], confidence: 1src, note: 'SIDPAC milstd.m: zeta_sp 0.15-10 for Level 3, no category'}]
  omega_sp_T_theta2.A.level_3.omega_sp_T_theta2:
    value: [0.1, null]
    units: '-'
    ref: App. A 4.2.1.2 (A), omega_sp T_theta2 vs zeta_sp
    confirmed_by: [Regan]
    confidence: 1src
  omega_sp_T_theta2.B.level_1.zeta_sp:
    value: [0.3, 2.0]
    units: '-'
    ref: App. A 4.2.1.2 (A), omega_sp T_theta2 vs zeta_sp
    confirmed_by: [Regan]
    confidence: 1src
  omega_sp_T_theta2.B.level_1.omega_sp_T_theta2:
    value: [1.0, null]
    units: '-'
    ref: App. A 4.2.1.2 (A), omega_sp T_theta2 vs zeta_sp
    confirmed_by: [Regan]
    confidence: 1src
  omega_sp_T_theta2.B.level_2.zeta_sp:
    value: [0.2, 2.0]
    units: '-'
    ref: App. A 4.2.1.2 (A), omega_sp T_theta2 vs zeta_sp
    confirmed_by: [Regan]
    confidence: 1src
  omega_sp_T_theta2.B.level_2.omega_sp_T_theta2:
    value: [0.6, null]
    units: '-'
    ref: App. A 4.2.1.2 (A), omega_sp T_theta2 vs zeta_sp
    confirmed_by: [Regan]
    confidence: 1src
  omega_sp_T_theta2.B.level_3.zeta_sp:
    value: [0.1, 5.0]
    units: '-'
    ref: App. A 4.2.1.2 (A), omega_sp T_theta2 vs zeta_sp
    confirmed_by: [Regan]
    confidence: 1src
  omega_sp_T_theta2.B.level_3.omega_sp_T_theta2:
    value: [0.1, null]
    units: '-'
    ref: App. A 4.2.1.2 (A), omega_sp T_theta2 vs zeta_sp
    confirmed_by: [Regan]
    confidence: 1src
  omega_sp_T_theta2.C.level_1.zeta_sp:
    value: [0.35, 1.3]
    units: '-'
    ref: App. A 4.2.1.2 (A), omega_sp T_theta2 vs zeta_sp
    confirmed_by: [Regan]
    confidence: 1src
  omega_sp_T_theta2.C.level_1.omega_sp_T_theta2:
    value: [1.25, null]
    units: '-'
    ref: App. A 4.2.1.2 (A), omega_sp T_theta2 vs zeta_sp
    confirmed_by: [Regan]
    confidence: 1src
    note: corrected from 1.4, a number of the former reference that no source gives; TM-2000-209020 applies
      the criterion to the Tu-144LL (its values were not read)
    alternatives: [{name: sidpac-reading, value: [1.85, null], document: MIL-STD-1797A, edition: '30 Jan
          1990 with Notice 3, 2004', ref: 'App. A 4.2.1.2 (A), omega_sp T_theta2 vs zeta_sp', confirmed_by: [
          SIDPAC], confidence: 1src, note: 'SIDPAC milstd.m gives one set without category (zeta_sp as
          Categories A and C): omega_sp T_theta2 >= 1.85 (Level 1), >= 1.0 (Level 2)'}]
  omega_sp_T_theta2.C.level_3.zeta_sp:
    value: [0.1, 5.0]
    units: '-'
    ref: App. A 4.2.1.2 (A), omega_sp T_theta2 vs zeta_sp
    confirmed_by: [Regan]
    confidence: 1src
    alternatives: [{name: sidpac-reading, value: [0.15, 10.0], document: MIL-STD-1797A, edition: '30 Jan
          1990 with Notice 3, 2004', ref: 'App. A 4.2.1.2 (A), omega_sp T_theta2 vs zeta_sp', confirmed_by: [
          SIDPAC], confidence: 1src, note: 'SIDPAC milstd.m: zeta_sp 0.15-10 for Level 3, no category'}]
  omega_sp_T_theta2.C.level_3.omega_sp_T_theta2:
    value: [0.1, null]
    units: '-'
    ref: App. A 4.2.1.2 (A), omega_sp T_theta2 vs zeta_sp
    confirmed_by: [Regan]
    confidence: 1src
  omega_sp_T_theta2.C.level_2.region:
    value: [[2.0, 100.0], [2.0, 0.7], [0.4, 0.7], [0.25, 1.1], [0.25, 100.0]]
    units: zeta_sp -, omega_sp T_theta2 -
    ref: App. A 4.2.1.2 (A), omega_sp T_theta2 vs zeta_sp
    confirmed_by: [Regan]
    confidence: 1src
    note: 'Level 2 region in (zeta_sp, omega_sp T_theta2): omega_sp T_theta2 >= 0.7 for zeta_sp >= 0.4,
      rising linearly to 1.1 at zeta_sp 0.25; the source closes it at 10 (the plot top), fqcheck at 100'
    alternatives: [{name: sidpac-reading, value: [[2.0, 100.0], [2.0, 1.0], [0.25, 1.0], [0.25, 100.0]],
        document: MIL-STD-1797A, edition: '30 Jan 1990 with Notice 3, 2004', ref: 'App. A 4.2.1.2 (A),
          omega_sp T_theta2 vs zeta_sp', confirmed_by: [SIDPAC], confidence: 1src, note: 'SIDPAC milstd.m
          Level 2 box: zeta_sp 0.25-2.0, omega_sp T_theta2 >= 1.0 (no category)'}]
  omega_sp_T_theta2.A.level_1.tau:
    value: [null, 0.1]
    units: s
    ref: App. A 4.2.1.2 (A), short-term pitch response, equivalent time delay
    confirmed_by: [SIDPAC]
    confidence: 1src
    note: SIDPAC milstd.m judges zeta_sp, omega_sp, omega_sp T_theta2 and tau together
  omega_sp_T_theta2.B.level_1.tau:
    value: [null, 0.1]
    units: s
    ref: App. A 4.2.1.2 (A), short-term pitch response, equivalent time delay
    confirmed_by: [SIDPAC]
    confidence: 1src
    note: SIDPAC milstd.m judges zeta_sp, omega_sp, omega_sp T_theta2 and tau together
  omega_sp_T_theta2.C.level_1.tau:
    value: [null, 0.1]
    units: s
    ref: App. A 4.2.1.2 (A), short-term pitch response, equivalent time delay
    confirmed_by: [SIDPAC]
    confidence: 1src
    note: SIDPAC milstd.m judges zeta_sp, omega_sp, omega_sp T_theta2 and tau together
  equivalent_time_delay.level_1.tau:
    value: [null, 0.1]
    units: s
    ref: App. A 4.2.1.2 (A), short-term pitch response, equivalent time delay
    confirmed_by: [SIDPAC]
    confidence: 1src
    note: pitch LOES delay (SIDPAC tau_lim); the same numbers are the roll-axis limits of Table XXVII
      (4.5.1.5) per 1797A-T and GJB2874
  omega_sp_T_theta2.A.level_2.tau:
    value: [null, 0.2]
    units: s
    ref: App. A 4.2.1.2 (A), short-term pitch response, equivalent time delay
    confirmed_by: [SIDPAC]
    confidence: 1src
    note: SIDPAC milstd.m judges zeta_sp, omega_sp, omega_sp T_theta2 and tau together
  omega_sp_T_theta2.B.level_2.tau:
    value: [null, 0.2]
    units: s
    ref: App. A 4.2.1.2 (A), short-term pitch response, equivalent time delay
    confirmed_by: [SIDPAC]
    confidence: 1src
    note: SIDPAC milstd.m judges zeta_sp, omega_sp, omega_sp T_theta2 and tau together
  omega_sp_T_theta2.C.level_2.tau:
    value: [null, 0.2]
    units: s
    ref: App. A 4.2.1.2 (A), short-term pitch response, equivalent time delay
    confirmed_by: [SIDPAC]
    confidence: 1src
    note: SIDPAC milstd.m judges zeta_sp, omega_sp, omega_sp T_theta2 and tau together
  equivalent_time_delay.level_2.tau:
    value: [null, 0.2]
    units: s
    ref: App. A 4.2.1.2 (A), short-term pitch response, equivalent time delay
    confirmed_by: [SIDPAC]
    confidence: 1src
    note: pitch LOES delay (SIDPAC tau_lim); the same numbers are the roll-axis limits of Table XXVII
      (4.5.1.5) per 1797A-T and GJB2874
  omega_sp_T_theta2.A.level_3.tau:
    value: [null, 0.25]
    units: s
    ref: App. A 4.2.1.2 (A), short-term pitch response, equivalent time delay
    confirmed_by: [SIDPAC]
    confidence: 1src
    note: SIDPAC milstd.m judges zeta_sp, omega_sp, omega_sp T_theta2 and tau together
  omega_sp_T_theta2.B.level_3.tau:
    value: [null, 0.25]
    units: s
    ref: App. A 4.2.1.2 (A), short-term pitch response, equivalent time delay
    confirmed_by: [SIDPAC]
    confidence: 1src
    note: SIDPAC milstd.m judges zeta_sp, omega_sp, omega_sp T_theta2 and tau together
  omega_sp_T_theta2.C.level_3.tau:
    value: [null, 0.25]
    units: s
    ref: App. A 4.2.1.2 (A), short-term pitch response, equivalent time delay
    confirmed_by: [SIDPAC]
    confidence: 1src
    note: SIDPAC milstd.m judges zeta_sp, omega_sp, omega_sp T_theta2 and tau together
  equivalent_time_delay.level_3.tau:
    value: [null, 0.25]
    units: s
    ref: App. A 4.2.1.2 (A), short-term pitch response, equivalent time delay
    confirmed_by: [SIDPAC]
    confidence: 1src
    note: pitch LOES delay (SIDPAC tau_lim); the same numbers are the roll-axis limits of Table XXVII
      (4.5.1.5) per 1797A-T and GJB2874
  dutch_roll.A.I.level_1.zeta_d:
    value: [0.19, null]
    units: '-'
    ref: App. A 4.6.1.1, Table XL
    confirmed_by: [1797A-T]
    confidence: 1src
  dutch_roll.A.I.level_1.zeta_omega_d:
    value: [0.35, null]
    units: rad/s
    ref: App. A 4.6.1.1, Table XL
    confirmed_by: [1797A-T]
    confidence: 1src
  dutch_roll.A.I.level_1.omega_d:
    value: [1.0, null]
    units: rad/s
    ref: App. A 4.6.1.1, Table XL
    confirmed_by: [1797A-T]
    confidence: 1src
  dutch_roll.A.IV.level_1.zeta_d:
    value: [0.19, null]
    units: '-'
    ref: App. A 4.6.1.1, Table XL
    confirmed_by: [1797A-T]
    confidence: 1src
  dutch_roll.A.IV.level_1.zeta_omega_d:
    value: [0.35, null]
    units: rad/s
    ref: App. A 4.6.1.1, Table XL
    confirmed_by: [1797A-T]
    confidence: 1src
  dutch_roll.A.IV.level_1.omega_d:
    value: [1.0, null]
    units: rad/s
    ref: App. A 4.6.1.1, Table XL
    confirmed_by: [1797A-T]
    confidence: 1src
  dutch_roll.A.II.level_1.zeta_d:
    value: [0.19, null]
    units: '-'
    ref: App. A 4.6.1.1, Table XL
    confirmed_by: [1797A-T]
    confidence: 1src
  dutch_roll.A.II.level_1.zeta_omega_d:
    value: [0.35, null]
    units: rad/s
    ref: App. A 4.6.1.1, Table XL
    confirmed_by: [1797A-T]
    confidence: 1src
  dutch_roll.A.II.level_1.omega_d:
    value: [0.4, null]
    units: rad/s
    ref: App. A 4.6.1.1, Table XL
    confirmed_by: [1797A-T]
    confidence: 1src
  dutch_roll.A.III.level_1.zeta_d:
    value: [0.19, null]
    units: '-'
    ref: App. A 4.6.1.1, Table XL
    confirmed_by: [1797A-T]
    confidence: 1src
  dutch_roll.A.III.level_1.zeta_omega_d:
    value: [0.35, null]
    units: rad/s
    ref: App. A 4.6.1.1, Table XL
    confirmed_by: [1797A-T]
    confidence: 1src
  dutch_roll.A.III.level_1.omega_d:
    value: [0.4, null]
    units: rad/s
    ref: App. A 4.6.1.1, Table XL
    confirmed_by: [1797A-T]
    confidence: 1src
  dutch_roll.B.level_1.zeta_d:
    value: [0.08, null]
    units: '-'
    ref: App. A 4.6.1.1, Table XL
    confirmed_by: [1797A-T]
    confidence: 1src
  dutch_roll.B.level_1.zeta_omega_d:
    value: [0.15, null]
    units: rad/s
    ref: App. A 4.6.1.1, Table XL
    confirmed_by: [1797A-T]
    confidence: 1src
  dutch_roll.B.level_1.omega_d:
    value: [0.4, null]
    units: rad/s
    ref: App. A 4.6.1.1, Table XL
    confirmed_by: [1797A-T]
    confidence: 1src
  dutch_roll.C.I.level_1.zeta_d:
    value: [0.08, null]
    units: '-'
    ref: App. A 4.6.1.1, Table XL
    confirmed_by: [1797A-T]
    confidence: 1src
  dutch_roll.C.I.level_1.zeta_omega_d:
    value: [0.15, null]
    units: rad/s
    ref: App. A 4.6.1.1, Table XL
    confirmed_by: [1797A-T]
    confidence: 1src
  dutch_roll.C.I.level_1.omega_d:
    value: [1.0, null]
    units: rad/s
    ref: App. A 4.6.1.1, Table XL
    confirmed_by: [1797A-T]
    confidence: 1src
  dutch_roll.C.II-C.level_1.zeta_d:
    value: [0.08, null]
    units: '-'
    ref: App. A 4.6.1.1, Table XL
    confirmed_by: [1797A-T]
    confidence: 1src
  dutch_roll.C.II-C.level_1.zeta_omega_d:
    value: [0.15, null]
    units: rad/s
    ref: App. A 4.6.1.1, Table XL
    confirmed_by: [1797A-T]
    confidence: 1src
  dutch_roll.C.II-C.level_1.omega_d:
    value: [1.0, null]
    units: rad/s
    ref: App. A 4.6.1.1, Table XL
    confirmed_by: [1797A-T]
    confidence: 1src
  dutch_roll.C.IV.level_1.zeta_d:
    value: [0.08, null]
    units: '-'
    ref: App. A 4.6.1.1, Table XL
    confirmed_by: [1797A-T]
    confidence: 1src
  dutch_roll.C.IV.level_1.zeta_omega_d:
    value: [0.15, null]
    units: rad/s
    ref: App. A 4.6.1.1, Table XL
    confirmed_by: [1797A-T]
    confidence: 1src
  dutch_roll.C.IV.level_1.omega_d:
    value: [1.0, null]
    units: rad/s
    ref: App. A 4.6.1.1, Table XL
    confirmed_by: [1797A-T]
    confidence: 1src
  dutch_roll.C.II-L.level_1.zeta_d:
    value: [0.08, null]
    units: '-'
    ref: App. A 4.6.1.1, Table XL
    confirmed_by: [1797A-T]
    confidence: 1src
  dutch_roll.C.II-L.level_1.zeta_omega_d:
    value: [0.1, null]
    units: rad/s
    ref: App. A 4.6.1.1, Table XL
    confirmed_by: [1797A-T]
    confidence: 1src
  dutch_roll.C.II-L.level_1.omega_d:
    value: [0.4, null]
    units: rad/s
    ref: App. A 4.6.1.1, Table XL
    confirmed_by: [1797A-T]
    confidence: 1src
  dutch_roll.C.III.level_1.zeta_d:
    value: [0.08, null]
    units: '-'
    ref: App. A 4.6.1.1, Table XL
    confirmed_by: [1797A-T]
    confidence: 1src
  dutch_roll.C.III.level_1.zeta_omega_d:
    value: [0.1, null]
    units: rad/s
    ref: App. A 4.6.1.1, Table XL
    confirmed_by: [1797A-T]
    confidence: 1src
  dutch_roll.C.III.level_1.omega_d:
    value: [0.4, null]
    units: rad/s
    ref: App. A 4.6.1.1, Table XL
    confirmed_by: [1797A-T]
    confidence: 1src
  dutch_roll.level_2.zeta_d:
    value: [0.02, null]
    units: '-'
    ref: App. A 4.6.1.1, Table XL
    confirmed_by: [1797A-T]
    confidence: 1src
  dutch_roll.level_2.zeta_omega_d:
    value: [0.05, null]
    units: rad/s
    ref: App. A 4.6.1.1, Table XL
    confirmed_by: [1797A-T]
    confidence: 1src
  dutch_roll.level_2.omega_d:
    value: [0.4, null]
    units: rad/s
    ref: App. A 4.6.1.1, Table XL
    confirmed_by: [1797A-T]
    confidence: 1src
  dutch_roll.level_3.zeta_d:
    value: [0.0, null]
    units: '-'
    ref: App. A 4.6.1.1, Table XL
    confirmed_by: [1797A-T]
    confidence: 1src
  dutch_roll.level_3.omega_d:
    value: [0.4, null]
    units: rad/s
    ref: App. A 4.6.1.1, Table XL
    confirmed_by: [1797A-T]
    confidence: 1src
  dutch_roll.level_3.zeta_omega_d:
    value: [null, null]
    units: rad/s
    ref: App. A 4.6.1.1, Table XL
    confirmed_by: [1797A-T]
    confidence: 1src
    note: no zeta_d omega_d minimum at Level 3 ('-')
  roll_mode.A.I.level_1.T_R:
    value: [null, 1.0]
    units: s
    ref: App. A 4.5.1.1, Table XXIV
    confirmed_by: [1797A-T]
    confidence: 1src
  roll_mode.A.I.level_2.T_R:
    value: [null, 1.4]
    units: s
    ref: App. A 4.5.1.1, Table XXIV
    confirmed_by: [1797A-T]
    confidence: 1src
  roll_mode.A.IV.level_1.T_R:
    value: [null, 1.0]
    units: s
    ref: App. A 4.5.1.1, Table XXIV
    confirmed_by: [1797A-T]
    confidence: 1src
  roll_mode.A.IV.level_2.T_R:
    value: [null, 1.4]
    units: s
    ref: App. A 4.5.1.1, Table XXIV
    confirmed_by: [1797A-T]
    confidence: 1src
  roll_mode.A.II.level_1.T_R:
    value: [null, 1.4]
    units: s
    ref: App. A 4.5.1.1, Table XXIV
    confirmed_by: [1797A-T]
    confidence: 1src
  roll_mode.A.II.level_2.T_R:
    value: [null, 3.0]
    units: s
    ref: App. A 4.5.1.1, Table XXIV
    confirmed_by: [1797A-T]
    confidence: 1src
  roll_mode.A.III.level_1.T_R:
    value: [null, 1.4]
    units: s
    ref: App. A 4.5.1.1, Table XXIV
    confirmed_by: [1797A-T]
    confidence: 1src
  roll_mode.A.III.level_2.T_R:
    value: [null, 3.0]
    units: s
    ref: App. A 4.5.1.1, Table XXIV
    confirmed_by: [1797A-T]
    confidence: 1src
  roll_mode.B.level_1.T_R:
    value: [null, 1.4]
    units: s
    ref: App. A 4.5.1.1, Table XXIV
    confirmed_by: [1797A-T]
    confidence: 1src
  roll_mode.B.level_2.T_R:
    value: [null, 3.0]
    units: s
    ref: App. A 4.5.1.1, Table XXIV
    confirmed_by: [1797A-T]
    confidence: 1src
  roll_mode.C.I.level_1.T_R:
    value: [null, 1.0]
    units: s
    ref: App. A 4.5.1.1, Table XXIV
    confirmed_by: [1797A-T]
    confidence: 1src
  roll_mode.C.I.level_2.T_R:
    value: [null, 1.4]
    units: s
    ref: App. A 4.5.1.1, Table XXIV
    confirmed_by: [1797A-T]
    confidence: 1src
  roll_mode.C.II-C.level_1.T_R:
    value: [null, 1.0]
    units: s
    ref: App. A 4.5.1.1, Table XXIV
    confirmed_by: [1797A-T]
    confidence: 1src
  roll_mode.C.II-C.level_2.T_R:
    value: [null, 1.4]
    units: s
    ref: App. A 4.5.1.1, Table XXIV
    confirmed_by: [1797A-T]
    confidence: 1src
  roll_mode.C.IV.level_1.T_R:
    value: [null, 1.0]
    units: s
    ref: App. A 4.5.1.1, Table XXIV
    confirmed_by: [1797A-T]
    confidence: 1src
  roll_mode.C.IV.level_2.T_R:
    value: [null, 1.4]
    units: s
    ref: App. A 4.5.1.1, Table XXIV
    confirmed_by: [1797A-T]
    confidence: 1src
  roll_mode.C.II-L.level_1.T_R:
    value: [null, 1.4]
    units: s
    ref: App. A 4.5.1.1, Table XXIV
    confirmed_by: [1797A-T]
    confidence: 1src
  roll_mode.C.II-L.level_2.T_R:
    value: [null, 3.0]
    units: s
    ref: App. A 4.5.1.1, Table XXIV
    confirmed_by: [1797A-T]
    confidence: 1src
  roll_mode.C.III.level_1.T_R:
    value: [null, 1.4]
    units: s
    ref: App. A 4.5.1.1, Table XXIV
    confirmed_by: [1797A-T]
    confidence: 1src
  roll_mode.C.III.level_2.T_R:
    value: [null, 3.0]
    units: s
    ref: App. A 4.5.1.1, Table XXIV
    confirmed_by: [1797A-T]
    confidence: 1src
  roll_mode.level_3.T_R:
    value: [null, 10.0]
    units: s
    ref: App. A 4.5.1.1, Table XXIV
    confirmed_by: [1797A-T]
    confidence: 1src
  spiral.A.level_1.time_to_double:
    value: [12, null]
    units: s
    ref: App. A 4.5.1.2, Table XXV
    confirmed_by: [1797A-T]
    confidence: 1src
  spiral.B.level_1.time_to_double:
    value: [20, null]
    units: s
    ref: App. A 4.5.1.2, Table XXV
    confirmed_by: [1797A-T]
    confidence: 1src
  spiral.C.level_1.time_to_double:
    value: [12, null]
    units: s
    ref: App. A 4.5.1.2, Table XXV
    confirmed_by: [1797A-T]
    confidence: 1src
  spiral.level_2.time_to_double:
    value: [8, null]
    units: s
    ref: App. A 4.5.1.2, Table XXV
    confirmed_by: [1797A-T]
    confidence: 1src
  spiral.level_3.time_to_double:
    value: [4, null]
    units: s
    ref: App. A 4.5.1.2, Table XXV
    confirmed_by: [1797A-T]
    confidence: 1src
