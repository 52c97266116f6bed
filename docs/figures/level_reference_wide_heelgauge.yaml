gait_file: ros2_ws/src/sd2_control/config/gait_level_wide_heelgauge.yaml
seeds: [0, 1, 2]
steps: 10
steps_used: 1..steps-1
x_over_l_level: [0.7499, 0.993, 1.0018, 0.9595, 1.2487, 1.4959, 1.5007, 1.4654]
x_over_l_std: [0.005, 0.0167, 0.0105, 0.0172, 0.0038, 0.0144, 0.0109, 0.0206]
x_over_l_max_abs_dev: [0.0105, 0.0352, 0.0231, 0.0478, 0.0083, 0.0414, 0.0252, 0.039]
support_margin_mean_m: [0.08826, 0.02601, 0.02088, 0.03189, 0.08826, 0.02596, 0.0209, 0.03287]
support_margin_level_m: [0.08802, 0.02552, 0.02052, 0.01122, 0.08802, 0.02533, 0.02049, 0.01134]
support_margin_max_m: [0.08841, 0.02641, 0.02118, 0.03576, 0.0884, 0.02652, 0.02131, 0.03586]
landing_band:
  window_setpoints: 5
  steps_per_phase: {3: 27, 4: 27, 7: 27, 8: 27}
  by_phase_mean_n: {3: 0.11, 4: 8.99, 7: 0.11, 8: 9.34}
  by_phase_largest_spread_n: {3: 8.88, 4: 9.18, 7: 9.8, 8: 9.49}
