# Neal-Smith: bandwidth frequency and Level regions in the (pilot compensation deg,
# resonance |theta/theta_c|max dB) plane. criteria.md s6: w_BW 3.5 rad/s Cat A [unverified];
# "L1 needs resonance about 3 dB or less over moderate compensation; exact polygons
# [unverified]". The polygons below are a recollection of the chart's shape, flagged, to be
# replaced with your own. No Cat B/C bandwidth is shipped (the reference gives 1.5-2.5 rad/s
# for landing): pass Options(neal_smith_omega_bw=...) or override neal_smith.C.omega_bw.
set: neal-smith-unverified
title: Neal-Smith criterion (UNVERIFIED; replace with your own)
boundaries:
  neal_smith.A.omega_bw:
    value: 3.5
    units: rad/s
    confidence: unverified
    source: "Neal-Smith bandwidth frequency, Cat A (criteria.md s6)"
  neal_smith.level_1.region:
    value: [[-20.0, -10.0], [-20.0, 3.0], [40.0, 3.0], [40.0, -10.0]]
    units: "deg, dB"
    confidence: unverified
    source: "recollection of the Neal-Smith chart (criteria.md s6: exact polygons unverified)"
    note: "resonance <= 3 dB with moderate compensation (-20 to +40 deg): shape recollection only"
  neal_smith.level_2.region:
    value: [[-40.0, -10.0], [-40.0, 9.0], [70.0, 9.0], [70.0, -10.0]]
    units: "deg, dB"
    confidence: unverified
    source: "recollection of the Neal-Smith chart (criteria.md s6: exact polygons unverified)"
    note: "resonance <= 9 dB, compensation -40 to +70 deg: shape recollection only"
