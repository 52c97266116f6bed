gait_file: ros2_ws/src/sd2_control/config/gait_level_wide.yaml
seeds: [0, 1, 2]
steps: 10
steps_used: 1..steps-1
x_over_l_level: [0.7499, 1.0016, 1.067, 1.0574, 1.2488, 1.5018, 1.5667, 1.5495]
x_over_l_std: [0.0045, 0.0134, 0.0098, 0.0205, 0.0031, 0.0142, 0.0081, 0.0166]
x_over_l_max_abs_dev: [0.0115, 0.0338, 0.0209, 0.0581, 0.0072, 0.0314, 0.0183, 0.0387]
support_margin_mean_m: [0.08824, 0.02593, 0.02088, 0.03278, 0.08825, 0.02593, 0.02091, 0.0346]
support_margin_level_m: [0.08765, 0.02558, 0.0206, 0.01135, 0.08804, 0.02529, 0.02056, 0.01151]
support_margin_max_m: [0.08843, 0.02624, 0.02126, 0.03584, 0.08839, 0.02652, 0.02128, 0.03582]
landing_band:
  window_setpoints: 5
  steps_per_phase: {3: 27, 4: 27, 7: 27, 8: 27}
  by_phase_mean_n: {3: 0.16, 4: 9.37, 7: 0.12, 8: 8.8}
  by_phase_largest_spread_n: {3: 10.19, 4: 9.18, 7: 9.41, 8: 9.75}
