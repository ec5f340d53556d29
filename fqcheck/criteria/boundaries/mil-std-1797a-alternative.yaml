# Opt-in alternatives where transcriptions of MIL-STD-1797A disagree (criteria.md s4).
# Combine after the default: load_boundaries([..., "mil-std-1797a-alternative"]).
set: mil-std-1797a-alternative
title: MIL-STD-1797A alternative transcriptions (opt-in)
boundaries:
  cap.B.level_3.zeta_sp: {value: [0.10, null], units: "-", confidence: unverified,
    source: "MIL-STD-1797A App. A, zeta_sp Cat B Level 3, alternative transcription (criteria.md s4)",
    note: "sources disagree: 0.15 or 0.10"}
  cap.C.level_2.cap: {value: [0.096, 10.0], units: 1/(g s^2), confidence: unverified,
    source: "MIL-STD-1797A App. A, CAP Cat C Level 2, alternative lower limit (criteria.md s4)",
    note: "the 2src value of the lower limit is 0.05"}
