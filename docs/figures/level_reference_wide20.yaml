gait_file: ros2_ws/src/sd2_control/config/gait_level_wide20.yaml
seeds: [0, 1, 2]
steps: 10
steps_used: 1..steps-1
x_over_l_level: [0.7502, 1.0029, 1.0649, 1.0533, 1.2497, 1.504, 1.5671, 1.5534]
x_over_l_std: [0.0049, 0.0121, 0.0103, 0.0176, 0.0035, 0.0126, 0.0079, 0.0165]
x_over_l_max_abs_dev: [0.009, 0.0246, 0.021, 0.0394, 0.0087, 0.0353, 0.016, 0.036]
support_margin_mean_m: [0.09004, 0.03568, 0.0183, 0.04397, 0.09006, 0.03596, 0.01823, 0.04127]
support_margin_level_m: [0.0898, 0.02857, 0.01767, 0.00775, 0.08977, 0.03548, 0.01785, 0.00761]
support_margin_max_m: [0.09022, 0.03638, 0.01869, 0.04569, 0.09022, 0.03645, 0.01867, 0.04567]
landing_band:
  window_setpoints: 5
  steps_per_phase: {3: 27, 4: 27, 7: 27, 8: 27}
  by_phase_mean_n: {3: 0.13, 4: 8.69, 7: 0.11, 8: 8.17}
  by_phase_largest_spread_n: {3: 9.56, 4: 9.31, 7: 9.44, 8: 9.39}
