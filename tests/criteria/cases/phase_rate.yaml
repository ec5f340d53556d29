# theta/F = e^(-tau s)/s: phase rate between w_180 and 2 w_180 = 360 tau deg/Hz (= 720 tau_p);
# PIO line 100 deg/Hz [1src] -> tau 0.2778 s.
criterion: phase_rate
cases:
  - {name: tau 0.1 -> 36 deg/Hz, response: {num: [1.0], den: [1.0, 0.0], delay: 0.1, output: theta},
     expect: {passed: true, level: null, margin: 64.0}, rel: 1.0e-4,
     values: {phase_rate_deg_per_hz: 36.0, local_phase_rate_deg_per_hz: 36.0, f_180_hz: 2.5}}
  - {name: just under 100, response: {num: [1.0], den: [1.0, 0.0], delay: 0.277, output: theta},
     expect: {passed: true}, values: {phase_rate_deg_per_hz: 99.72}, rel: 1.0e-4}
  - {name: just over 100, response: {num: [1.0], den: [1.0, 0.0], delay: 0.279, output: theta},
     expect: {passed: false}, values: {phase_rate_deg_per_hz: 100.44}, rel: 1.0e-4}
  - {name: no crossing, response: {num: [1.0], den: [1.0, 0.0], delay: 0.0, output: theta},
     expect: {evaluated: false, passed: false}}
  - {name: no response, expect: {evaluated: false}}
