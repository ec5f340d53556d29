# MIL-F-8785C, Military Specification: Flying Qualities of Piloted Airplanes (5 November
# 1980), as read by the secondary sources named in `confirmed_by` (ids of _sources.yaml;
# the PDF pages are those of the EverySpec scan). Short period: 3.2.2.1.1 (Figures 1-3, CAP
# lines and floors) and 3.2.2.1.2 (Table IV, zeta_sp). Lateral-directional: 3.3.1.1
# (Table VI, Dutch roll), 3.3.1.2 (Table VII, roll mode), 3.3.1.3 (Table VIII, spiral).
# level_n = the region where the Level is n or better; a number's alternatives are the
# other document's reading where the two disagree. Each number has cases at, just inside and
# just outside it in tests/criteria/cases.
set: mil-f-8785c
title: 'MIL-F-8785C (1980): short period, Dutch roll, roll mode, spiral'
document: MIL-F-8785C
edition: 5 November 1980
boundaries:
  cap.A.level_1.cap:
    value: [0.28, 3.6]
    units: 1/(g s^2)
    ref: 3.2.2.1.1, Figure 1 (Category A)
    confirmed_by: [8785C-T, 8785C-V]
    confidence: 2src
  cap.A.level_2.cap:
    value: [0.16, 10.0]
    units: 1/(g s^2)
    ref: 3.2.2.1.1, Figure 1 (Category A)
    confirmed_by: [8785C-T, 8785C-V]
    confidence: 2src
  cap.A.level_3.cap:
    value: [0.16, null]
    units: 1/(g s^2)
    ref: 3.2.2.1.1, Figure 1 (Category A)
    confirmed_by: [8785C-T, 8785C-V]
    confidence: 2src
    note: the Level 2 lower CAP line also bounds Level 3 (one line serves both); below it is worse than
      Level 3
  cap.B.level_1.cap:
    value: [0.085, 3.6]
    units: 1/(g s^2)
    ref: 3.2.2.1.1, Figure 2 (Category B)
    confirmed_by: [8785C-T]
    confidence: 1src
  cap.B.level_2.cap:
    value: [0.038, 10.0]
    units: 1/(g s^2)
    ref: 3.2.2.1.1, Figure 2 (Category B)
    confirmed_by: [8785C-T]
    confidence: 1src
  cap.B.level_3.cap:
    value: [0.038, null]
    units: 1/(g s^2)
    ref: 3.2.2.1.1, Figure 2 (Category B)
    confirmed_by: [8785C-T]
    confidence: 1src
    note: the Level 2 lower CAP line also bounds Level 3 (one line serves both); below it is worse than
      Level 3
  cap.C.level_1.cap:
    value: [0.16, 3.6]
    units: 1/(g s^2)
    ref: 3.2.2.1.1, Figure 3 (Category C)
    confirmed_by: [8785C-T]
    confidence: 1src
  cap.C.level_2.cap:
    value: [0.036, 10.0]
    units: 1/(g s^2)
    ref: 3.2.2.1.1, Figure 3 (Category C)
    confirmed_by: [8785C-T]
    confidence: 1src
    alternatives: [{name: mil-std-1797a-reading, value: [0.05, 10.0], document: MIL-STD-1797A, edition: '30
          Jan 1990 with Notice 3, 2004', ref: 'App. A 4.2.1.2, CAP, Category C Level 2', confirmed_by: [
          Regan, TUD], confidence: 2src, note: 0.05 is what the two secondaries citing MIL-STD-1797A give;
          0.036 is the one reading taken off MIL-F-8785C Figure 3}]
  cap.C.level_3.cap:
    value: [0.036, null]
    units: 1/(g s^2)
    ref: 3.2.2.1.1, Figure 3 (Category C)
    confirmed_by: [8785C-T]
    confidence: 1src
    note: the Level 2 lower CAP line also bounds Level 3 (one line serves both); below it is worse than
      Level 3
  cap.A.level_1.zeta_sp:
    value: [0.35, 1.3]
    units: '-'
    ref: 3.2.2.1.2, Table IV
    confirmed_by: [8785C-T, 8785C-V]
    confidence: 2src
  cap.A.level_2.zeta_sp:
    value: [0.25, 2.0]
    units: '-'
    ref: 3.2.2.1.2, Table IV
    confirmed_by: [8785C-T, 8785C-V]
    confidence: 2src
  cap.A.level_3.zeta_sp:
    value: [0.15, null]
    units: '-'
    ref: 3.2.2.1.2, Table IV
    confirmed_by: [8785C-T, 8785C-V]
    confidence: 2src
    note: 'Table IV footnote: may be reduced at altitudes above 20,000 ft if approved by the procuring
      activity'
  cap.B.level_1.zeta_sp:
    value: [0.3, 2.0]
    units: '-'
    ref: 3.2.2.1.2, Table IV
    confirmed_by: [8785C-T, 8785C-V]
    confidence: 2src
  cap.B.level_2.zeta_sp:
    value: [0.2, 2.0]
    units: '-'
    ref: 3.2.2.1.2, Table IV
    confirmed_by: [8785C-T, 8785C-V]
    confidence: 2src
  cap.B.level_3.zeta_sp:
    value: [0.15, null]
    units: '-'
    ref: 3.2.2.1.2, Table IV
    confirmed_by: [8785C-T, 8785C-V]
    confidence: 2src
    note: 'Table IV footnote: may be reduced at altitudes above 20,000 ft if approved by the procuring
      activity'
    alternatives: [{name: mil-std-1797a-reading, value: [0.1, null], document: MIL-STD-1797A, edition: '30
          Jan 1990 with Notice 3, 2004', ref: 'App. A 4.2.1.2, zeta_sp, Category B Level 3', confirmed_by: [
          Regan], confidence: 1src, note: the Dryden toolbox (CapCrit.m) gives 0.10 for Category B and
          0.15 for A and C}]
  cap.C.level_1.zeta_sp:
    value: [0.35, 1.3]
    units: '-'
    ref: 3.2.2.1.2, Table IV
    confirmed_by: [8785C-T, 8785C-V]
    confidence: 2src
  cap.C.level_2.zeta_sp:
    value: [0.25, 2.0]
    units: '-'
    ref: 3.2.2.1.2, Table IV
    confirmed_by: [8785C-T, 8785C-V]
    confidence: 2src
  cap.C.level_3.zeta_sp:
    value: [0.15, null]
    units: '-'
    ref: 3.2.2.1.2, Table IV
    confirmed_by: [8785C-T, 8785C-V]
    confidence: 2src
    note: 'Table IV footnote: may be reduced at altitudes above 20,000 ft if approved by the procuring
      activity'
  cap.C.I.level_1.n_alpha:
    value: [1.8, null]
    units: g/rad
    ref: 3.2.2.1.1, Figure 3 (Category C)
    confirmed_by: [8785C-T]
    confidence: 1src
    note: Figure 3 vertical floor for Classes I, II-C and IV, Levels 1 and 2; Level 3 has none
  cap.C.I.level_2.n_alpha:
    value: [1.8, null]
    units: g/rad
    ref: 3.2.2.1.1, Figure 3 (Category C)
    confirmed_by: [8785C-T]
    confidence: 1src
    note: Figure 3 vertical floor for Classes I, II-C and IV, Levels 1 and 2; Level 3 has none
  omega_sp.C.I.level_1.omega_sp:
    value: [0.6, null]
    units: rad/s
    ref: 3.2.2.1.1, Figure 3 (Category C)
    confirmed_by: [8785C-T]
    confidence: 1src
    note: Figure 3 floor for Classes I, II-C and IV, drawn for Levels 2 and 3; Level 1 lies inside Level
      2, so it carries the floor too; below it is worse than Level 3
  omega_sp.C.I.level_2.omega_sp:
    value: [0.6, null]
    units: rad/s
    ref: 3.2.2.1.1, Figure 3 (Category C)
    confirmed_by: [8785C-T]
    confidence: 1src
    note: Figure 3 floor for Classes I, II-C and IV, drawn for Levels 2 and 3; Level 1 lies inside Level
      2, so it carries the floor too; below it is worse than Level 3
  omega_sp.C.I.level_3.omega_sp:
    value: [0.6, null]
    units: rad/s
    ref: 3.2.2.1.1, Figure 3 (Category C)
    confirmed_by: [8785C-T]
    confidence: 1src
    note: Figure 3 floor for Classes I, II-C and IV, drawn for Levels 2 and 3; Level 1 lies inside Level
      2, so it carries the floor too; below it is worse than Level 3
  cap.C.II-C.level_1.n_alpha:
    value: [1.8, null]
    units: g/rad
    ref: 3.2.2.1.1, Figure 3 (Category C)
    confirmed_by: [8785C-T]
    confidence: 1src
    note: Figure 3 vertical floor for Classes I, II-C and IV, Levels 1 and 2; Level 3 has none
  cap.C.II-C.level_2.n_alpha:
    value: [1.8, null]
    units: g/rad
    ref: 3.2.2.1.1, Figure 3 (Category C)
    confirmed_by: [8785C-T]
    confidence: 1src
    note: Figure 3 vertical floor for Classes I, II-C and IV, Levels 1 and 2; Level 3 has none
  omega_sp.C.II-C.level_1.omega_sp:
    value: [0.6, null]
    units: rad/s
    ref: 3.2.2.1.1, Figure 3 (Category C)
    confirmed_by: [8785C-T]
    confidence: 1src
    note: Figure 3 floor for Classes I, II-C and IV, drawn for Levels 2 and 3; Level 1 lies inside Level
      2, so it carries the floor too; below it is worse than Level 3
  omega_sp.C.II-C.level_2.omega_sp:
    value: [0.6, null]
    units: rad/s
    ref: 3.2.2.1.1, Figure 3 (Category C)
    confirmed_by: [8785C-T]
    confidence: 1src
    note: Figure 3 floor for Classes I, II-C and IV, drawn for Levels 2 and 3; Level 1 lies inside Level
      2, so it carries the floor too; below it is worse than Level 3
  omega_sp.C.II-C.level_3.omega_sp:
    value: [0.6, null]
    units: rad/s
    ref: 3.2.2.1.1, Figure 3 (Category C)
    confirmed_by: [8785C-T]
    confidence: 1src
    note: Figure 3 floor for Classes I, II-C and IV, drawn for Levels 2 and 3; Level 1 lies inside Level
      2, so it carries the floor too; below it is worse than Level 3
  cap.C.IV.level_1.n_alpha:
    value: [1.8, null]
    units: g/rad
    ref: 3.2.2.1.1, Figure 3 (Category C)
    confirmed_by: [8785C-T]
    confidence: 1src
    note: Figure 3 vertical floor for Classes I, II-C and IV, Levels 1 and 2; Level 3 has none
  cap.C.IV.level_2.n_alpha:
    value: [1.8, null]
    units: g/rad
    ref: 3.2.2.1.1, Figure 3 (Category C)
    confirmed_by: [8785C-T]
    confidence: 1src
    note: Figure 3 vertical floor for Classes I, II-C and IV, Levels 1 and 2; Level 3 has none
  omega_sp.C.IV.level_1.omega_sp:
    value: [0.6, null]
    units: rad/s
    ref: 3.2.2.1.1, Figure 3 (Category C)
    confirmed_by: [8785C-T]
    confidence: 1src
    note: Figure 3 floor for Classes I, II-C and IV, drawn for Levels 2 and 3; Level 1 lies inside Level
      2, so it carries the floor too; below it is worse than Level 3
  omega_sp.C.IV.level_2.omega_sp:
    value: [0.6, null]
    units: rad/s
    ref: 3.2.2.1.1, Figure 3 (Category C)
    confirmed_by: [8785C-T]
    confidence: 1src
    note: Figure 3 floor for Classes I, II-C and IV, drawn for Levels 2 and 3; Level 1 lies inside Level
      2, so it carries the floor too; below it is worse than Level 3
  omega_sp.C.IV.level_3.omega_sp:
    value: [0.6, null]
    units: rad/s
    ref: 3.2.2.1.1, Figure 3 (Category C)
    confirmed_by: [8785C-T]
    confidence: 1src
    note: Figure 3 floor for Classes I, II-C and IV, drawn for Levels 2 and 3; Level 1 lies inside Level
      2, so it carries the floor too; below it is worse than Level 3
  omega_sp.A.level_1.omega_sp:
    value: [1.0, null]
    units: rad/s
    ref: 3.2.2.1.1, Figure 1 (Category A)
    confirmed_by: [8785C-T]
    confidence: 1src
    note: Figure 1 floor under the Level 1 CAP line
  omega_sp.A.level_2.omega_sp:
    value: [0.6, null]
    units: rad/s
    ref: 3.2.2.1.1, Figure 1 (Category A)
    confirmed_by: [8785C-T]
    confidence: 1src
    note: Figure 1 floor shared by Levels 2 and 3
  omega_sp.A.level_3.omega_sp:
    value: [0.6, null]
    units: rad/s
    ref: 3.2.2.1.1, Figure 1 (Category A)
    confirmed_by: [8785C-T]
    confidence: 1src
    note: 'Figure 1 floor shared by Levels 2 and 3: below 0.6 rad/s is worse than Level 3'
    alternatives: [{name: mil-std-1797a-reading, value: [0.0, null], document: MIL-STD-1797A, edition: '30
          Jan 1990 with Notice 3, 2004', ref: 'App. A 4.2.1.2, omega_sp, Category A Level 3', confirmed_by: [
          SIDPAC, Regan], confidence: 2src, note: no Level 3 frequency floor (SIDPAC wn_lim 0; the Dryden
          Level 3 line has none)}]
  dutch_roll.CO.IV.level_1.zeta_d:
    value: [0.4, null]
    units: '-'
    ref: 3.3.1.1, Table VI, Category A (CO and GA), Class IV
    confirmed_by: [8785C-T, 8785C-V]
    confidence: 2src
  dutch_roll.CO.IV.level_1.zeta_omega_d:
    value: [null, null]
    units: rad/s
    ref: 3.3.1.1, Table VI, Category A (CO and GA), Class IV
    confirmed_by: [8785C-T, 8785C-V]
    confidence: 2src
    note: no zeta_d omega_d minimum in this row ('-'); zeta_d >= 0.4 with omega_d >= 1.0 gives 0.4 anyway
  dutch_roll.CO.IV.level_1.omega_d:
    value: [1.0, null]
    units: rad/s
    ref: 3.3.1.1, Table VI, Category A (CO and GA), Class IV
    confirmed_by: [8785C-T, 8785C-V]
    confidence: 2src
  dutch_roll.GA.IV.level_1.zeta_d:
    value: [0.4, null]
    units: '-'
    ref: 3.3.1.1, Table VI, Category A (CO and GA), Class IV
    confirmed_by: [8785C-T, 8785C-V]
    confidence: 2src
  dutch_roll.GA.IV.level_1.zeta_omega_d:
    value: [null, null]
    units: rad/s
    ref: 3.3.1.1, Table VI, Category A (CO and GA), Class IV
    confirmed_by: [8785C-T, 8785C-V]
    confidence: 2src
    note: no zeta_d omega_d minimum in this row ('-'); zeta_d >= 0.4 with omega_d >= 1.0 gives 0.4 anyway
  dutch_roll.GA.IV.level_1.omega_d:
    value: [1.0, null]
    units: rad/s
    ref: 3.3.1.1, Table VI, Category A (CO and GA), Class IV
    confirmed_by: [8785C-T, 8785C-V]
    confidence: 2src
  dutch_roll.A.I.level_1.zeta_d:
    value: [0.19, null]
    units: '-'
    ref: 3.3.1.1, Table VI
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
  dutch_roll.A.I.level_1.zeta_omega_d:
    value: [0.35, null]
    units: rad/s
    ref: 3.3.1.1, Table VI
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
  dutch_roll.A.I.level_1.omega_d:
    value: [1.0, null]
    units: rad/s
    ref: 3.3.1.1, Table VI
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
  dutch_roll.A.IV.level_1.zeta_d:
    value: [0.19, null]
    units: '-'
    ref: 3.3.1.1, Table VI
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
  dutch_roll.A.IV.level_1.zeta_omega_d:
    value: [0.35, null]
    units: rad/s
    ref: 3.3.1.1, Table VI
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
  dutch_roll.A.IV.level_1.omega_d:
    value: [1.0, null]
    units: rad/s
    ref: 3.3.1.1, Table VI
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
  dutch_roll.A.II.level_1.zeta_d:
    value: [0.19, null]
    units: '-'
    ref: 3.3.1.1, Table VI
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
  dutch_roll.A.II.level_1.zeta_omega_d:
    value: [0.35, null]
    units: rad/s
    ref: 3.3.1.1, Table VI
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
  dutch_roll.A.II.level_1.omega_d:
    value: [0.4, null]
    units: rad/s
    ref: 3.3.1.1, Table VI
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
    note: Class III may be excepted from the omega_d minimum, subject to approval by the procuring activity
  dutch_roll.A.III.level_1.zeta_d:
    value: [0.19, null]
    units: '-'
    ref: 3.3.1.1, Table VI
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
  dutch_roll.A.III.level_1.zeta_omega_d:
    value: [0.35, null]
    units: rad/s
    ref: 3.3.1.1, Table VI
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
  dutch_roll.A.III.level_1.omega_d:
    value: [0.4, null]
    units: rad/s
    ref: 3.3.1.1, Table VI
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
    note: Class III may be excepted from the omega_d minimum, subject to approval by the procuring activity
  dutch_roll.B.level_1.zeta_d:
    value: [0.08, null]
    units: '-'
    ref: 3.3.1.1, Table VI
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
  dutch_roll.B.level_1.zeta_omega_d:
    value: [0.15, null]
    units: rad/s
    ref: 3.3.1.1, Table VI
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
  dutch_roll.B.level_1.omega_d:
    value: [0.4, null]
    units: rad/s
    ref: 3.3.1.1, Table VI
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
    note: Class III may be excepted from the omega_d minimum, subject to approval by the procuring activity
  dutch_roll.C.I.level_1.zeta_d:
    value: [0.08, null]
    units: '-'
    ref: 3.3.1.1, Table VI
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
  dutch_roll.C.I.level_1.zeta_omega_d:
    value: [0.15, null]
    units: rad/s
    ref: 3.3.1.1, Table VI
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
  dutch_roll.C.I.level_1.omega_d:
    value: [1.0, null]
    units: rad/s
    ref: 3.3.1.1, Table VI
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
  dutch_roll.C.II-C.level_1.zeta_d:
    value: [0.08, null]
    units: '-'
    ref: 3.3.1.1, Table VI
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
  dutch_roll.C.II-C.level_1.zeta_omega_d:
    value: [0.15, null]
    units: rad/s
    ref: 3.3.1.1, Table VI
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
  dutch_roll.C.II-C.level_1.omega_d:
    value: [1.0, null]
    units: rad/s
    ref: 3.3.1.1, Table VI
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
  dutch_roll.C.IV.level_1.zeta_d:
    value: [0.08, null]
    units: '-'
    ref: 3.3.1.1, Table VI
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
  dutch_roll.C.IV.level_1.zeta_omega_d:
    value: [0.15, null]
    units: rad/s
    ref: 3.3.1.1, Table VI
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
  dutch_roll.C.IV.level_1.omega_d:
    value: [1.0, null]
    units: rad/s
    ref: 3.3.1.1, Table VI
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
  dutch_roll.C.II-L.level_1.zeta_d:
    value: [0.08, null]
    units: '-'
    ref: 3.3.1.1, Table VI
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
  dutch_roll.C.II-L.level_1.zeta_omega_d:
    value: [0.1, null]
    units: rad/s
    ref: 3.3.1.1, Table VI
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
  dutch_roll.C.II-L.level_1.omega_d:
    value: [0.4, null]
    units: rad/s
    ref: 3.3.1.1, Table VI
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
    note: Class III may be excepted from the omega_d minimum, subject to approval by the procuring activity
  dutch_roll.C.III.level_1.zeta_d:
    value: [0.08, null]
    units: '-'
    ref: 3.3.1.1, Table VI
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
  dutch_roll.C.III.level_1.zeta_omega_d:
    value: [0.1, null]
    units: rad/s
    ref: 3.3.1.1, Table VI
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
  dutch_roll.C.III.level_1.omega_d:
    value: [0.4, null]
    units: rad/s
    ref: 3.3.1.1, Table VI
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
    note: Class III may be excepted from the omega_d minimum, subject to approval by the procuring activity
  dutch_roll.level_2.zeta_d:
    value: [0.02, null]
    units: '-'
    ref: 3.3.1.1, Table VI
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
  dutch_roll.level_2.zeta_omega_d:
    value: [0.05, null]
    units: rad/s
    ref: 3.3.1.1, Table VI
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
  dutch_roll.level_2.omega_d:
    value: [0.4, null]
    units: rad/s
    ref: 3.3.1.1, Table VI
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
  dutch_roll.level_3.zeta_d:
    value: [0.0, null]
    units: '-'
    ref: 3.3.1.1, Table VI
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
  dutch_roll.level_3.omega_d:
    value: [0.4, null]
    units: rad/s
    ref: 3.3.1.1, Table VI
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
  dutch_roll.level_3.zeta_omega_d:
    value: [null, null]
    units: rad/s
    ref: 3.3.1.1, Table VI
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
    note: no zeta_d omega_d minimum at Level 3 ('-'); the footnote raise applies to it from zero
  dutch_roll.phi_beta.threshold:
    value: 20.0
    units: (rad/s)^2
    ref: 3.3.1.1, Table VI footnote
    confirmed_by: [8785C-T, 8785C-V]
    confidence: 2src
    note: when omega_d^2 |phi/beta|_d exceeds this, the zeta_d omega_d minimum rises by coefficient x
      (omega_d^2 |phi/beta|_d - 20)
  dutch_roll.level_1.phi_beta_coefficient:
    value: 0.014
    units: rad/s per (rad/s)^2
    ref: 3.3.1.1, Table VI footnote
    confirmed_by: [8785C-T, 8785C-V]
    confidence: 2src
  dutch_roll.level_2.phi_beta_coefficient:
    value: 0.009
    units: rad/s per (rad/s)^2
    ref: 3.3.1.1, Table VI footnote
    confirmed_by: [8785C-T, 8785C-V]
    confidence: 2src
  dutch_roll.level_3.phi_beta_coefficient:
    value: 0.005
    units: rad/s per (rad/s)^2
    ref: 3.3.1.1, Table VI footnote
    confirmed_by: [8785C-T, 8785C-V]
    confidence: 2src
  dutch_roll.III.zeta_d_cap:
    value: 0.7
    units: '-'
    ref: 3.3.1.1, Table VI footnote
    confirmed_by: [8785C-T, 8785C-V]
    confidence: 2src
    note: the governing damping is the one giving the larger zeta_d, except that a zeta_d of 0.7 need
      not be exceeded for Class III
  roll_mode.A.I.level_1.T_R:
    value: [null, 1.0]
    units: s
    ref: 3.3.1.2, Table VII
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
  roll_mode.A.I.level_2.T_R:
    value: [null, 1.4]
    units: s
    ref: 3.3.1.2, Table VII
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
  roll_mode.A.IV.level_1.T_R:
    value: [null, 1.0]
    units: s
    ref: 3.3.1.2, Table VII
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
  roll_mode.A.IV.level_2.T_R:
    value: [null, 1.4]
    units: s
    ref: 3.3.1.2, Table VII
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
  roll_mode.A.II.level_1.T_R:
    value: [null, 1.4]
    units: s
    ref: 3.3.1.2, Table VII
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
  roll_mode.A.II.level_2.T_R:
    value: [null, 3.0]
    units: s
    ref: 3.3.1.2, Table VII
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
  roll_mode.A.III.level_1.T_R:
    value: [null, 1.4]
    units: s
    ref: 3.3.1.2, Table VII
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
  roll_mode.A.III.level_2.T_R:
    value: [null, 3.0]
    units: s
    ref: 3.3.1.2, Table VII
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
  roll_mode.B.level_1.T_R:
    value: [null, 1.4]
    units: s
    ref: 3.3.1.2, Table VII
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
  roll_mode.B.level_2.T_R:
    value: [null, 3.0]
    units: s
    ref: 3.3.1.2, Table VII
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
  roll_mode.C.I.level_1.T_R:
    value: [null, 1.0]
    units: s
    ref: 3.3.1.2, Table VII
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
  roll_mode.C.I.level_2.T_R:
    value: [null, 1.4]
    units: s
    ref: 3.3.1.2, Table VII
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
  roll_mode.C.II-C.level_1.T_R:
    value: [null, 1.0]
    units: s
    ref: 3.3.1.2, Table VII
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
  roll_mode.C.II-C.level_2.T_R:
    value: [null, 1.4]
    units: s
    ref: 3.3.1.2, Table VII
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
  roll_mode.C.IV.level_1.T_R:
    value: [null, 1.0]
    units: s
    ref: 3.3.1.2, Table VII
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
  roll_mode.C.IV.level_2.T_R:
    value: [null, 1.4]
    units: s
    ref: 3.3.1.2, Table VII
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
  roll_mode.C.II-L.level_1.T_R:
    value: [null, 1.4]
    units: s
    ref: 3.3.1.2, Table VII
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
  roll_mode.C.II-L.level_2.T_R:
    value: [null, 3.0]
    units: s
    ref: 3.3.1.2, Table VII
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
  roll_mode.C.III.level_1.T_R:
    value: [null, 1.4]
    units: s
    ref: 3.3.1.2, Table VII
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
  roll_mode.C.III.level_2.T_R:
    value: [null, 3.0]
    units: s
    ref: 3.3.1.2, Table VII
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
  roll_mode.level_3.T_R:
    value: [null, 10.0]
    units: s
    ref: 3.3.1.2, Table VII
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
  spiral.A.level_1.time_to_double:
    value: [12, null]
    units: s
    ref: 3.3.1.3, Table VIII
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
  spiral.B.level_1.time_to_double:
    value: [20, null]
    units: s
    ref: 3.3.1.3, Table VIII
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
  spiral.C.level_1.time_to_double:
    value: [12, null]
    units: s
    ref: 3.3.1.3, Table VIII
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
  spiral.level_2.time_to_double:
    value: [8, null]
    units: s
    ref: 3.3.1.3, Table VIII
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
  spiral.level_3.time_to_double:
    value: [4, null]
    units: s
    ref: 3.3.1.3, Table VIII
    confirmed_by: [8785C-T, 8785C-V, PyMILF]
    confidence: 2src
