# PI gains of the 8 joint loops (conventions order: l_hip_pitch, l_hip_roll,
# l_ankle_pitch, l_ankle_roll, r_...). Tuned on the level gait, see docs/gait.md.
# Same values as the defaults in sd2_control/config.py PI_SPECS.
pi_controller:
  ros__parameters:
    p: [200.0, 200.0, 100.0, 100.0, 200.0, 200.0, 100.0, 100.0]
    i: [1000.0, 1000.0, 300.0, 300.0, 1000.0, 1000.0, 300.0, 300.0]
    u_min: -12.0
    u_max: 12.0
    antiwindup_strategy: back_calculation
    tracking_time_constant: 0.0
    deadband: [0.0012783, 0.0012783, 0.0012783, 0.0012783, 0.0012783, 0.0012783, 0.0012783, 0.0012783]
    settle_periods: 8
    control_period: 0.028
