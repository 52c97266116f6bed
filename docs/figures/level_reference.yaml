gait_file: ros2_ws/src/sd2_control/config/gait_level.yaml
seeds: [0, 1, 2]
steps: 10
steps_used: 1..steps-1
x_over_l_level: [0.7499, 1.0026, 1.0659, 1.0466, 1.2487, 1.5027, 1.566, 1.5493]
x_over_l_std: [0.005, 0.0132, 0.011, 0.0129, 0.0038, 0.0138, 0.0085, 0.0159]
x_over_l_max_abs_dev: [0.0105, 0.0325, 0.026, 0.0344, 0.0083, 0.0346, 0.0156, 0.0334]
support_margin_mean_m: [0.08826, 0.02601, 0.02088, 0.03189, 0.08826, 0.02596, 0.0209, 0.03287]
support_margin_level_m: [0.08802, 0.02552, 0.02052, 0.01122, 0.08802, 0.02533, 0.02049, 0.01134]
support_margin_max_m: [0.08841, 0.02641, 0.02118, 0.03576, 0.0884, 0.02652, 0.02131, 0.03586]
landing_band:
  window_setpoints: 5
  steps_per_phase: {3: 27, 4: 27, 7: 27, 8: 27}
  by_phase_mean_n: {3: 0.11, 4: 9.1, 7: 0.11, 8: 9.41}
  by_phase_largest_spread_n: {3: 8.88, 4: 9.18, 7: 9.8, 8: 9.49}
