"""The smallest campaign that runs every stage fast: the seed's SIMONA column (Eq. 6,
omega 20.4 rad/s, zeta 0.41, 10 ms delay) as an analytic model dataset."""


def model_spec(title: str) -> str:
    return f"""\
fqcheck: 1
title: {title}
datasets:
  col:
    model: {{num: [41.616], den: [1, 16.728, 416.16], delay: 0.01}}
    condition: {{config: cruise, V_tas_mps: 230}}
responses:
  col: {{dataset: col}}
fits:
  col: {{response: col, form: second_order, range: [0.3, 30]}}
checks:
  - {{criterion: muad, fit: col}}
  - {{criterion: equivalent_time_delay, fit: col}}
"""
