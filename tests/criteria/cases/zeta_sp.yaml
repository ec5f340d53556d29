# zeta_sp limits of the CAP table (criteria.md s4).
criterion: zeta_sp
cases:
  - {name: A 0.7 L1, options: {category: A}, params: {zeta_sp: 0.7}, expect: {level: 1, passed: true, margin: 0.35}}
  - {name: A on 0.35, options: {category: A}, params: {zeta_sp: 0.35}, expect: {level: 1}}
  - {name: A just below 0.35, options: {category: A}, params: {zeta_sp: 0.3499}, expect: {level: 2, passed: false}}
  - {name: A on 1.30, options: {category: A}, params: {zeta_sp: 1.30}, expect: {level: 1}}
  - {name: A just above 1.30, options: {category: A}, params: {zeta_sp: 1.3001}, expect: {level: 2}}
  - {name: A 2.01 L3, options: {category: A}, params: {zeta_sp: 2.01}, expect: {level: 3}}
  - {name: A 0.149 beyond, options: {category: A}, params: {zeta_sp: 0.149}, expect: {level: 4}}
  - {name: B 0.30 L1, options: {category: B}, params: {zeta_sp: 0.30}, expect: {level: 1}}
  - {name: B 0.299 L2, options: {category: B}, params: {zeta_sp: 0.299}, expect: {level: 2}}
  - {name: C 0.25 L2, options: {category: C}, params: {zeta_sp: 0.25}, expect: {level: 2}}
  - {name: C 0.249 L3, options: {category: C}, params: {zeta_sp: 0.249}, expect: {level: 3}}
  - {name: missing, params: {}, expect: {evaluated: false, passed: false}}
