# SD-2 simulator: terrain, stepping mode, sensors.
# Units in each description (also: the cores' docstrings). SI units except where
# the name says _deg or the paper's 0.1 N unit is named.
# Every field of RobotParams (sd2_sim/robot_params.py: dimensions, masses, motors,
# contacts, each with its reason) is a parameter too; only the usual knobs are listed.
sim_node:
  ros__parameters:
    actuator_mode: voltage  # RobotParams.actuator_mode
    pot_bits: 12  # RobotParams.pot_bits
    pot_noise_std: 0.0006  # RobotParams.pot_noise_std [0.0, 0.1]
    gauge_noise_std: 0.3  # RobotParams.gauge_noise_std [0.0, 50.0]
    gauge_resolution: 0.1  # RobotParams.gauge_resolution
    gauge_bias: [0.0, 0.0, 0.0, 0.0]  # RobotParams.gauge_bias
    friction: 1.0  # RobotParams.friction [0.01, 5.0]
    timestep: 0.001  # RobotParams.timestep [0.0001, 0.01]
    control_period: 0.028  # RobotParams.control_period [0.001, 1.0]
    fall_tilt_deg: 75.0  # RobotParams.fall_tilt_deg [1.0, 90.0]
    terrain: level  # ground: one of ('level', 'slope', 'course')
    slope_deg: 0.0  # slope, deg, uphill positive (slope and course) [-20.0, 20.0]
    course_start: 0.3  # m along x where the course turns into the slope [-10.0, 100.0]
    course_blend: 0.0  # m of ground over which a course's inclination grows to slope_deg in pieces of at most 1 deg (a staged course); 0: one edge [0.0, 10.0]
    start_x: 0.0  # m, where along the ground the robot stands at reset [-100.0, 100.0]
    seed: 0  # sensor-noise seed [0, 2147483647]
    lockstep: true  # advance only when the command for the current time arrived
    real_time_factor: 1.0  # paced mode: sim seconds per wall second [0.01, 100.0]
    time_offset: 0.0  # s added to sim time in every stamp (continues /clock across rounds) [0.0, 10000000.0]
    publish_ground_truth: true  # publish /ground_truth (simulation only)
    command_timeout: 0.5  # paced mode: s of wall time without commands before commanding zero [0.001, 60.0]
