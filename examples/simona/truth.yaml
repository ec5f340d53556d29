campaign: simona
title: 'TU Delft SIMONA: control column and motion system (example data)'
generator: examples/generate.py
records:
  column_sweeps:
    file: column_sweeps.csv
    columns:
      time: s
      col_force: lb
      col_pos: in
    seed: 5100
    sample_hz: 50
    feel:
      static_gain_in_per_lb: 0.08
      eq6_K: 33.2928
      omega: 20.4
      zeta: 0.41
      delay_s: 0.0
    pilot_remnant:
      sd_lb: 0.25
      omega: 12.0
    sensors:
      col_force:
        noise_sd: 0.05
        lsb: 0.01
        delay_s: 0.0
        offset: 0.0
      col_pos:
        noise_sd: 0.002
        lsb: 0.001
        delay_s: 0.0
        offset: 0.0
    events:
    - event: trim
      start_s: 0.0
      end_s: 4.0
    - event: sweep_1
      start_s: 4.0
      end_s: 116.942
      omega_min: 0.3695991357
      omega_max: 38.0
      half_cycles: 92
    - event: trim
      start_s: 116.942
      end_s: 126.942
    - event: sweep_2
      start_s: 126.942
      end_s: 245.964
      omega_min: 0.3695991357
      omega_max: 38.0
      half_cycles: 94
    - event: trim
      start_s: 245.964
      end_s: 249.964
    transfer_functions:
      col_pos/col_force:
        num:
        - 33.2928
        den:
        - 1.0
        - 16.728
        - 416.16
        delay_s: 0.0
  motion_pitch:
    file: motion_pitch.csv
    columns:
      time: s
      q_command: deg/s
      q_platform: deg/s
    seed: 5101
    sample_hz: 50
    command:
      kind: exponential sine sweep (computer generated)
      omega0: 0.1
      omega1: 12.0
      sweep_s: 240.0
      amplitude_deg_s: 2.0
      amplitude_law: A min(1, omega/0.5), 2 s cosine tapers
    platform:
      delay_s: 0.008
      omega: 350.0
      zeta: 0.7
    equivalent_delay:
      tau_s: 0.01200066945
      cost: 4.03359317e-08
      convention: first over first with pole and zero fixed at 100 rad/s (= 1), gain 1, only the delay
        free; seed Eq. 3 cost, 20 log points, 0.3-10 rad/s
    sensors:
      q_command:
        noise_sd: 0.0
        lsb: 0.0001
        delay_s: 0.0
        offset: 0.0
      q_platform:
        noise_sd: 0.02
        lsb: 0.001
        delay_s: 0.0
        offset: 0.0
    events:
    - event: sweep_1
      start_s: 5.0
      end_s: 245.0
      omega_min: 0.1
      omega_max: 12.0
    - event: sweep_2
      start_s: 255.0
      end_s: 495.0
      omega_min: 0.1
      omega_max: 12.0
    transfer_functions:
      q_platform/q_command:
        num:
        - 122500.0
        den:
        - 1.0
        - 490.0
        - 122500.0
        delay_s: 0.008
