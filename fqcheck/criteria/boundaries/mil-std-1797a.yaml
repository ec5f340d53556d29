# Short-period criteria of MIL-STD-1797A App. A, as transcribed in the project's reference
# table (criteria.md sections 4). Each number keeps the reference's confidence tag.
# level_n = the region where the Level is n or better.
set: mil-std-1797a
title: MIL-STD-1797A App. A short-period (CAP, zeta_sp, omega_sp, equivalent time delay)
boundaries:
  # --- CAP = omega_sp^2 / (n/alpha) and zeta_sp, Category A
  cap.A.level_1.cap: {value: [0.28, 3.6], units: 1/(g s^2), confidence: 2src,
    source: "MIL-STD-1797A App. A, CAP Cat A Level 1 (criteria.md s4)"}
  cap.A.level_1.zeta_sp: {value: [0.35, 1.30], units: "-", confidence: 2src,
    source: "MIL-STD-1797A App. A, zeta_sp Cat A Level 1 (criteria.md s4)"}
  cap.A.level_2.cap: {value: [0.16, 10.0], units: 1/(g s^2), confidence: 2src,
    source: "MIL-STD-1797A App. A, CAP Cat A Level 2 (criteria.md s4)"}
  cap.A.level_2.zeta_sp: {value: [0.25, 2.00], units: "-", confidence: 2src,
    source: "MIL-STD-1797A App. A, zeta_sp Cat A Level 2 (criteria.md s4)"}
  cap.A.level_3.zeta_sp: {value: [0.15, null], units: "-", confidence: 2src,
    source: "MIL-STD-1797A App. A, zeta_sp Cat A Level 3 (criteria.md s4)"}
  # --- Category B
  cap.B.level_1.cap: {value: [0.085, 3.6], units: 1/(g s^2), confidence: 2src,
    source: "MIL-STD-1797A App. A, CAP Cat B Level 1 (criteria.md s4)"}
  cap.B.level_1.zeta_sp: {value: [0.30, 2.00], units: "-", confidence: 2src,
    source: "MIL-STD-1797A App. A, zeta_sp Cat B Level 1 (criteria.md s4)"}
  cap.B.level_2.cap: {value: [0.038, 10.0], units: 1/(g s^2), confidence: 2src,
    source: "MIL-STD-1797A App. A, CAP Cat B Level 2 (criteria.md s4)"}
  cap.B.level_2.zeta_sp: {value: [0.20, 2.00], units: "-", confidence: 2src,
    source: "MIL-STD-1797A App. A, zeta_sp Cat B Level 2 (criteria.md s4)"}
  cap.B.level_3.zeta_sp: {value: [0.15, null], units: "-", confidence: unverified,
    source: "MIL-STD-1797A App. A, zeta_sp Cat B Level 3 (criteria.md s4)",
    note: "sources disagree: 0.15 or 0.10; the stricter 0.15 is the default, 0.10 is in set mil-std-1797a-alternative"}
  # --- Category C
  cap.C.level_1.cap: {value: [0.16, 3.6], units: 1/(g s^2), confidence: 2src,
    source: "MIL-STD-1797A App. A, CAP Cat C Level 1 (criteria.md s4)"}
  cap.C.level_1.zeta_sp: {value: [0.35, 1.30], units: "-", confidence: 2src,
    source: "MIL-STD-1797A App. A, zeta_sp Cat C Level 1 (criteria.md s4)"}
  cap.C.level_2.cap: {value: [0.05, 10.0], units: 1/(g s^2), confidence: 2src,
    source: "MIL-STD-1797A App. A, CAP Cat C Level 2 (criteria.md s4)",
    note: "another transcription gives a lower limit of 0.096 [unverified]: set mil-std-1797a-alternative"}
  cap.C.level_2.zeta_sp: {value: [0.25, 2.00], units: "-", confidence: 2src,
    source: "MIL-STD-1797A App. A, zeta_sp Cat C Level 2 (criteria.md s4)"}
  cap.C.level_3.zeta_sp: {value: [0.15, null], units: "-", confidence: 2src,
    source: "MIL-STD-1797A App. A, zeta_sp Cat C Level 3 (criteria.md s4)"}
  # --- omega_sp floors
  omega_sp.A.level_1.omega_sp: {value: [1.0, null], units: rad/s, confidence: 2src,
    source: "MIL-STD-1797A App. A, omega_sp floor Cat A Level 1 (criteria.md s4)"}
  omega_sp.A.level_2.omega_sp: {value: [0.6, null], units: rad/s, confidence: 2src,
    source: "MIL-STD-1797A App. A, omega_sp floor Cat A Level 2 (criteria.md s4)"}
  omega_sp.C.III.level_1.omega_sp: {value: [0.7, null], units: rad/s, confidence: unverified,
    source: "MIL-STD-1797A App. A, omega_sp floor Cat C Class III Level 1 (criteria.md s4)"}
  omega_sp.C.III.level_2.omega_sp: {value: [0.4, null], units: rad/s, confidence: unverified,
    source: "MIL-STD-1797A App. A, omega_sp floor Cat C Class III Level 2 (criteria.md s4)"}
  # --- equivalent time delay
  equivalent_time_delay.level_1.tau: {value: [null, 0.10], units: s, confidence: 1src,
    source: "MIL-STD-1797A App. A, equivalent time delay Level 1 (criteria.md s4, high confidence)"}
  equivalent_time_delay.level_2.tau: {value: [null, 0.20], units: s, confidence: 1src,
    source: "MIL-STD-1797A App. A, equivalent time delay Level 2 (criteria.md s4, high confidence)"}
  equivalent_time_delay.level_3.tau: {value: [null, 0.25], units: s, confidence: 1src,
    source: "MIL-STD-1797A App. A, equivalent time delay Level 3 (criteria.md s4, high confidence)"}
