campaign: md11_bare_airframe
title: MD-11 bare airframe from databus data (example data)
generator: examples/generate.py
records:
  sweeps_and_phugoid:
    file: sweeps_and_phugoid.csv
    columns:
      time: s
      col_force: lb
      elevator: deg
      q: deg/s
      theta: deg
      nz: g
      V_tas: m/s
    seed: 1100
    sample_hz: 10
    condition:
      config: cruise-climb, clean
      configuration: clean, aft c.g.
      altitude_ft: 15000
      V_tas_mps: 165.0
      weight_lb: 480000
      cg_percent_mac: 32.0
      category: B
    feel:
      static_gain_in_per_lb: 0.08
      eq6_K: 25.92
      omega: 18.0
      zeta: 0.5
      delay_s: 0.0
    airframe_input: elevator
    airframe:
      K_q: 0.3755880055
      omega_ph: 0.085
      zeta_ph: 0.06
      omega_sp: 1.25
      zeta_sp: 0.45
      inv_T_theta1: 0.02168183509
      inv_T_theta2: 0.85
      tau_s: 0.0
      n_alpha_g_per_rad: 14.30151989
      CAP: 0.1092541221
      omega_sp_T_theta2: 1.470588235
      K_nz: -0.002673796791
      inv_T_nz:
      - -5.830478225
      - -0.0
      - 0.01177172227
      - 6.063965827
      nz_zeros_imag:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
    derivatives:
      X_u: -0.01455625139
      X_alpha: 7.0
      Z_u: -0.1403212884
      Z_alpha: -146.8402115
      M_alpha: -1.353622555
      M_q: -0.2307030727
      inv_T_theta1_design: 0.02141038697
      M_delta: 0.006555247326
      Z_delta: 0.0262209893
    end_to_end_q_col_force_equivalent:
      K_q: 0.07660439148
      omega_sp: 1.259736298
      zeta_sp: 0.457033998
      tau_s: 0.1628448064
      cost: 0.2766006492
      convention: seed Eq. 3 (K=0.02, 20 log points, 0.1-10 rad/s) on the exact q/col_force; phugoid and
        1/T_theta1,2 fixed at the airframe values
    bandwidth_theta_col_force:
      omega_180: 2.049372813
      omega_BW_phase: 1.240027539
      omega_BW_gain: 1.516701094
      tau_p_s: 0.1360191742
    bandwidth_theta_elevator:
      omega_180: null
      omega_BW_phase: 1.386857048
      omega_BW_gain: null
      tau_p_s: null
    turbulence:
      model: Dryden vertical gust w_g entering as alpha_g = w_g/V
      sigma_w_mps: 0.3
      L_w_m: 533.4
    pilot_remnant:
      sd_lb: 0.25
      omega: 12.0
    sensors:
      col_force:
        noise_sd: 1.2
        lsb: 0.25
        delay_s: 0.0
        offset: 0.0
      elevator:
        noise_sd: 0.03
        lsb: 0.05
        delay_s: 0.0
        offset: 0.0
      q:
        noise_sd: 0.05
        lsb: 0.02
        delay_s: 0.0
        offset: 0.0
      theta:
        noise_sd: 0.02
        lsb: 0.01
        delay_s: 0.0
        offset: 4.0
      nz:
        noise_sd: 0.004
        lsb: 0.002
        delay_s: 0.0
        offset: 1.0
      V_tas:
        noise_sd: 0.2
        lsb: 0.1
        delay_s: 0.0
        offset: 165.0
    events:
    - event: trim
      start_s: 0.0
      end_s: 5.0
    - event: sweep_1
      start_s: 5.0
      end_s: 116.089
      omega_min: 0.3695991357
      omega_max: 10.0
      half_cycles: 50
    - event: trim
      start_s: 116.089
      end_s: 121.089
    - event: pull_release
      start_s: 121.089
      release_s: 126.389
      end_s: 276.389
      force_lb: 12.0
    - event: sweep_2
      start_s: 276.389
      end_s: 387.244
      omega_min: 0.3695991357
      omega_max: 10.0
      half_cycles: 49
    - event: trim
      start_s: 387.244
      end_s: 392.244
    transfer_functions:
      col_pos/col_force:
        num:
        - 25.92
        den:
        - 1.0
        - 18.0
        - 324.0
        delay_s: 0.0
      q/elevator:
        num:
        - 0.3755880055
        - 0.3273932418
        - 0.006921921617
        - 0.0
        den:
        - 1.0
        - 1.1352
        - 1.5812
        - 0.024065625
        - 0.0112890625
        delay_s: 0.0
      theta/elevator:
        num:
        - 0.3755880055
        - 0.3273932418
        - 0.006921921617
        den:
        - 1.0
        - 1.1352
        - 1.5812
        - 0.024065625
        - 0.0112890625
        delay_s: 0.0
      alpha/elevator:
        num:
        - 0.009105163769
        - 0.3778211318
        - 0.005497730132
        - 0.003132362454
        den:
        - 1.0
        - 1.1352
        - 1.5812
        - 0.024065625
        - 0.0112890625
        delay_s: 0.0
      nz/elevator:
        num:
        - -0.002673796791
        - -0.0006557735937
        - 0.0945269309
        - 0.001112831289
        - 0.0
        den:
        - 1.0
        - 1.1352
        - 1.5812
        - 0.024065625
        - 0.0112890625
        delay_s: 0.0
      V_tas/elevator:
        num:
        - 0.001112405607
        - -0.01814164952
        - -0.05510033203
        den:
        - 1.0
        - 1.1352
        - 1.5812
        - 0.024065625
        - 0.0112890625
        delay_s: 0.0
      elevator/col_pos:
        num:
        - 62.5
        den:
        - 1.0
        - 25.0
        delay_s: 0.06
      q/col_force:
        num:
        - 608.4525688
        - 530.3770518
        - 11.21351302
        - 0.0
        den:
        - 1.0
        - 44.1352
        - 824.3948
        - 9046.660466
        - 10420.01491
        - 12826.83222
        - 203.6692969
        - 91.44140625
        delay_s: 0.06
      theta/col_force:
        num:
        - 608.4525688
        - 530.3770518
        - 11.21351302
        den:
        - 1.0
        - 44.1352
        - 824.3948
        - 9046.660466
        - 10420.01491
        - 12826.83222
        - 203.6692969
        - 91.44140625
        delay_s: 0.06
      nz/col_force:
        num:
        - -4.331550802
        - -1.062353222
        - 153.1336281
        - 1.802786688
        - 0.0
        den:
        - 1.0
        - 44.1352
        - 824.3948
        - 9046.660466
        - 10420.01491
        - 12826.83222
        - 203.6692969
        - 91.44140625
        delay_s: 0.06
    control_system:
      gearing_deg_per_in: 2.5
      omega_act: 25.0
      delay_s: 0.06
    notes: production MD-11 before delivery, databus data only, 10 Hz, synchronised
