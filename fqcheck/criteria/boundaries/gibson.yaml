# Gibson's criteria (criteria.md s5, s6).
set: gibson
title: Gibson dropback and phase rate
boundaries:
  dropback.satisfactory.region:
    value: [[0.0, 1.0], [0.0, 3.0], [0.06, 3.0], [0.3, 1.0]]
    units: "s, -"
    confidence: 1src
    source: "Gibson precision-tracking dropback: satisfactory region in (DB/q_ss, q_m/q_ss) (criteria.md s6)"
  phase_rate.pio.phase_rate:
    value: [null, 100.0]
    units: deg/Hz
    confidence: 1src
    source: "Gibson phase rate at the -180 deg crossover: about 100 deg/Hz is the PIO-prone line (criteria.md s5)"
    note: "100 deg/Hz = tau_p 0.139 s [derived]"
