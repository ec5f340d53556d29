# omega_sp floors (criteria.md s4): Cat A 1.0 / 0.6 [2src]; Cat C Class III 0.7 / 0.4 [unverified].
criterion: omega_sp
cases:
  - {name: A 2.0 L1, options: {category: A}, params: {omega_sp: 2.0}, expect: {level: 1, margin: 1.0}}
  - {name: A on 1.0, options: {category: A}, params: {omega_sp: 1.0}, expect: {level: 1}}
  - {name: A just below 1.0, options: {category: A}, params: {omega_sp: 0.999}, expect: {level: 2, passed: false}}
  - {name: A on 0.6, options: {category: A}, params: {omega_sp: 0.6}, expect: {level: 2}}
  - {name: A just below 0.6, options: {category: A}, params: {omega_sp: 0.599}, expect: {level: 3}}
  - {name: C III on 0.7 is unverified, options: {category: C, aircraft_class: III}, params: {omega_sp: 0.7},
     expect: {level: 1, unverified: true}}
  - {name: C III 0.69 L2, options: {category: C, aircraft_class: III}, params: {omega_sp: 0.69}, expect: {level: 2}}
  - {name: C III 0.39 L3, options: {category: C, aircraft_class: III}, params: {omega_sp: 0.39}, expect: {level: 3}}
  - {name: B has no floors, options: {category: B}, params: {omega_sp: 2.0}, expect: {evaluated: false, reason_contains: Category B}}
  - {name: C class I has no floors, options: {category: C, aircraft_class: I}, params: {omega_sp: 2.0}, expect: {evaluated: false}}
