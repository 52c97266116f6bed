gait_file: ros2_ws/src/sd2_control/config/gait_level_narrow.yaml
seeds: [0, 1, 2]
steps: 10
steps_used: 1..steps-1
x_over_l_level: [0.7494, 1.0082, 1.0652, 1.0451, 1.2489, 1.5048, 1.5661, 1.5496]
x_over_l_std: [0.0047, 0.0141, 0.0105, 0.0117, 0.0037, 0.0135, 0.0091, 0.0163]
x_over_l_max_abs_dev: [0.0092, 0.036, 0.0228, 0.0271, 0.0082, 0.034, 0.0162, 0.0517]
support_margin_mean_m: [0.08487, 0.01589, 0.01088, 0.02513, 0.0849, 0.01597, 0.01093, 0.02478]
support_margin_level_m: [0.08476, 0.01531, 0.01059, 0.01525, 0.08477, 0.01531, 0.01041, 0.01515]
support_margin_max_m: [0.08499, 0.01634, 0.01119, 0.02588, 0.08504, 0.01661, 0.01143, 0.02591]
landing_band:
  window_setpoints: 5
  steps_per_phase: {3: 27, 4: 27, 7: 27, 8: 27}
  by_phase_mean_n: {3: 0.12, 4: 10.58, 7: 0.13, 8: 10.42}
  by_phase_largest_spread_n: {3: 10.08, 4: 9.27, 7: 9.19, 8: 9.92}
