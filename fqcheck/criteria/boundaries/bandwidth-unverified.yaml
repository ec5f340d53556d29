# Bandwidth / phase delay Level regions in the (omega_BW rad/s, tau_p s) plane.
# criteria.md s5: NO SET COULD BE VERIFIED (fighter or transport). These are recollections of
# the MIL-STD-1797A fighter shape (rectangles), shipped flagged [unverified] so that a check
# that rests on them says so. Supply your own polygons (company / Rossitto transport criteria)
# with BoundarySet.with_overrides({"bandwidth.A.level_1.region": [[w, tau], ...], ...}).
# level_n = region of Level n or better; omega_BW closed at 100 rad/s and tau_p -1 s (far outside any aircraft, so never the nearest edge).
set: bandwidth-unverified
title: Bandwidth criterion Level regions (UNVERIFIED recollection; replace with your own)
source: "recollection of MIL-STD-1797A bandwidth figure (criteria.md s5: no set verified)"
boundaries:
  bandwidth.A.level_1.region:
    value: [[6.5, -1.0], [6.5, 0.15], [100.0, 0.15], [100.0, -1.0]]
    units: "rad/s, s"
    confidence: unverified
    note: "omega_BW >= 6.5 rad/s, tau_p <= 0.15 s: recollection only"
  bandwidth.A.level_2.region:
    value: [[4.0, -1.0], [4.0, 0.20], [100.0, 0.20], [100.0, -1.0]]
    units: "rad/s, s"
    confidence: unverified
    note: "omega_BW >= 4.0 rad/s, tau_p <= 0.20 s: recollection only"
  bandwidth.C.level_1.region:
    value: [[2.5, -1.0], [2.5, 0.15], [100.0, 0.15], [100.0, -1.0]]
    units: "rad/s, s"
    confidence: unverified
    note: "omega_BW >= 2.5 rad/s, tau_p <= 0.15 s: recollection only"
  bandwidth.C.level_2.region:
    value: [[1.5, -1.0], [1.5, 0.20], [100.0, 0.20], [100.0, -1.0]]
    units: "rad/s, s"
    confidence: unverified
    note: "omega_BW >= 1.5 rad/s, tau_p <= 0.20 s: recollection only"
