"""sweepgen: the simulator behind ``examples/generate.py`` (example campaigns and their truth).

How a record is made (details in each campaign README):

1. The pilot: the flight-test card of each record (e.g. the seed's sweep,
   pull-and-release, repeat sweep); a sweep's column force built from half-cycles (trim, two long
   low-frequency cycles with small inputs, then rising frequency with
   period-to-period jitter, amplitude drift, pull/push asymmetry, skewed
   reversals, occasional holds; return to trim) plus a small low-pass hand
   remnant. See :func:`pilot.pilot_sweep` and :func:`pilot.render_half_cycles`.
2. Continuous linear dynamics, simulated at ``INTERNAL_HZ`` (1 kHz) with
   ``scipy.signal.lsim(..., interp=True)``: exact for an input that is
   piecewise linear between the 1 ms samples (first-order hold). Pure delays
   are whole numbers of 1 ms samples, applied as exact shifts.
3. Turbulence: a Dryden vertical gust (MIL-F-8785C form) filtered from white
   noise, entering the airframe as a gust angle of attack on the aerodynamic
   terms (not the kinematic ones), started from its stationary distribution.
4. Sensors: delay, white noise, quantisation, then sampling (every n-th 1 ms
   sample, no anti-alias filter) at 50 Hz (10 Hz for the MD-11 databus).

This package imports numpy, scipy, pyyaml and fqcheck's TransferFunctionModel
only; the truth it documents is computed here, independently of fqcheck.

Modules: ``constants``, ``models`` (feel system, airframe, control system),
``atmosphere`` (Dryden gust), ``pilot`` (sweep plans, timeline), ``simulation``
(lsim, delays), ``sensors``, ``standards`` (the standards' numbers behind the truth Levels,
with their sources), ``truth`` (equivalent fits, bandwidth, rounding),
``records`` (record types and builders, ``Campaign``), ``tables`` (README tables),
``writer`` (CSV, truth.yaml, README.md) and ``campaigns`` (one module per campaign).
"""
