campaign: tifs_glt
title: TIFS GLT model following (example data)
generator: examples/generate.py
records:
  glt_sweeps:
    file: glt_sweeps.csv
    columns:
      time: s
      col_force: lb
      col_pos: in
      q_model: deg/s
      q_tifs: deg/s
    seed: 3100
    sample_hz: 50
    condition:
      config: GLT, approach
      V_tas_mps: 80.0
    feel:
      static_gain_in_per_lb: 0.12
      eq6_K: 30.72
      omega: 16.0
      zeta: 0.6
      delay_s: 0.0
    design:
      K_q: 3.75
      omega_ph: 0.1
      zeta_ph: 0.08
      inv_T_theta1: 0.04
      inv_T_theta2: 0.6
      omega_sp: 1.225
      zeta_sp: 0.7
      tau_s: 0.125
    model_computer:
      omega_sp: 1.22
      zeta_sp: 0.71
      tau_s: 0.125
      recording_async_s: 0.025
      note: implemented short period differs slightly from the design; the q_model channel is recorded
        0.025 s late
    q_model_equivalent:
      K_q: 3.75
      omega_sp: 1.22
      zeta_sp: 0.71
      tau_s: 0.15
      cost: 1.399035607e-28
      expected_seed:
      - 1.22
      - 0.71
      - 0.15
      - 2
    q_tifs_equivalent:
      K_q: 4.813151747
      omega_sp: 1.368267183
      zeta_sp: 0.7980818102
      tau_s: 0.2001066578
      cost: 2.776323807
      expected_seed:
      - 1.36
      - 0.81
      - 0.2
      - 14
    fit_convention: Eq. 4, phugoid and both zeros fixed at the design, K, omega_sp, zeta_sp, tau free;
      seed Eq. 3 cost on the exact response, 0.1-10 rad/s
    model_following:
      T_lead_s: 0.265
      T_lag_s: 0.0587
      omega_a: 11.35
      zeta_a: 1.074
      gain_db_at:
        '1.0': 0.1923162558
        '2.5': 0.9601930439
        '3.5': 1.520737216
        '5.0': 2.154246193
        '6.0': 2.394239973
        '10.0': 2.156218476
      above_muad_upper_gain_rad_s:
      - 3.121010505
      - 7.310805403
    turbulence:
      sigma_w_mps: 0.5
      L_w_m: 533.4
      q_per_alpha_g: M_a s/(s^2 + 1.82 s + 1.69), M_a = -1.5 1/s^2
    sensors:
      col_force:
        noise_sd: 0.15
        lsb: 0.05
        delay_s: 0.0
        offset: 0.0
      col_pos:
        noise_sd: 0.004
        lsb: 0.002
        delay_s: 0.0
        offset: 0.0
      q_model:
        noise_sd: 0.0
        lsb: 0.001
        delay_s: 0.025
        offset: 0.0
      q_tifs:
        noise_sd: 0.06
        lsb: 0.01
        delay_s: 0.0
        offset: 0.0
    events:
    - event: trim
      start_s: 0.0
      end_s: 4.0
    - event: sweep_1
      start_s: 4.0
      end_s: 112.33
      omega_min: 0.3695991357
      omega_max: 12.0
      half_cycles: 55
    - event: trim
      start_s: 112.33
      end_s: 124.33
    - event: sweep_2
      start_s: 124.33
      end_s: 239.354
      omega_min: 0.3695991357
      omega_max: 12.0
      half_cycles: 56
    - event: trim
      start_s: 239.354
      end_s: 245.354
    transfer_functions:
      col_pos/col_force:
        num:
        - 30.72
        den:
        - 1.0
        - 19.2
        - 256.0
        delay_s: 0.0
      q_design/col_pos:
        num:
        - 3.75
        - 2.4
        - 0.09
        - 0.0
        den:
        - 1.0
        - 1.731
        - 1.538065
        - 0.04116
        - 0.01500625
        delay_s: 0.125
      q_model/col_pos (as recorded):
        num:
        - 3.75
        - 2.4
        - 0.09
        - 0.0
        den:
        - 1.0
        - 1.7484
        - 1.5261184
        - 0.0411384
        - 0.014884
        delay_s: 0.15
      q_model/col_pos (model computer):
        num:
        - 3.75
        - 2.4
        - 0.09
        - 0.0
        den:
        - 1.0
        - 1.7484
        - 1.5261184
        - 0.0411384
        - 0.014884
        delay_s: 0.125
      q_tifs/q_model (model computer):
        num:
        - 34.1379625
        - 128.8225
        den:
        - 0.0587
        - 2.43109426
        - 31.94168075
        - 128.8225
        delay_s: 0.0
      q_tifs/col_pos:
        num:
        - 128.0173594
        - 565.015485
        - 312.2464166
        - 11.594025
        - 0.0
        den:
        - 0.0587
        - 2.53372534
        - 36.2817891
        - 188.3818871
        - 274.0809307
        - 197.9486016
        - 5.77497151
        - 1.91739409
        delay_s: 0.125
