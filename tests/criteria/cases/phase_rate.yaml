# theta/F = e^(-tau s)/s: phase rate between w_180 and 2 w_180 = 360 tau deg/Hz (= 720 tau_p);
# PIO line 100 deg/Hz (Gibson; no transcription found, tagged unverified, so advisory) ->
# tau 0.2778 s.
criterion: phase_rate
cases:
- name: tau 0.1 -> 36 deg/Hz, advisory
  response:
    num: [1.0]
    den: [1.0, 0.0]
    delay: 0.1
    output: theta
  expect:
    passed: true
    level: null
    margin: 64.0
    advisory: true
    boundary_confidence: unverified
  rel: 0.0001
  values:
    phase_rate_deg_per_hz: 36.0
    local_phase_rate_deg_per_hz: 36.0
    f_180_hz: 2.5
- name: just under 100
  response:
    num: [1.0]
    den: [1.0, 0.0]
    delay: 0.277
    output: theta
  expect:
    passed: true
  values:
    phase_rate_deg_per_hz: 99.72
  rel: 0.0001
- name: 'just over 100: fails but advisory'
  response:
    num: [1.0]
    den: [1.0, 0.0]
    delay: 0.279
    output: theta
  expect:
    passed: false
    advisory: true
    reason_contains: ADVISORY
  values:
    phase_rate_deg_per_hz: 100.44
  rel: 0.0001
- name: just over 100 counts when enforced
  options:
    enforce_unverified: true
  response:
    num: [1.0]
    den: [1.0, 0.0]
    delay: 0.279
    output: theta
  expect:
    passed: false
    advisory: false
- name: no crossing
  response:
    num: [1.0]
    den: [1.0, 0.0]
    delay: 0.0
    output: theta
  expect:
    evaluated: false
    passed: false
- name: no response
  expect:
    evaluated: false
