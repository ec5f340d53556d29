# MUAD envelopes (MIL-STD-1797A; Wood & Hodgkinson), criteria.md s3. Polynomials in s,
# highest power first. Only the gain of the gain envelopes and the phase of the phase
# envelopes are used. exponent_s is c in the factor e^(c s) of the phase envelopes.
set: muad
title: MUAD envelopes (maximum unnoticeable added dynamics)
boundaries:
  muad.upper_gain.num: {value: [3.16, 31.61, 22.79], confidence: 2src,
    source: "MUAD upper gain envelope, MIL-STD-1797A / Wood & Hodgkinson (criteria.md s3)"}
  muad.upper_gain.den: {value: [1.0, 27.14, 1.84], confidence: 2src,
    source: "MUAD upper gain envelope, MIL-STD-1797A / Wood & Hodgkinson (criteria.md s3)"}
  muad.lower_gain.num: {value: [0.095, 9.92, 2.15], confidence: 2src,
    source: "MUAD lower gain envelope, MIL-STD-1797A / Wood & Hodgkinson (criteria.md s3)",
    note: "one source has 0.0955 and 4.96: under 0.02 dB"}
  muad.lower_gain.den: {value: [1.0, 11.6, 4.95], confidence: 2src,
    source: "MUAD lower gain envelope, MIL-STD-1797A / Wood & Hodgkinson (criteria.md s3)",
    note: "one source has 0.0955 and 4.96: under 0.02 dB"}
  muad.upper_phase.num: {value: [68.89, 1100.12, -275.22], confidence: 2src,
    source: "MUAD upper phase envelope, MIL-STD-1797A / Wood & Hodgkinson (criteria.md s3)"}
  muad.upper_phase.den: {value: [1.0, 39.94, 9.99], confidence: 2src,
    source: "MUAD upper phase envelope, MIL-STD-1797A / Wood & Hodgkinson (criteria.md s3)"}
  muad.upper_phase.exponent_s: {value: 0.0059, units: s, confidence: unverified,
    source: "MUAD upper phase envelope delay term e^(+0.0059 s) (criteria.md s3)"}
  muad.lower_phase.num: {value: [475.32, 184100.0, 29460.0], confidence: 2src,
    source: "MUAD lower phase envelope, MIL-STD-1797A / Wood & Hodgkinson (criteria.md s3)"}
  muad.lower_phase.den: {value: [1.0, 11.66, 0.039], confidence: 2src,
    source: "MUAD lower phase envelope, MIL-STD-1797A / Wood & Hodgkinson (criteria.md s3)"}
  muad.lower_phase.exponent_s: {value: -0.0072, units: s, confidence: unverified,
    source: "MUAD lower phase envelope delay term e^(-0.0072 s) (criteria.md s3)"}
