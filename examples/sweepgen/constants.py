"""Physical constants and the generator's fixed grids and number formats."""

import math

G = 9.80665  # m/s^2
FT = 0.3048  # m per ft
LB_PER_KG = 2.20462
DEG = 180.0 / math.pi
INTERNAL_HZ = 1000
SIG_DIGITS = 6
