# tau <= 0.10 / 0.20 / 0.25 s (criteria.md s4, [1src]).
criterion: equivalent_time_delay
cases:
  - {name: 0.05 L1, params: {tau: 0.05}, expect: {level: 1, passed: true, margin: 0.05}}
  - {name: on 0.10, params: {tau: 0.10}, expect: {level: 1}}
  - {name: just above 0.10, params: {tau: 0.1001}, expect: {level: 2, passed: false}}
  - {name: on 0.20, params: {tau: 0.20}, expect: {level: 2}}
  - {name: just above 0.20, params: {tau: 0.2001}, expect: {level: 3}}
  - {name: on 0.25, params: {tau: 0.25}, expect: {level: 3}}
  - {name: just above 0.25, params: {tau: 0.2501}, expect: {level: 4, passed: false}}
  - {name: seed alias T_theta, params: {T_theta: 0.15}, expect: {level: 2}}
  - {name: L2 required, options: {required_level: 2}, params: {tau: 0.15}, expect: {level: 2, passed: true, margin: 0.05}}
  - {name: uncertain near 0.10, params: {tau: [0.095, 0.01]}, expect: {level: 1, level_uncertain: true}}
  - {name: certain, params: {tau: [0.05, 0.01]}, expect: {level: 1, level_uncertain: false}}
  - {name: missing, params: {K: 1.0}, expect: {evaluated: false, reason_contains: tau}}
