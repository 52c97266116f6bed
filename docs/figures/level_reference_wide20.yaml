gait_file: ros2_ws/src/sd2_control/config/gait_level_wide20.yaml
seeds: [0, 1, 2]
steps: 10
steps_used: 1..steps-1
x_over_l_level: [0.7502, 0.998, 1.0661, 1.0482, 1.2492, 1.5059, 1.5664, 1.5454]
x_over_l_std: [0.0044, 0.0124, 0.0097, 0.0189, 0.0041, 0.0135, 0.0079, 0.0161]
x_over_l_max_abs_dev: [0.0087, 0.0308, 0.0248, 0.0496, 0.0109, 0.0371, 0.0147, 0.04]
support_margin_mean_m: [0.09005, 0.03586, 0.01832, 0.03984, 0.09007, 0.03598, 0.01824, 0.04127]
support_margin_level_m: [0.08975, 0.03491, 0.01777, 0.00768, 0.08973, 0.0354, 0.01787, 0.00776]
support_margin_max_m: [0.0902, 0.0367, 0.01875, 0.04569, 0.09022, 0.0364, 0.0186, 0.04577]
landing_band:
  window_setpoints: 5
  steps_per_phase: {3: 27, 4: 27, 7: 27, 8: 27}
  by_phase_mean_n: {3: 0.1, 4: 8.82, 7: 0.09, 8: 8.03}
  by_phase_largest_spread_n: {3: 9.59, 4: 9.6, 7: 8.56, 8: 9.72}
