# MIL-F-8785C roll-mode T_R maxima (criteria.md s7); Level-2 class assignment [unverified].
criterion: roll_mode
cases:
  - {name: A I on 1.0, options: {category: A, aircraft_class: I}, params: {inv_T_R: 1.0}, expect: {level: 1}, values: {T_R: 1.0}}
  - {name: A I just over 1.0, options: {category: A, aircraft_class: I}, params: {inv_T_R: 0.99}, expect: {level: 2, passed: false, unverified: true}}
  - {name: A II on 1.4, options: {category: A, aircraft_class: II}, params: {inv_T_R: 0.7142857142857143}, expect: {level: 1}}
  - {name: A I T_R 2 L3, options: {category: A, aircraft_class: I}, params: {inv_T_R: 0.5}, expect: {level: 3}}
  - {name: B T_R 1.5 L2, options: {category: B}, params: {inv_T_R: 0.6666666666666666}, expect: {level: 2}}
  - {name: B T_R 3.0 L2, options: {category: B}, params: {inv_T_R: 0.3333333333333333}, expect: {level: 2}}
  - {name: on 10 L3, options: {category: B}, params: {inv_T_R: 0.1}, expect: {level: 3}}
  - {name: just over 10 beyond, options: {category: B}, params: {inv_T_R: 0.099}, expect: {level: 4}}
  - {name: divergent roll beyond, options: {category: A}, params: {inv_T_R: -0.5}, expect: {level: 4}}
  - {name: missing, params: {}, expect: {evaluated: false}}
