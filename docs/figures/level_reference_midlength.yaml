gait_file: ros2_ws/src/sd2_control/config/gait_level_midlength.yaml
seeds: [0, 1, 2]
steps: 10
steps_used: 1..steps-1
x_over_l_level: [0.7494, 0.9937, 1.0972, 1.1065, 1.249, 1.4953, 1.598, 1.6138]
x_over_l_std: [0.0055, 0.0125, 0.0097, 0.0154, 0.0037, 0.0099, 0.0084, 0.0158]
x_over_l_max_abs_dev: [0.013, 0.0492, 0.017, 0.0328, 0.0075, 0.0254, 0.0216, 0.0358]
support_margin_mean_m: [0.0849, 0.02566, 0.02515, 0.02941, 0.08491, 0.02571, 0.02504, 0.02941]
support_margin_level_m: [0.08475, 0.02519, 0.02472, 0.01995, 0.08479, 0.02497, 0.02443, 0.02002]
support_margin_max_m: [0.08503, 0.02639, 0.02549, 0.03086, 0.08502, 0.02668, 0.02539, 0.03101]
landing_band:
  window_setpoints: 5
  steps_per_phase: {3: 27, 4: 27, 7: 27, 8: 27}
  by_phase_mean_n: {3: 0.1, 4: 5.59, 7: 0.13, 8: 5.86}
  by_phase_largest_spread_n: {3: 10.06, 4: 10.39, 7: 10.47, 8: 10.42}
