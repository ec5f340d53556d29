# Bandwidth / phase delay Level regions in the (omega_BW rad/s, tau_p s) plane, Category A
# only: the NASA Dryden toolbox's BandwidthCrit.m (C. Regan 2006), which cites MIL-STD-1797A
# App. A 4.2.1.2 (D) and Hoh and Hodgkinson, "Bandwidth - a criterion for highly augmented
# airplanes", AGARD-CP-333 (1982), and marks its numbers "TODO: Check these values". The
# MIL-STD-1797A figure itself was not found, so these regions are `unverified`: a check on
# them is advisory. No source was found for Category B or C regions nor for the transport
# (Rossitto) boundaries; none are shipped. Supply your own polygons (company criteria) with
# overrides {"bandwidth.C.level_1.region": [[w, tau_p], ...], ...}.
# level_n = the region of Level n or better.
set: bandwidth-dryden
title: Bandwidth criterion Level regions, Category A (NASA Dryden toolbox; unverified)
document: AGARD-CP-333
edition: "1982"
confirmed_by: [Regan]
confidence: unverified
boundaries:
  bandwidth.A.level_1.region:
    value: [[11.2, -1.0], [11.2, 0.0], [8.8, 0.06], [8.16, 0.055], [7.6, 0.05], [7.08, 0.045],
            [6.8, 0.04], [6.6, 0.035], [6.54, 0.03], [6.5, 0.02], [6.5, -1.0]]
    units: "rad/s, s"
    ref: "Hoh and Hodgkinson, Category A Level 1 boundary (as cited by MIL-STD-1797A App. A 4.2.1.2 (D))"
    note: >-
      the source's closed loop (11.2, 0), (8.8, 0.06) ... (6.5, 0.02), (6.5, 0): omega_BW from
      6.5 rad/s, tau_p up to 0.06 s at 8.8 rad/s, closed on the right by the segment to
      (11.2, 0) as the source draws it; extended below tau_p = 0 to -1 s by fqcheck
  bandwidth.A.level_2.region:
    value: [[100.0, -1.0], [100.0, 0.15], [3.4, 0.15], [2.6, 0.14], [2.08, 0.13], [1.76, 0.12],
            [1.40, 0.11], [1.16, 0.10], [1.0, 0.085], [1.0, -1.0]]
    units: "rad/s, s"
    ref: "Hoh and Hodgkinson, Category A Level 2 boundary (as cited by MIL-STD-1797A App. A 4.2.1.2 (D))"
    note: >-
      the source's Level 2 line (1.0, 0), (1.0, 0.085) ... (3.4, 0.15); closed by fqcheck
      along tau_p = 0.15 s to omega_BW = 100 rad/s and below tau_p = 0 (the source's own loop
      closes with the chord (1.0, 0)-(3.4, 0.15), which would leave out points it rates better)
