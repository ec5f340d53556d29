# Neal-Smith: bandwidth frequency and Level regions in the (pilot compensation deg,
# resonance |theta/theta_c|max dB) plane, from the NASA Dryden toolbox (C. Regan 2006):
# NealSmith.m (w_BW 3.0 rad/s, pilot delay 0.3 s, droop -3 dB by default) and
# NealSmithCrit.m, which draws two sets of Level lines named 'new' (its default) and 'old'
# without a reference and marks them "TODO: Check boundary values". The lines are upper
# limits on the resonance over -30 to +90 deg of compensation; fqcheck closes each into a
# region below it (down to -100 dB). The Level regions are `unverified`: a check on them is
# advisory. Neal and Smith, AFFDL-TR-70-74 (1970), is the original; it was not read.
set: neal-smith-dryden
title: Neal-Smith criterion (NASA Dryden toolbox; Level regions unverified)
document: Neal and Smith, AFFDL-TR-70-74
edition: "1970"
boundaries:
  neal_smith.A.omega_bw:
    value: 3.0
    units: rad/s
    ref: "closed-loop bandwidth frequency, up-and-away tracking"
    confirmed_by: [Regan, Abzug, CR-179654]
    confidence: 2src
    note: >-
      a task choice, not a tabulated limit: the Dryden default and the revised Neal-Smith
      value; NASA-CR-179654 gives 3.0-3.5 rad/s for typical fighters
    alternatives:
      - name: cr-179654-upper
        value: 3.5
        document: NASA-CR-179654
        edition: "1986"
        ref: "Neal-Smith procedure: typical fighter bandwidth 3.0-3.5 rad/s (upper end)"
        confirmed_by: [CR-179654]
        confidence: 1src
  neal_smith.C.omega_bw:
    value: 3.0
    units: rad/s
    document: NASA-CR-179654
    edition: "1986"
    ref: "Neal-Smith procedure: bandwidth frequency suggested for landing"
    confirmed_by: [CR-179654]
    confidence: 1src
    note: NASA-CR-179654 suggests 3.0 rad/s for landing (a landing study used a 0.2 s pilot delay)
  neal_smith.level_1.region:
    value: [[-30.0, -5.0], [-15.0, 3.0], [30.0, 3.0], [45.0, 2.0], [90.0, -17.0], [90.0, -100.0],
            [-30.0, -100.0]]
    units: "deg, dB"
    ref: "Level 1 boundary ('new' set of the Dryden NealSmithCrit.m)"
    confirmed_by: [Regan]
    confidence: unverified
    note: >-
      resonance at most 3 dB only from -15 to +30 deg of compensation, falling to -5 dB at
      -30 deg and through 2 dB at +45 deg to -17 dB at +90 deg
    alternatives:
      - name: dryden-old
        value: [[-30.0, -5.0], [-15.0, 3.0], [15.0, 3.0], [42.5, 1.1666666666666667],
                [90.0, -18.8889], [90.0, -100.0], [-30.0, -100.0]]
        document: Neal and Smith, AFFDL-TR-70-74
        edition: "1970"
        ref: "Level 1 boundary ('old' set of the Dryden NealSmithCrit.m)"
        confirmed_by: [Regan]
        confidence: unverified
  neal_smith.level_2.region:
    value: [[-30.0, 12.1875], [90.0, 5.4375], [90.0, -100.0], [-30.0, -100.0]]
    units: "deg, dB"
    ref: "Level 2 boundary ('new' set of the Dryden NealSmithCrit.m)"
    confirmed_by: [Regan]
    confidence: unverified
    note: a straight line from 12.19 dB at -30 deg (10.5 dB at 0 deg) to 5.44 dB at +90 deg
    alternatives:
      - name: dryden-old
        value: [[-30.0, 11.0], [0.0, 11.0], [90.0, 6.5], [90.0, -100.0], [-30.0, -100.0]]
        document: Neal and Smith, AFFDL-TR-70-74
        edition: "1970"
        ref: "Level 2 boundary ('old' set of the Dryden NealSmithCrit.m)"
        confirmed_by: [Regan]
        confidence: unverified
