# The secondary sources that confirm the shipped boundary numbers, by the ids the boundary
# files use in `confirmed_by`. None of the primary documents (MIL-F-8785C, MIL-STD-1797A)
# could be read in full when these sets were written; every number was checked against
# these public transcriptions and tools instead. `where` says how to find each one without
# this repository. Not a boundary set (the leading underscore keeps it out of
# available_sets()).
sources:
  8785C-T:
    what: >-
      MIL-F-8785C criteria transcribed from the EverySpec PDF with PDF page numbers
      (Table IV p. 13, Figures 1-3 pp. 14-16, Table VI p. 22, Tables VII and VIII p. 23),
      in the AVL Editor's MilF8785cEvaluator and its checks (H. Freire Gil)
    where: "public GitHub repository of the AVL Editor (Scala package com.abajar.avleditor)"
  8785C-V:
    what: >-
      'Verifiers for aero-foundation' research note (checked 2026-10-15), section 3:
      MIL-F-8785C Tables IV, VI, VII, VIII and Figure 1 read from the scanned EverySpec
      PDF, with summaries of NASA-CR-179654 and Hendarko (ICAS 2002)
    where: "public GitHub research note titled 'Verifiers for aero-foundation'"
  1797A-T:
    what: >-
      MIL-STD-1797A Notice 3 transcription with PDF page numbers (Table XXIV p. 522,
      Table XXV p. 538, Table XXVII p. 565, Table XL p. 652, Appendix B p. 829);
      lateral-directional and LOES-cost only
    where: "public GitHub transcription of MIL-STD-1797A Notice 3"
  Regan:
    what: >-
      NASA Dryden handling-qualities toolbox, C. Regan (2006), based on P. Stoliker's
      routines: CapCrit.m, ShortPeriodCrit.m, PitchRespCrit.m, BandwidthCrit.m,
      NealSmith.m, NealSmithCrit.m, LoesBound.m, LoesCost.m. Each cites MIL-STD-1797A
      App. A 4.2.1.2; the files mark their numbers 'TODO: Check these values'
    where: "UASLab/OpenFlightAnalysis @ 78f21d9, Utilities/HandlingQualities/**"
  SIDPAC:
    what: >-
      E. A. Morelli (NASA Langley), SIDPAC milstd.m, 'using the data in MIL-STD 1797A'
      (short-period damping, frequency, omega_sp T_theta2 and delay limits)
    where: "josemiguelbento/UAV-OAT-controlo, RefIdent/SIDPAC/milstd.m"
  TUD:
    what: >-
      TU Delft AE4301 F-16 assignment code: CAP-zeta_sp boxes and the Gibson dropback
      satisfactory patch
    where: "public GitHub course code for TU Delft AE4301 (F-16 model)"
  PyMILF:
    what: "Python class MILF8587C (Portuguese comments) encoding MIL-F-8785C Tables VI-VIII"
    where: "public GitHub file defining class MILF8587C"
  CR-179654:
    what: >-
      Peahl, Kolkailah and Sandlin, A Survey of Handling Qualities Criteria and Their
      Applications to High Performance Aircraft, NASA-CR-179654 (1986): Neal-Smith,
      bandwidth and equivalent-system procedures (read through 8785C-V)
    where: "NTRS 19860021266"
  Hendarko:
    what: >-
      Hendarko, Development of a Handling Qualities Evaluation Toolbox on the Basis of
      Gibson Criteria, ICAS 2002 paper 533 (dropback, q_m/q_ss 1.0-3.0; read through 8785C-V)
    where: "ICAS archive, ICAS2002/PAPERS/533.PDF"
  Abzug:
    what: >-
      Abzug and Larrabee, Airplane Stability and Control, the Neal-Smith approach
      (pilot delay 0.3 s; revised Neal-Smith bandwidth 3.0 rad/s)
    where: "reproduced at heli-air.net, 2016/02/25/neal-smith-approach"
  Raol-Singh:
    what: >-
      Raol and Singh, Flight Mechanics Modeling and Analysis, 'Lateral PIO criteria',
      Table 10.13 (tau_p 0.14 s and 0.2 s PIO breakpoints)
    where: "reproduced at heli-air.net"
  GJB2874:
    what: "GJB 2874-97, Table A21 (roll-axis equivalent time delay 0.10 / 0.20 / 0.25 s)"
    where: "Chinese-language notes on GJB 2874-97"
  TM-2000-209020:
    what: >-
      Cox and Marshall, Longitudinal Handling Qualities of the Tu-144LL Airplane and
      Comparisons With Other Large, Supersonic Aircraft, NASA/TM-2000-209020 (Dryden, May
      2000): applies the omega_sp T_theta2 criterion to the Tu-144LL (its boundary values
      were not read)
    where: "NTRS 20000052206"
