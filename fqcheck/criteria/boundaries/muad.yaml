# MUAD envelopes (maximum unnoticeable added dynamics; Wood and Hodgkinson) on the HOS/LOES
# mismatch, MIL-STD-1797A App. A, as coded in the NASA Dryden toolbox's LoesBound.m.
# Polynomials in s, highest power first; only the gain of the gain envelopes and the phase
# of the phase envelopes are used. The toolbox has no delay term on the phase envelopes:
# the e^(+0.0059 s) and e^(-0.0072 s) factors fqcheck used to ship are in no source found
# and are gone (3.4 deg narrower on top and 4.1 deg below at 10 rad/s without them). A
# company set may add them back as muad.upper_phase.exponent_s / muad.lower_phase.exponent_s
# (c in the factor e^(c s)).
set: muad
title: MUAD envelopes (maximum unnoticeable added dynamics)
document: MIL-STD-1797A
edition: 30 Jan 1990 with Notice 3, 2004
confirmed_by: [Regan]
confidence: 1src
boundaries:
  muad.upper_gain.num: {value: [3.16, 31.61, 22.79], ref: "App. A, MUAD upper gain envelope"}
  muad.upper_gain.den: {value: [1.0, 27.14, 1.84], ref: "App. A, MUAD upper gain envelope"}
  muad.lower_gain.num: {value: [0.095, 9.92, 2.15], ref: "App. A, MUAD lower gain envelope",
    note: "a variant with 0.0955 and 4.96 differs by at most 0.017 dB (at 0.1 rad/s)"}
  muad.lower_gain.den: {value: [1.0, 11.6, 4.95], ref: "App. A, MUAD lower gain envelope",
    note: "a variant with 0.0955 and 4.96 differs by at most 0.017 dB (at 0.1 rad/s)"}
  muad.upper_phase.num: {value: [68.89, 1100.12, -275.22], ref: "App. A, MUAD upper phase envelope"}
  muad.upper_phase.den: {value: [1.0, 39.94, 9.99], ref: "App. A, MUAD upper phase envelope"}
  muad.lower_phase.num: {value: [475.32, 184100.0, 29460.0], ref: "App. A, MUAD lower phase envelope"}
  muad.lower_phase.den: {value: [1.0, 11.66, 0.039], ref: "App. A, MUAD lower phase envelope"}
