campaign: 717_column
title: Boeing 717 control column redesign (example data)
generator: examples/generate.py
records:
  orig_climb:
    file: orig_climb.csv
    columns:
      time: s
      col_force: lb
      col_pos: in
      q: deg/s
      theta: deg
      nz: g
      alpha: deg
    seed: 7170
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
    events:
    - event: trim
      start_s: 0.0
      end_s: 4.0
    - event: sweep_1
      start_s: 4.0
      end_s: 120.953
      omega_min: 0.3695991357
      omega_max: 38.0
      half_cycles: 90
    - event: trim
      start_s: 120.953
      end_s: 125.953
    - event: pull_release
      start_s: 125.953
      release_s: 131.253
      end_s: 271.253
      force_lb: 12.0
    - event: sweep_2
      start_s: 271.253
      end_s: 388.856
      omega_min: 0.3695991357
      omega_max: 38.0
      half_cycles: 91
    - event: trim
      start_s: 388.856
      end_s: 394.856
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
    notes: original column, original-certification aircraft
  new_climb:
    file: new_climb.csv
    columns:
      time: s
      col_force: lb
      col_pos: in
      q: deg/s
      theta: deg
      nz: g
      alpha: deg
    seed: 7171
    sample_hz: 50
    condition:
      config: climb
      configuration: clean, climb power
      altitude_ft: 15000
      V_tas_mps: 152.0
      weight_lb: 106500
      cg_percent_mac: 26.0
      category: B
    feel:
      static_gain_in_per_lb: 0.097
      eq6_K: 38.02788
      omega: 19.8
      zeta: 0.43
      delay_s: 0.004
    airframe_input: col_pos
    airframe:
      K_q: 2.353109955
      omega_ph: 0.09
      zeta_ph: 0.06
      omega_sp: 1.8715
      zeta_sp: 0.56
      inv_T_theta1: 0.02216602575
      inv_T_theta2: 0.93575
      tau_s: 0.03
      n_alpha_g_per_rad: 14.50383158
      CAP: 0.2414887562
      omega_sp_T_theta2: 2.0
      K_nz: -0.0146577381
      inv_T_nz:
      - -5.880393572
      - -0.0
      - 0.009461245375
      - 6.97758415
      nz_zeros_imag:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
    derivatives:
      X_u: -0.013035396
      X_alpha: 7.0
      Z_u: -0.182942106
      Z_alpha: -152.0346828
      M_alpha: -2.40366489
      M_q: -1.093616427
      inv_T_theta1_design: 0.0216447441
      M_delta: 0.04106951637
      Z_delta: 0.1437433073
    end_to_end_q_col_force_equivalent:
      K_q: 0.2429708536
      omega_sp: 1.920877284
      zeta_sp: 0.5799690842
      tau_s: 0.08726295626
      cost: 1.085254801
      convention: seed Eq. 3 (K=0.02, 20 log points, 0.1-10 rad/s) on the exact q/col_force; phugoid and
        1/T_theta1,2 fixed at the airframe values
    bandwidth_theta_col_force:
      omega_180: 4.218330011
      omega_BW_phase: 2.091835769
      omega_BW_gain: 3.024823232
      tau_p_s: 0.06684946944
    bandwidth_theta_col_pos:
      omega_180: 6.475289524
      omega_BW_phase: 2.248798318
      omega_BW_gain: 4.654789007
      tau_p_s: 0.02298586593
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
        delay_s: 0.012
        offset: 0.0
      theta:
        noise_sd: 0.01
        lsb: 0.005
        delay_s: 0.012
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
    events:
    - event: trim
      start_s: 0.0
      end_s: 4.0
    - event: sweep_1
      start_s: 4.0
      end_s: 118.626
      omega_min: 0.3695991357
      omega_max: 38.0
      half_cycles: 88
    - event: trim
      start_s: 118.626
      end_s: 123.626
    - event: pull_release
      start_s: 123.626
      release_s: 128.926
      end_s: 268.926
      force_lb: 11.8
    - event: sweep_2
      start_s: 268.926
      end_s: 388.557
      omega_min: 0.3695991357
      omega_max: 38.0
      half_cycles: 93
    - event: trim
      start_s: 388.557
      end_s: 394.557
    transfer_functions:
      col_pos/col_force:
        num:
        - 38.02788
        den:
        - 1.0
        - 17.028
        - 392.04
        delay_s: 0.004
      q/col_pos:
        num:
        - 2.353109955
        - 2.254081736
        - 0.04880787393
        - 0.0
        den:
        - 1.0
        - 2.10688
        - 3.533249914
        - 0.0548053803
        - 0.02837034923
        delay_s: 0.03
      theta/col_pos:
        num:
        - 2.353109955
        - 2.254081736
        - 0.04880787393
        den:
        - 1.0
        - 2.10688
        - 3.533249914
        - 0.0548053803
        - 0.02837034923
        delay_s: 0.03
      alpha/col_pos:
        num:
        - 0.0541834529
        - 2.413072172
        - 0.0314461444
        - 0.02777365158
        den:
        - 1.0
        - 2.10688
        - 3.533249914
        - 0.0548053803
        - 0.02837034923
        delay_s: 0.03
      nz/col_pos:
        num:
        - -0.0146577381
        - -0.01622101259
        - 0.6012686279
        - 0.005690189637
        - 0.0
        den:
        - 1.0
        - 2.10688
        - 3.533249914
        - 0.0548053803
        - 0.02837034923
        delay_s: 0.03
      V_tas/col_pos:
        num:
        - 0.006619757573
        - -0.1080282825
        - -0.3805548053
        den:
        - 1.0
        - 2.10688
        - 3.533249914
        - 0.0548053803
        - 0.02837034923
        delay_s: 0.03
      q/col_force:
        num:
        - 89.48378298
        - 85.71794976
        - 1.856059973
        - 0.0
        den:
        - 1.0
        - 19.13488
        - 431.4492026
        - 886.2002201
        - 1386.136893
        - 21.9689916
        - 11.12231171
        delay_s: 0.034
      theta/col_force:
        num:
        - 89.48378298
        - 85.71794976
        - 1.856059973
        den:
        - 1.0
        - 19.13488
        - 431.4492026
        - 886.2002201
        - 1386.136893
        - 21.9689916
        - 11.12231171
        delay_s: 0.034
      nz/col_force:
        num:
        - -0.5574027054
        - -0.6168507203
        - 22.86497123
        - 0.2163858487
        - 0.0
        den:
        - 1.0
        - 19.13488
        - 431.4492026
        - 886.2002201
        - 1386.136893
        - 21.9689916
        - 11.12231171
        delay_s: 0.034
    notes: redesigned column, pre-delivery production aircraft
  orig_cruise:
    file: orig_cruise.csv
    columns:
      time: s
      col_force: lb
      col_pos: in
      q: deg/s
      theta: deg
      nz: g
      alpha: deg
    seed: 7180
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
    events:
    - event: trim
      start_s: 0.0
      end_s: 4.0
    - event: sweep_1
      start_s: 4.0
      end_s: 123.697
      omega_min: 0.3695991357
      omega_max: 38.0
      half_cycles: 95
    - event: trim
      start_s: 123.697
      end_s: 128.697
    - event: pull_release
      start_s: 128.697
      release_s: 133.997
      end_s: 333.997
      force_lb: 15.0
    - event: sweep_2
      start_s: 333.997
      end_s: 452.724
      omega_min: 0.3695991357
      omega_max: 38.0
      half_cycles: 90
    - event: trim
      start_s: 452.724
      end_s: 458.724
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
    notes: original column, original-certification aircraft
  new_cruise:
    file: new_cruise.csv
    columns:
      time: s
      col_force: lb
      col_pos: in
      q: deg/s
      theta: deg
      nz: g
      alpha: deg
    seed: 7181
    sample_hz: 50
    condition:
      config: cruise
      configuration: clean, cruise
      altitude_ft: 31000
      V_tas_mps: 232.0
      weight_lb: 101500
      cg_percent_mac: 26.0
      category: B
    feel:
      static_gain_in_per_lb: 0.097
      eq6_K: 38.02788
      omega: 19.8
      zeta: 0.43
      delay_s: 0.004
    airframe_input: col_pos
    airframe:
      K_q: 1.80314939
      omega_ph: 0.055
      zeta_ph: 0.04
      omega_sp: 1.97
      zeta_sp: 0.28
      inv_T_theta1: 0.008785598993
      inv_T_theta2: 0.7092
      tau_s: 0.03
      n_alpha_g_per_rad: 16.77783953
      CAP: 0.2313110692
      omega_sp_T_theta2: 2.777777778
      K_nz: -0.01123198321
      inv_T_nz:
      - -6.70862718
      - -0.0
      - 0.004195023712
      - 7.044414267
      nz_zeros_imag:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
    derivatives:
      X_u: -0.005032190732
      X_alpha: 8.0
      Z_u: -0.0766478489
      Z_alpha: -178.0873503
      M_alpha: -3.623474169
      M_q: -0.33494992
      inv_T_theta1_design: 0.008513966009
      M_delta: 0.03147089377
      Z_delta: 0.1101481282
    end_to_end_q_col_force_equivalent:
      K_q: 0.1825793927
      omega_sp: 1.998844583
      zeta_sp: 0.2876819464
      tau_s: 0.0853236813
      cost: 1.560399241
      convention: seed Eq. 3 (K=0.02, 20 log points, 0.1-10 rad/s) on the exact q/col_force; phugoid and
        1/T_theta1,2 fixed at the airframe values
    bandwidth_theta_col_force:
      omega_180: 3.327098266
      omega_BW_phase: 2.146160247
      omega_BW_gain: 2.60195631
      tau_p_s: 0.07037111448
    bandwidth_theta_col_pos:
      omega_180: 4.525266979
      omega_BW_phase: 2.222726136
      omega_BW_gain: 3.43241665
      tau_p_s: 0.024630609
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
        delay_s: 0.012
        offset: 0.0
      theta:
        noise_sd: 0.01
        lsb: 0.005
        delay_s: 0.012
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
      end_s: 4.0
    - event: sweep_1
      start_s: 4.0
      end_s: 119.602
      omega_min: 0.3695991357
      omega_max: 38.0
      half_cycles: 89
    - event: trim
      start_s: 119.602
      end_s: 124.602
    - event: pull_release
      start_s: 124.602
      release_s: 129.902
      end_s: 329.902
      force_lb: 14.7
    - event: sweep_2
      start_s: 329.902
      end_s: 444.877
      omega_min: 0.3695991357
      omega_max: 38.0
      half_cycles: 90
    - event: trim
      start_s: 444.877
      end_s: 450.877
    transfer_functions:
      col_pos/col_force:
        num:
        - 38.02788
        den:
        - 1.0
        - 17.028
        - 392.04
        delay_s: 0.004
      q/col_pos:
        num:
        - 1.80314939
        - 1.294635295
        - 0.01123496731
        - 0.0
        den:
        - 1.0
        - 1.1076
        - 3.88877908
        - 0.02041314
        - 0.0117397225
        delay_s: 0.03
      theta/col_pos:
        num:
        - 1.80314939
        - 1.294635295
        - 0.01123496731
        den:
        - 1.0
        - 1.1076
        - 3.88877908
        - 0.02041314
        - 0.0117397225
        delay_s: 0.03
      alpha/col_pos:
        num:
        - 0.02720268477
        - 1.812397817
        - 0.009119642644
        - 0.005842037913
        den:
        - 1.0
        - 1.1076
        - 3.88877908
        - 0.02041314
        - 0.0117397225
        delay_s: 0.03
      nz/col_pos:
        num:
        - -0.01123198321
        - -0.003818673361
        - 0.5307891612
        - 0.00222673949
        - 0.0
        den:
        - 1.0
        - 1.1076
        - 3.88877908
        - 0.02041314
        - 0.0117397225
        delay_s: 0.03
      V_tas/col_pos:
        num:
        - 0.003798211317
        - -0.05558467965
        - -0.2200345615
        den:
        - 1.0
        - 1.1076
        - 3.88877908
        - 0.02041314
        - 0.0117397225
        delay_s: 0.03
      q/col_force:
        num:
        - 68.56994864
        - 49.23223565
        - 0.4272419885
        - 0.0
        den:
        - 1.0
        - 18.1356
        - 414.7889919
        - 500.4620473
        - 1524.916285
        - 8.2026714
        - 4.602440809
        delay_s: 0.034
      theta/col_force:
        num:
        - 68.56994864
        - 49.23223565
        - 0.4272419885
        den:
        - 1.0
        - 18.1356
        - 414.7889919
        - 500.4620473
        - 1524.916285
        - 8.2026714
        - 4.602440809
        delay_s: 0.034
      nz/col_force:
        num:
        - -0.4271285099
        - -0.1452160523
        - 20.18478653
        - 0.08467818212
        - 0.0
        den:
        - 1.0
        - 18.1356
        - 414.7889919
        - 500.4620473
        - 1524.916285
        - 8.2026714
        - 4.602440809
        delay_s: 0.034
    notes: redesigned column, pre-delivery production aircraft
  orig_approach:
    file: orig_approach.csv
    columns:
      time: s
      col_force: lb
      col_pos: in
      q: deg/s
      theta: deg
      nz: g
      alpha: deg
    seed: 7190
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
    events:
    - event: trim
      start_s: 0.0
      end_s: 4.0
    - event: sweep_1
      start_s: 4.0
      end_s: 116.294
      omega_min: 0.3695991357
      omega_max: 38.0
      half_cycles: 89
    - event: trim
      start_s: 116.294
      end_s: 121.294
    - event: pull_release
      start_s: 121.294
      release_s: 126.594
      end_s: 216.594
      force_lb: 9.0
    - event: sweep_2
      start_s: 216.594
      end_s: 334.223
      omega_min: 0.3695991357
      omega_max: 38.0
      half_cycles: 93
    - event: trim
      start_s: 334.223
      end_s: 340.223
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
    notes: original column, original-certification aircraft
  new_approach:
    file: new_approach.csv
    columns:
      time: s
      col_force: lb
      col_pos: in
      q: deg/s
      theta: deg
      nz: g
      alpha: deg
    seed: 7191
    sample_hz: 50
    condition:
      config: approach
      configuration: flaps 18, gear up
      altitude_ft: 6000
      V_tas_mps: 87.0
      weight_lb: 96500
      cg_percent_mac: 26.0
      category: C
    feel:
      static_gain_in_per_lb: 0.097
      eq6_K: 38.02788
      omega: 19.8
      zeta: 0.43
      delay_s: 0.004
    airframe_input: col_pos
    airframe:
      K_q: 3.568114441
      omega_ph: 0.16
      zeta_ph: 0.08
      omega_sp: 1.42825
      zeta_sp: 0.63
      inv_T_theta1: 0.06655123093
      inv_T_theta2: 0.83725
      tau_s: 0.035
      n_alpha_g_per_rad: 7.427689374
      CAP: 0.2746342718
      omega_sp_T_theta2: 1.705882353
      K_nz: -0.02222611267
      inv_T_nz:
      - -4.206913345
      - -0.0
      - 0.01506373081
      - 5.103316642
      nz_zeros_imag:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
    derivatives:
      X_u: -0.0392628933
      X_alpha: 5.0
      Z_u: -0.3788979037
      Z_alpha: -79.49433359
      M_alpha: -1.222713776
      M_q: -0.8722041344
      inv_T_theta1_design: 0.06491730898
      M_delta: 0.06227534508
      Z_delta: 0.2179637078
    end_to_end_q_col_force_equivalent:
      K_q: 0.3668413224
      omega_sp: 1.462626407
      zeta_sp: 0.6531622746
      tau_s: 0.09168017663
      cost: 1.195676609
      convention: seed Eq. 3 (K=0.02, 20 log points, 0.1-10 rad/s) on the exact q/col_force; phugoid and
        1/T_theta1,2 fixed at the airframe values
    bandwidth_theta_col_force:
      omega_180: 3.572943384
      omega_BW_phase: 1.558162636
      omega_BW_gain: 2.543899793
      tau_p_s: 0.06818630287
    bandwidth_theta_col_pos:
      omega_180: 5.314405601
      omega_BW_phase: 1.660737742
      omega_BW_gain: 3.798393902
      tau_p_s: 0.02669176385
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
        delay_s: 0.012
        offset: 0.0
      theta:
        noise_sd: 0.01
        lsb: 0.005
        delay_s: 0.012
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
    events:
    - event: trim
      start_s: 0.0
      end_s: 4.0
    - event: sweep_1
      start_s: 4.0
      end_s: 119.25
      omega_min: 0.3695991357
      omega_max: 38.0
      half_cycles: 89
    - event: trim
      start_s: 119.25
      end_s: 124.25
    - event: pull_release
      start_s: 124.25
      release_s: 129.55
      end_s: 219.55
      force_lb: 8.8
    - event: sweep_2
      start_s: 219.55
      end_s: 335.266
      omega_min: 0.3695991357
      omega_max: 38.0
      half_cycles: 90
    - event: trim
      start_s: 335.266
      end_s: 341.266
    transfer_functions:
      col_pos/col_force:
        num:
        - 38.02788
        den:
        - 1.0
        - 17.028
        - 392.04
        delay_s: 0.004
      q/col_pos:
        num:
        - 3.568114441
        - 3.224866224
        - 0.1988154012
        - 0.0
        den:
        - 1.0
        - 1.825195
        - 2.111567694
        - 0.0982910224
        - 0.0522213904
        delay_s: 0.035
      theta/col_pos:
        num:
        - 3.568114441
        - 3.224866224
        - 0.1988154012
        den:
        - 1.0
        - 1.825195
        - 2.111567694
        - 0.0982910224
        - 0.0522213904
        delay_s: 0.035
      alpha/col_pos:
        num:
        - 0.1435448338
        - 3.698950824
        - 0.1450102264
        - 0.1523920813
        den:
        - 1.0
        - 1.825195
        - 2.111567694
        - 0.0982910224
        - 0.0522213904
        delay_s: 0.035
      nz/col_pos:
        num:
        - -0.02222611267
        - -0.02025836885
        - 0.4768769768
        - 0.007188067382
        - 0.0
        den:
        - 1.0
        - 1.825195
        - 2.111567694
        - 0.0982910224
        - 0.0522213904
        delay_s: 0.035
      V_tas/col_pos:
        num:
        - 0.01252664987
        - -0.2884099916
        - -0.5279843806
        den:
        - 1.0
        - 1.825195
        - 2.111567694
        - 0.0982910224
        - 0.0522213904
        delay_s: 0.035
      q/col_force:
        num:
        - 135.6878278
        - 122.6348258
        - 7.56052822
        - 0.0
        den:
        - 1.0
        - 18.853195
        - 425.2309882
        - 751.6035135
        - 829.5449199
        - 39.42323826
        - 20.47287389
        delay_s: 0.039
      theta/col_force:
        num:
        - 135.6878278
        - 122.6348258
        - 7.56052822
        den:
        - 1.0
        - 18.853195
        - 425.2309882
        - 751.6035135
        - 829.5449199
        - 39.42323826
        - 20.47287389
        delay_s: 0.039
      nz/col_force:
        num:
        - -0.8452119454
        - -0.7703828196
        - 18.13462045
        - 0.2733469638
        - 0.0
        den:
        - 1.0
        - 18.853195
        - 425.2309882
        - 751.6035135
        - 829.5449199
        - 39.42323826
        - 20.47287389
        delay_s: 0.039
    notes: redesigned column, pre-delivery production aircraft
