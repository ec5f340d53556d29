campaign: md11_md10_str
title: MD-11 with LASE vs MD-10, same type rating (example data)
generator: examples/generate.py
records:
  md11_lase:
    file: md11_lase.csv
    columns:
      time: s
      col_force: lb
      col_pos: in
      q: deg/s
      theta: deg
      nz: g
      alpha: deg
    seed: 1110
    sample_hz: 50
    condition:
      config: approach, flaps 15
      configuration: flaps 15, gear up
      altitude_ft: 10000
      V_tas_mps: 140.0
      weight_lb: 430000
      cg_percent_mac: 32.0
      category: C
    feel:
      static_gain_in_per_lb: 0.08
      eq6_K: 25.92
      omega: 18.0
      zeta: 0.5
      delay_s: 0.004
    airframe_input: col_pos
    airframe:
      K_q: 1.486346598
      omega_ph: 0.1
      zeta_ph: 0.07
      omega_sp: 1.28
      zeta_sp: 0.6
      inv_T_theta1: 0.03179102422
      inv_T_theta2: 0.79
      tau_s: 0.105
      n_alpha_g_per_rad: 11.27806132
      CAP: 0.1452731949
      omega_sp_T_theta2: 1.620253165
      K_nz: -0.01058124516
      inv_T_nz:
      - -4.957778821
      - -0.0
      - 0.0118458846
      - 5.663552883
      nz_zeros_imag:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
    derivatives:
      X_u: -0.01939603027
      X_alpha: 6.0
      Z_u: -0.2228714028
      Z_alpha: -116.5332074
      M_alpha: -1.049477067
      M_q: -0.6982239167
      inv_T_theta1_design: 0.03131976648
      M_delta: 0.02594164195
      Z_delta: 0.1037665678
      M_q_bare: -0.6463406328
    end_to_end_q_col_force_equivalent:
      K_q: 0.1248274727
      omega_sp: 1.305450203
      zeta_sp: 0.61974973
      tau_s: 0.1748393022
      cost: 0.9193675262
      convention: seed Eq. 3 (K=0.02, 20 log points, 0.1-10 rad/s) on the exact q/col_force; phugoid and
        1/T_theta1,2 fixed at the airframe values
    bandwidth_theta_col_force:
      omega_180: 2.419079181
      omega_BW_phase: 1.287001392
      omega_BW_gain: 1.714746796
      tau_p_s: 0.1334961172
    bandwidth_theta_col_pos:
      omega_180: 2.921105957
      omega_BW_phase: 1.362596793
      omega_BW_gain: 2.100873969
      tau_p_s: 0.08239929939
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
        offset: 1.0
      q:
        noise_sd: 0.03
        lsb: 0.005
        delay_s: 0.0
        offset: 0.0
      theta:
        noise_sd: 0.01
        lsb: 0.005
        delay_s: 0.0
        offset: 4.5
      nz:
        noise_sd: 0.003
        lsb: 0.001
        delay_s: 0.0
        offset: 1.0
      alpha:
        noise_sd: 0.05
        lsb: 0.02
        delay_s: 0.0
        offset: 4.5
    events:
    - event: trim
      start_s: 0.0
      end_s: 4.0
    - event: sweep_1
      start_s: 4.0
      end_s: 114.8
      omega_min: 0.3695991357
      omega_max: 12.0
      half_cycles: 57
    - event: trim
      start_s: 114.8
      end_s: 119.8
    - event: pull_release
      start_s: 119.8
      release_s: 125.1
      end_s: 255.1
      force_lb: 14.0
    - event: sweep_2
      start_s: 255.1
      end_s: 365.398
      omega_min: 0.3695991357
      omega_max: 12.0
      half_cycles: 57
    - event: trim
      start_s: 365.398
      end_s: 371.398
    transfer_functions:
      col_pos/col_force:
        num:
        - 25.92
        den:
        - 1.0
        - 18.0
        - 324.0
        delay_s: 0.004
      q/col_pos:
        num:
        - 1.486346598
        - 1.221466293
        - 0.03732945974
        - 0.0
        den:
        - 1.0
        - 1.55
        - 1.669904
        - 0.0382976
        - 0.016384
        delay_s: 0.105
      theta/col_pos:
        num:
        - 1.486346598
        - 1.221466293
        - 0.03732945974
        den:
        - 1.0
        - 1.55
        - 1.669904
        - 0.0382976
        - 0.016384
        delay_s: 0.105
      alpha/col_pos:
        num:
        - 0.04246704564
        - 1.516821797
        - 0.02940434512
        - 0.02320422563
        den:
        - 1.0
        - 1.55
        - 1.669904
        - 0.0382976
        - 0.016384
        delay_s: 0.105
      nz/col_pos:
        num:
        - -0.01058124516
        - -0.007593312588
        - 0.2970185356
        - 0.00351949524
        - 0.0
        den:
        - 1.0
        - 1.55
        - 1.669904
        - 0.0382976
        - 0.016384
        delay_s: 0.105
      V_tas/col_pos:
        num:
        - 0.004447138621
        - -0.09564565279
        - -0.2041297704
        den:
        - 1.0
        - 1.55
        - 1.669904
        - 0.0382976
        - 0.016384
        delay_s: 0.105
      q/col_force:
        num:
        - 38.52610381
        - 31.66040631
        - 0.9675795965
        - 0.0
        den:
        - 1.0
        - 19.55
        - 353.569904
        - 532.2965696
        - 541.7546368
        - 12.7033344
        - 5.308416
        delay_s: 0.109
      theta/col_force:
        num:
        - 38.52610381
        - 31.66040631
        - 0.9675795965
        den:
        - 1.0
        - 19.55
        - 353.569904
        - 532.2965696
        - 541.7546368
        - 12.7033344
        - 5.308416
        delay_s: 0.109
      nz/col_force:
        num:
        - -0.2742658745
        - -0.1968186623
        - 7.698720443
        - 0.09122531662
        - 0.0
        den:
        - 1.0
        - 19.55
        - 353.569904
        - 532.2965696
        - 541.7546368
        - 12.7033344
        - 5.308416
        delay_s: 0.109
    pitch_damper_in_per_rad_s: 2.0
    notes: MD-11 with LASE (low-gain pitch-rate feedback) at its aft c.g.; the record is the closed loop;
      M_q_bare is the airframe without LASE
  md10:
    file: md10.csv
    columns:
      time: s
      col_force: lb
      col_pos: in
      q: deg/s
      theta: deg
      nz: g
      alpha: deg
    seed: 1111
    sample_hz: 50
    condition:
      config: approach, flaps 15
      configuration: flaps 15, gear up
      altitude_ft: 10000
      V_tas_mps: 140.0
      weight_lb: 400000
      cg_percent_mac: 25.0
      category: C
    feel:
      static_gain_in_per_lb: 0.08
      eq6_K: 25.92
      omega: 18.0
      zeta: 0.5
      delay_s: 0.004
    airframe_input: col_pos
    airframe:
      K_q: 1.513993334
      omega_ph: 0.1
      zeta_ph: 0.07
      omega_sp: 1.3
      zeta_sp: 0.62
      inv_T_theta1: 0.03188202497
      inv_T_theta2: 0.8
      tau_s: 0.1
      n_alpha_g_per_rad: 11.42082159
      CAP: 0.1479753437
      omega_sp_T_theta2: 1.625
      K_nz: -0.01077806122
      inv_T_nz:
      - -4.960820716
      - -0.0
      - 0.01134944955
      - 5.733059361
      nz_zeros_imag:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
    derivatives:
      X_u: -0.01912389094
      X_alpha: 6.0
      Z_u: -0.232458848
      Z_alpha: -117.9376668
      M_alpha: -1.037882008
      M_q: -0.7644642034
      inv_T_theta1_design: 0.03140807717
      M_delta: 0.02642416853
      Z_delta: 0.1056966741
    end_to_end_q_col_force_equivalent:
      K_q: 0.1273166741
      omega_sp: 1.326855777
      zeta_sp: 0.6406562661
      tau_s: 0.1699758449
      cost: 0.8898715968
      convention: seed Eq. 3 (K=0.02, 20 log points, 0.1-10 rad/s) on the exact q/col_force; phugoid and
        1/T_theta1,2 fixed at the airframe values
    bandwidth_theta_col_force:
      omega_180: 2.516161403
      omega_BW_phase: 1.311863916
      omega_BW_gain: 1.776642308
      tau_p_s: 0.1288362153
    bandwidth_theta_col_pos:
      omega_180: 3.076236739
      omega_BW_phase: 1.394008569
      omega_BW_gain: 2.204448716
      tau_p_s: 0.07797675068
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
        offset: 1.0
      q:
        noise_sd: 0.03
        lsb: 0.005
        delay_s: 0.0
        offset: 0.0
      theta:
        noise_sd: 0.01
        lsb: 0.005
        delay_s: 0.0
        offset: 4.5
      nz:
        noise_sd: 0.003
        lsb: 0.001
        delay_s: 0.0
        offset: 1.0
      alpha:
        noise_sd: 0.05
        lsb: 0.02
        delay_s: 0.0
        offset: 4.5
    events:
    - event: trim
      start_s: 0.0
      end_s: 4.0
    - event: sweep_1
      start_s: 4.0
      end_s: 113.935
      omega_min: 0.3695991357
      omega_max: 12.0
      half_cycles: 56
    - event: trim
      start_s: 113.935
      end_s: 118.935
    - event: pull_release
      start_s: 118.935
      release_s: 124.235
      end_s: 254.235
      force_lb: 14.0
    - event: sweep_2
      start_s: 254.235
      end_s: 363.51
      omega_min: 0.3695991357
      omega_max: 12.0
      half_cycles: 56
    - event: trim
      start_s: 363.51
      end_s: 369.51
    transfer_functions:
      col_pos/col_force:
        num:
        - 25.92
        den:
        - 1.0
        - 18.0
        - 324.0
        delay_s: 0.004
      q/col_pos:
        num:
        - 1.513993334
        - 1.25946384
        - 0.03861533862
        - 0.0
        den:
        - 1.0
        - 1.626
        - 1.722568
        - 0.03978
        - 0.0169
        delay_s: 0.1
      theta/col_pos:
        num:
        - 1.513993334
        - 1.25946384
        - 0.03861533862
        den:
        - 1.0
        - 1.626
        - 1.722568
        - 0.03978
        - 0.0169
        delay_s: 0.1
      alpha/col_pos:
        num:
        - 0.04325695239
        - 1.547888967
        - 0.02958583972
        - 0.02465259744
        den:
        - 1.0
        - 1.626
        - 1.722568
        - 0.03978
        - 0.0169
        delay_s: 0.1
      nz/col_pos:
        num:
        - -0.01077806122
        - -0.008445560455
        - 0.3064409223
        - 0.003479007903
        - 0.0
        den:
        - 1.0
        - 1.626
        - 1.722568
        - 0.03978
        - 0.0169
        delay_s: 0.1
      V_tas/col_pos:
        num:
        - 0.004529857462
        - -0.09712464725
        - -0.2106121059
        den:
        - 1.0
        - 1.626
        - 1.722568
        - 0.03978
        - 0.0169
        delay_s: 0.1
      q/col_force:
        num:
        - 39.24270721
        - 32.64530274
        - 1.000909577
        - 0.0
        den:
        - 1.0
        - 19.626
        - 354.990568
        - 557.870004
        - 558.844972
        - 13.19292
        - 5.4756
        delay_s: 0.104
      theta/col_force:
        num:
        - 39.24270721
        - 32.64530274
        - 1.000909577
        den:
        - 1.0
        - 19.626
        - 354.990568
        - 557.870004
        - 558.844972
        - 13.19292
        - 5.4756
        delay_s: 0.104
      nz/col_force:
        num:
        - -0.2793673469
        - -0.218908927
        - 7.942948707
        - 0.09017588485
        - 0.0
        den:
        - 1.0
        - 19.626
        - 354.990568
        - 557.870004
        - 558.844972
        - 13.19292
        - 5.4756
        delay_s: 0.104
    notes: MD-10 (DC-10 converted), dedicated flight-test aircraft
