campaign: 717_certification
title: Boeing 717 original certification sweeps (example data)
generator: examples/generate.py
records:
  climb:
    file: climb.csv
    columns:
      time: s
      col_force: lb
      col_pos: in
      q: deg/s
      theta: deg
      nz: g
      alpha: deg
      V_tas: m/s
    seed: 7100
    sample_hz: 50
    condition:
      config: climb
      configuration: clean, climb power
      altitude_ft: 15000
      V_tas_mps: 150.0
      weight_lb: 110000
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
      K_q: 2.37238077
      omega_ph: 0.09
      zeta_ph: 0.06
      omega_sp: 1.9
      zeta_sp: 0.55
      inv_T_theta1: 0.02190140942
      inv_T_theta2: 0.95
      tau_s: 0.03
      n_alpha_g_per_rad: 14.53095603
      CAP: 0.2484351333
      omega_sp_T_theta2: 2.0
      K_nz: -0.01477777778
      inv_T_nz:
      - -5.895762962
      - -0.0
      - 0.00958002404
      - 6.969419237
      nz_zeros_imag:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
    derivatives:
      X_u: -0.01304789928
      X_alpha: 7.0
      Z_u: -0.1777567484
      Z_alpha: -152.6345552
      M_alpha: -2.516151037
      M_q: -1.0701884
      inv_T_theta1_design: 0.02137495068
      M_delta: 0.04140585556
      Z_delta: 0.1449204944
    end_to_end_q_col_force_equivalent:
      K_q: 0.2524766545
      omega_sp: 1.949578324
      zeta_sp: 0.5694125936
      tau_s: 0.08344857764
      cost: 1.141859539
      convention: seed Eq. 3 (K=0.02, 20 log points, 0.1-10 rad/s) on the exact q/col_force; phugoid and
        1/T_theta1,2 fixed at the airframe values
    bandwidth_theta_col_force:
      omega_180: 4.289935125
      omega_BW_phase: 2.125322773
      omega_BW_gain: 3.08318795
      tau_p_s: 0.06401632722
    bandwidth_theta_col_pos:
      omega_180: 6.442469147
      omega_BW_phase: 2.272702877
      omega_BW_gain: 4.637671681
      tau_p_s: 0.02302446639
    turbulence:
      model: Dryden vertical gust w_g entering as alpha_g = w_g/V
      sigma_w_mps: 0.4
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
        offset: 1.1
      q:
        noise_sd: 0.03
        lsb: 0.005
        delay_s: 0.02
        offset: 0.0
      theta:
        noise_sd: 0.01
        lsb: 0.005
        delay_s: 0.02
        offset: 3.2
      nz:
        noise_sd: 0.003
        lsb: 0.001
        delay_s: 0.0
        offset: 1.0
      alpha:
        noise_sd: 0.05
        lsb: 0.02
        delay_s: 0.0
        offset: 3.2
      V_tas:
        noise_sd: 0.15
        lsb: 0.05
        delay_s: 0.0
        offset: 150.0
    events:
    - event: trim
      start_s: 0.0
      end_s: 4.0
    - event: sweep_1
      start_s: 4.0
      end_s: 116.301
      omega_min: 0.3695991357
      omega_max: 12.0
      half_cycles: 55
    - event: trim
      start_s: 116.301
      end_s: 121.301
    - event: pull_release
      start_s: 121.301
      release_s: 126.601
      end_s: 266.601
      force_lb: 12.0
    - event: sweep_2
      start_s: 266.601
      end_s: 376.28
      omega_min: 0.3695991357
      omega_max: 12.0
      half_cycles: 54
    - event: trim
      start_s: 376.28
      end_s: 382.28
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
        - 2.37238077
        - 2.305720214
        - 0.04936055843
        - 0.0
        den:
        - 1.0
        - 2.1008
        - 3.640672
        - 0.055917
        - 0.029241
        delay_s: 0.03
      theta/col_pos:
        num:
        - 2.37238077
        - 2.305720214
        - 0.04936055843
        den:
        - 1.0
        - 2.1008
        - 3.640672
        - 0.055917
        - 0.029241
        delay_s: 0.03
      alpha/col_pos:
        num:
        - 0.05535555131
        - 2.432343913
        - 0.03172755424
        - 0.02757019952
        den:
        - 1.0
        - 2.1008
        - 3.640672
        - 0.055917
        - 0.029241
        delay_s: 0.03
      nz/col_pos:
        num:
        - -0.01477777778
        - -0.01600782531
        - 0.6070675371
        - 0.005817177755
        - 0.0
        den:
        - 1.0
        - 2.1008
        - 3.640672
        - 0.055917
        - 0.029241
        delay_s: 0.03
      V_tas/col_pos:
        num:
        - 0.006762956407
        - -0.108974107
        - -0.3893450887
        den:
        - 1.0
        - 2.1008
        - 3.640672
        - 0.055917
        - 0.029241
        delay_s: 0.03
      q/col_force:
        num:
        - 98.72899814
        - 95.95485245
        - 2.054189
        - 0.0
        den:
        - 1.0
        - 18.8288
        - 454.9428544
        - 935.2260062
        - 1516.06668
        - 23.75956217
        - 12.16893456
        delay_s: 0.034
      theta/col_force:
        num:
        - 98.72899814
        - 95.95485245
        - 2.054189
        den:
        - 1.0
        - 18.8288
        - 454.9428544
        - 935.2260062
        - 1516.06668
        - 23.75956217
        - 12.16893456
        delay_s: 0.034
      nz/col_force:
        num:
        - -0.614992
        - -0.666181658
        - 25.26372263
        - 0.2420876694
        - 0.0
        den:
        - 1.0
        - 18.8288
        - 454.9428544
        - 935.2260062
        - 1516.06668
        - 23.75956217
        - 12.16893456
        delay_s: 0.034
    notes: original certification, flying-qualities sweeps (0.37-12 rad/s nominal)
    expected_levels:
      category: B
      CAP: 1
      zeta_sp: 1
      equivalent_delay: 1
  cruise:
    file: cruise.csv
    columns:
      time: s
      col_force: lb
      col_pos: in
      q: deg/s
      theta: deg
      nz: g
      alpha: deg
      V_tas: m/s
    seed: 7101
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
      sigma_w_mps: 0.3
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
      V_tas:
        noise_sd: 0.15
        lsb: 0.05
        delay_s: 0.0
        offset: 230.0
    events:
    - event: trim
      start_s: 0.0
      end_s: 4.0
    - event: sweep_1
      start_s: 4.0
      end_s: 115.444
      omega_min: 0.3695991357
      omega_max: 12.0
      half_cycles: 55
    - event: trim
      start_s: 115.444
      end_s: 120.444
    - event: pull_release
      start_s: 120.444
      release_s: 125.744
      end_s: 325.744
      force_lb: 15.0
    - event: sweep_2
      start_s: 325.744
      end_s: 435.914
      omega_min: 0.3695991357
      omega_max: 12.0
      half_cycles: 55
    - event: trim
      start_s: 435.914
      end_s: 441.914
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
    notes: original certification, flying-qualities sweeps (0.37-12 rad/s nominal)
    expected_levels:
      category: B
      CAP: 1
      zeta_sp: 2
      equivalent_delay: 1
  approach:
    file: approach.csv
    columns:
      time: s
      col_force: lb
      col_pos: in
      q: deg/s
      theta: deg
      nz: g
      alpha: deg
      V_tas: m/s
    seed: 7102
    sample_hz: 50
    condition:
      config: approach
      configuration: flaps 18, gear up
      altitude_ft: 6000
      V_tas_mps: 85.0
      weight_lb: 100000
      cg_percent_mac: 22.0
      category: C
    feel:
      static_gain_in_per_lb: 0.1
      eq6_K: 41.616
      omega: 20.4
      zeta: 0.41
      delay_s: 0.004
    airframe_input: col_pos
    airframe:
      K_q: 3.633531648
      omega_ph: 0.16
      zeta_ph: 0.08
      omega_sp: 1.45
      zeta_sp: 0.62
      inv_T_theta1: 0.06546746002
      inv_T_theta2: 0.85
      tau_s: 0.035
      n_alpha_g_per_rad: 7.367449639
      CAP: 0.2853769083
      omega_sp_T_theta2: 1.705882353
      K_nz: -0.02263360246
      inv_T_nz:
      - -4.19265
      - -0.0
      - 0.01583875191
      - 5.071092957
      nz_zeros_imag:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
    derivatives:
      X_u: -0.03919432386
      X_alpha: 5.0
      Z_u: -0.3621409349
      Z_alpha: -78.99205472
      M_alpha: -1.288239471
      M_q: -0.8550873853
      inv_T_theta1_design: 0.06380683213
      M_delta: 0.06341709073
      Z_delta: 0.2219598176
    end_to_end_q_col_force_equivalent:
      K_q: 0.3850746163
      omega_sp: 1.484599502
      zeta_sp: 0.6426041888
      tau_s: 0.08787493099
      cost: 1.249796056
      convention: seed Eq. 3 (K=0.02, 20 log points, 0.1-10 rad/s) on the exact q/col_force; phugoid and
        1/T_theta1,2 fixed at the airframe values
    bandwidth_theta_col_force:
      omega_180: 3.632410793
      omega_BW_phase: 1.584462147
      omega_BW_gain: 2.591194421
      tau_p_s: 0.06548233512
    bandwidth_theta_col_pos:
      omega_180: 5.292353907
      omega_BW_phase: 1.68095063
      omega_BW_gain: 3.787040939
      tau_p_s: 0.02672958855
    turbulence:
      model: Dryden vertical gust w_g entering as alpha_g = w_g/V
      sigma_w_mps: 0.5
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
        offset: 1.1
      q:
        noise_sd: 0.03
        lsb: 0.005
        delay_s: 0.02
        offset: 0.0
      theta:
        noise_sd: 0.01
        lsb: 0.005
        delay_s: 0.02
        offset: 5.5
      nz:
        noise_sd: 0.003
        lsb: 0.001
        delay_s: 0.0
        offset: 1.0
      alpha:
        noise_sd: 0.05
        lsb: 0.02
        delay_s: 0.0
        offset: 5.5
      V_tas:
        noise_sd: 0.15
        lsb: 0.05
        delay_s: 0.0
        offset: 85.0
    events:
    - event: trim
      start_s: 0.0
      end_s: 4.0
    - event: sweep_1
      start_s: 4.0
      end_s: 114.18
      omega_min: 0.3695991357
      omega_max: 12.0
      half_cycles: 55
    - event: trim
      start_s: 114.18
      end_s: 119.18
    - event: pull_release
      start_s: 119.18
      release_s: 124.48
      end_s: 214.48
      force_lb: 9.0
    - event: sweep_2
      start_s: 214.48
      end_s: 328.647
      omega_min: 0.3695991357
      omega_max: 12.0
      half_cycles: 56
    - event: trim
      start_s: 328.647
      end_s: 334.647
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
        - 3.633531648
        - 3.326379989
        - 0.2021963747
        - 0.0
        den:
        - 1.0
        - 1.8236
        - 2.1741288
        - 0.0998528
        - 0.053824
        delay_s: 0.035
      theta/col_pos:
        num:
        - 3.633531648
        - 3.326379989
        - 0.2021963747
        den:
        - 1.0
        - 1.8236
        - 2.1741288
        - 0.0998528
        - 0.053824
        delay_s: 0.035
      alpha/col_pos:
        num:
        - 0.149616009
        - 3.767330508
        - 0.1474281326
        - 0.1518127738
        den:
        - 1.0
        - 1.8236
        - 2.1741288
        - 0.0998528
        - 0.053824
        delay_s: 0.035
      nz/col_pos:
        num:
        - -0.02263360246
        - -0.02024081669
        - 0.4809053056
        - 0.007621927628
        - 0.0
        den:
        - 1.0
        - 1.8236
        - 2.1741288
        - 0.0998528
        - 0.053824
        delay_s: 0.035
      V_tas/col_pos:
        num:
        - 0.01305645986
        - -0.2936593451
        - -0.5449623364
        den:
        - 1.0
        - 1.8236
        - 2.1741288
        - 0.0998528
        - 0.053824
        delay_s: 0.035
      q/col_force:
        num:
        - 151.2130531
        - 138.4306296
        - 8.414604331
        - 0.0
        den:
        - 1.0
        - 18.5516
        - 448.8393096
        - 795.3780554
        - 906.509603
        - 42.45510912
        - 22.39939584
        delay_s: 0.039
      theta/col_force:
        num:
        - 151.2130531
        - 138.4306296
        - 8.414604331
        den:
        - 1.0
        - 18.5516
        - 448.8393096
        - 795.3780554
        - 906.509603
        - 42.45510912
        - 22.39939584
        delay_s: 0.039
      nz/col_force:
        num:
        - -0.94192
        - -0.8423418275
        - 20.0133552
        - 0.3171941402
        - 0.0
        den:
        - 1.0
        - 18.5516
        - 448.8393096
        - 795.3780554
        - 906.509603
        - 42.45510912
        - 22.39939584
        delay_s: 0.039
    notes: original certification, flying-qualities sweeps (0.37-12 rad/s nominal)
    expected_levels:
      category: C
      CAP: 1
      zeta_sp: 1
      equivalent_delay: 1
  landing:
    file: landing.csv
    columns:
      time: s
      col_force: lb
      col_pos: in
      q: deg/s
      theta: deg
      nz: g
      alpha: deg
      V_tas: m/s
    seed: 7103
    sample_hz: 50
    condition:
      config: landing
      configuration: flaps 40, gear down
      altitude_ft: 1500
      V_tas_mps: 72.0
      weight_lb: 98000
      cg_percent_mac: 22.0
      category: C
    feel:
      static_gain_in_per_lb: 0.1
      eq6_K: 41.616
      omega: 20.4
      zeta: 0.41
      delay_s: 0.004
    airframe_input: col_pos
    airframe:
      K_q: 3.601792668
      omega_ph: 0.19
      zeta_ph: 0.1
      omega_sp: 1.2
      zeta_sp: 0.68
      inv_T_theta1: 0.1050148592
      inv_T_theta2: 0.78
      tau_s: 0.1
      n_alpha_g_per_rad: 5.726726252
      CAP: 0.2514525641
      omega_sp_T_theta2: 1.538461538
      K_nz: -0.02243589744
      inv_T_nz:
      - -3.720754219
      - -0.0
      - 0.01698677979
      - 4.517750781
      nz_zeros_imag:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
    derivatives:
      X_u: -0.06614289113
      X_alpha: 4.0
      Z_u: -0.4994825533
      Z_alpha: -61.63319939
      M_alpha: -0.7641193397
      M_q: -0.7478404507
      inv_T_theta1_design: 0.1029930376
      M_delta: 0.06286314103
      Z_delta: 0.2200209936
    end_to_end_q_col_force_equivalent:
      K_q: 0.380763027
      omega_sp: 1.227042628
      zeta_sp: 0.7048301233
      tau_s: 0.1525398945
      cost: 1.314781113
      convention: seed Eq. 3 (K=0.02, 20 log points, 0.1-10 rad/s) on the exact q/col_force; phugoid and
        1/T_theta1,2 fixed at the airframe values
    bandwidth_theta_col_force:
      omega_180: 2.538031347
      omega_BW_phase: 1.180043525
      omega_BW_gain: 1.785665056
      tau_p_s: 0.1141578008
    bandwidth_theta_col_pos:
      omega_180: 2.991247938
      omega_BW_phase: 1.238404515
      omega_BW_gain: 2.12764908
      tau_p_s: 0.07724699035
    turbulence:
      model: Dryden vertical gust w_g entering as alpha_g = w_g/V
      sigma_w_mps: 0.6
      L_w_m: 457.2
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
        offset: 1.1
      q:
        noise_sd: 0.03
        lsb: 0.005
        delay_s: 0.02
        offset: 0.0
      theta:
        noise_sd: 0.01
        lsb: 0.005
        delay_s: 0.02
        offset: 6.5
      nz:
        noise_sd: 0.003
        lsb: 0.001
        delay_s: 0.0
        offset: 1.0
      alpha:
        noise_sd: 0.05
        lsb: 0.02
        delay_s: 0.0
        offset: 6.5
      V_tas:
        noise_sd: 0.15
        lsb: 0.05
        delay_s: 0.0
        offset: 72.0
    events:
    - event: trim
      start_s: 0.0
      end_s: 4.0
    - event: sweep_1
      start_s: 4.0
      end_s: 116.488
      omega_min: 0.3695991357
      omega_max: 12.0
      half_cycles: 55
    - event: trim
      start_s: 116.488
      end_s: 121.488
    - event: pull_release
      start_s: 121.488
      release_s: 126.788
      end_s: 206.788
      force_lb: 8.0
    - event: sweep_2
      start_s: 206.788
      end_s: 321.111
      omega_min: 0.3695991357
      omega_max: 12.0
      half_cycles: 57
    - event: trim
      start_s: 321.111
      end_s: 327.111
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
        - 3.601792668
        - 3.187640031
        - 0.2950285649
        - 0.0
        den:
        - 1.0
        - 1.67
        - 1.538116
        - 0.1136352
        - 0.051984
        delay_s: 0.1
      theta/col_pos:
        num:
        - 3.601792668
        - 3.187640031
        - 0.2950285649
        den:
        - 1.0
        - 1.67
        - 1.538116
        - 0.1136352
        - 0.051984
        delay_s: 0.1
      alpha/col_pos:
        num:
        - 0.1750871436
        - 3.744310686
        - 0.2468935485
        - 0.2450344865
        den:
        - 1.0
        - 1.67
        - 1.538116
        - 0.1136352
        - 0.051984
        delay_s: 0.1
      nz/col_pos:
        num:
        - -0.02243589744
        - -0.01826244677
        - 0.3768311317
        - 0.006406307122
        - 0.0
        den:
        - 1.0
        - 1.67
        - 1.538116
        - 0.1136352
        - 0.051984
        delay_s: 0.1
      V_tas/col_pos:
        num:
        - 0.01222338853
        - -0.3558831134
        - -0.5048155884
        den:
        - 1.0
        - 1.67
        - 1.538116
        - 0.1136352
        - 0.051984
        delay_s: 0.1
      q/col_force:
        num:
        - 149.8922037
        - 132.6568275
        - 12.27790876
        - 0.0
        den:
        - 1.0
        - 18.398
        - 445.633876
        - 720.8304396
        - 642.0552282
        - 48.16001318
        - 21.63366144
        delay_s: 0.104
      theta/col_force:
        num:
        - 149.8922037
        - 132.6568275
        - 12.27790876
        den:
        - 1.0
        - 18.398
        - 445.633876
        - 720.8304396
        - 642.0552282
        - 48.16001318
        - 21.63366144
        delay_s: 0.104
      nz/col_force:
        num:
        - -0.9336923077
        - -0.7600099848
        - 15.68220438
        - 0.2666048772
        - 0.0
        den:
        - 1.0
        - 18.398
        - 445.633876
        - 720.8304396
        - 642.0552282
        - 48.16001318
        - 21.63366144
        delay_s: 0.104
    notes: original certification, flying-qualities sweeps (0.37-12 rad/s nominal)
    expected_levels:
      category: C
      CAP: 1
      zeta_sp: 1
      equivalent_delay: 2
