campaign: 717_quick_look
title: Boeing 717 quick look at a short, clipped sweep (example data)
generator: examples/generate.py
records:
  cruise_short:
    file: cruise_short.csv
    columns:
      time: s
      col_force: lb
      col_pos: in
      q: deg/s
      theta: deg
      nz: g
      alpha: deg
    seed: 7300
    sample_hz: 50
    condition:
      config: cruise
      configuration: clean, cruise
      altitude_ft: 31000
      V_tas_mps: 230.0
      weight_lb: 105000
      cg_percent_mac: 22.0
      category: B
    feel:
      static_gain_in_per_lb: 0.1
      eq6_K: 41.616
      omega: 20.4
      zeta: 0.41
      delay_s: 0.004
    airframe_input: col_pos
    airframe:
      K_q: 1.809596316
      omega_ph: 0.055
      zeta_ph: 0.04
      omega_sp: 2.0
      zeta_sp: 0.27
      inv_T_theta1: 0.008686821639
      inv_T_theta2: 0.72
      tau_s: 0.03
      n_alpha_g_per_rad: 16.88650049
      CAP: 0.2368756039
      omega_sp_T_theta2: 2.777777778
      K_nz: -0.01127214171
      inv_T_nz:
      - -6.748023108
      - -0.0
      - 0.004203824945
      - 7.047234778
      nz_zeros_imag:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
    derivatives:
      X_u: -0.005021591298
      X_alpha: 8.0
      Z_u: -0.075341116
      Z_alpha: -179.6264363
      M_alpha: -3.766695227
      M_q: -0.2983939032
      inv_T_theta1_design: 0.008413591318
      M_delta: 0.03158341385
      Z_delta: 0.1105419485
    end_to_end_q_col_force_equivalent:
      K_q: 0.188804097
      omega_sp: 2.028394668
      zeta_sp: 0.277265757
      tau_s: 0.08147909139
      cost: 1.626022538
      convention: seed Eq. 3 (K=0.02, 20 log points, 0.1-10 rad/s) on the exact q/col_force; phugoid and
        1/T_theta1,2 fixed at the airframe values
    bandwidth_theta_col_force:
      omega_180: 3.349983384
      omega_BW_phase: 2.17503012
      omega_BW_gain: 2.630873703
      tau_p_s: 0.06768434561
    bandwidth_theta_col_pos:
      omega_180: 4.454179886
      omega_BW_phase: 2.24544667
      omega_BW_gain: 3.394689054
      tau_p_s: 0.02485090446
    turbulence:
      model: Dryden vertical gust w_g entering as alpha_g = w_g/V
      sigma_w_mps: 1.8
      L_w_m: 533.4
    pilot_remnant:
      sd_lb: 0.25
      omega: 12.0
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
        offset: 0.6
      q:
        noise_sd: 0.03
        lsb: 0.005
        delay_s: 0.02
        offset: 0.0
      theta:
        noise_sd: 0.01
        lsb: 0.005
        delay_s: 0.02
        offset: 2.4
      nz:
        noise_sd: 0.003
        lsb: 0.001
        delay_s: 0.0
        offset: 1.0
      alpha:
        noise_sd: 0.05
        lsb: 0.02
        delay_s: 0.0
        offset: 2.4
    events:
    - event: trim
      start_s: 0.0
      end_s: 3.0
    - event: sweep_1
      start_s: 3.0
      end_s: 60.94
      omega_min: 0.5235987756
      omega_max: 10.0
      half_cycles: 30
    - event: trim
      start_s: 60.94
      end_s: 63.94
    transfer_functions:
      col_pos/col_force:
        num:
        - 41.616
        den:
        - 1.0
        - 16.728
        - 416.16
        delay_s: 0.004
      q/col_pos:
        num:
        - 1.809596316
        - 1.318628988
        - 0.01131814111
        - 0.0
        den:
        - 1.0
        - 1.0844
        - 4.007777
        - 0.020867
        - 0.0121
        delay_s: 0.03
      theta/col_pos:
        num:
        - 1.809596316
        - 1.318628988
        - 0.01131814111
        den:
        - 1.0
        - 1.0844
        - 4.007777
        - 0.020867
        - 0.0121
        delay_s: 0.03
      alpha/col_pos:
        num:
        - 0.02753733525
        - 1.81795157
        - 0.009128315393
        - 0.005813083911
        den:
        - 1.0
        - 1.0844
        - 4.007777
        - 0.020867
        - 0.0121
        delay_s: 0.03
      nz/col_pos:
        num:
        - -0.01127214171
        - -0.00342014245
        - 0.5360314285
        - 0.002253441894
        - 0.0
        den:
        - 1.0
        - 1.0844
        - 4.007777
        - 0.020867
        - 0.0121
        delay_s: 0.03
      V_tas/col_pos:
        num:
        - 0.003844937338
        - -0.05591286877
        - -0.2241390121
        den:
        - 1.0
        - 1.0844
        - 4.007777
        - 0.020867
        - 0.0121
        delay_s: 0.03
      q/col_force:
        num:
        - 75.30816029
        - 54.87606397
        - 0.4710157606
        - 0.0
        den:
        - 1.0
        - 17.8124
        - 438.3076202
        - 518.3468647
        - 1668.237639
        - 8.88641952
        - 5.035536
        delay_s: 0.034
      theta/col_force:
        num:
        - 75.30816029
        - 54.87606397
        - 0.4710157606
        den:
        - 1.0
        - 17.8124
        - 438.3076202
        - 518.3468647
        - 1668.237639
        - 8.88641952
        - 5.035536
        delay_s: 0.034
      nz/col_force:
        num:
        - -0.4691014493
        - -0.1423326482
        - 22.30748393
        - 0.09377923786
        - 0.0
        den:
        - 1.0
        - 17.8124
        - 438.3076202
        - 518.3468647
        - 1668.237639
        - 8.88641952
        - 5.035536
        delay_s: 0.034
    notes: one short sweep in moderate turbulence; col_force transducer range +/- 16 lb
