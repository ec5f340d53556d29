# Gibson's criteria: the attitude dropback satisfactory region (Gibson, AGARD-CP-333, 1982;
# reproduced as Hendarko, ICAS 2002-533, Figure 2; MIL-STD-1797A App. A cites it) and the
# phase-rate PIO line.
set: gibson
title: Gibson dropback and phase rate
document: Gibson, AGARD-CP-333
edition: "1982"
boundaries:
  dropback.satisfactory.region:
    value: [[0.0, 1.0], [0.0, 3.0], [0.055, 3.0], [0.3, 1.0]]
    units: "s, -"
    ref: "pitch attitude dropback, satisfactory precision-tracking region in (DB/q_ss, q_m/q_ss)"
    confirmed_by: [TUD, Hendarko]
    confidence: 1src
    note: >-
      q_m/q_ss 1.0-3.0 from both sources; the DB/q_ss corner 0.055 s at q_m/q_ss 3 as read by
      TUD (fqcheck formerly used 0.06, which no source gives)
  phase_rate.pio.phase_rate:
    value: [null, 100.0]
    units: deg/Hz
    ref: "average phase rate between w_180 and 2 w_180: PIO-prone above about 100 deg/Hz"
    confirmed_by: [Raol-Singh]
    confidence: unverified
    note: >-
      no transcription of the 100 deg/Hz line was found; it equals tau_p 0.139 s (720 tau_p),
      consistent with the 0.14 s PIO breakpoint of Raol and Singh Table 10.13
