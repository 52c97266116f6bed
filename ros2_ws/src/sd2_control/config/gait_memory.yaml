# Gait memory: which gait, hold for static learning, lockstep.
# Units in each description (also: the cores' docstrings). SI units except where
# the name says _deg or the paper's 0.1 N unit is named.
gait_memory:
  ros__parameters:
    gait_file: ''  # YAML of the designed level gait (empty: the package's config/gait_level.yaml)
    learned_gaits_file: ''  # YAML where learned gaits are stored and loaded from (empty: none)
    slope_deg: .nan  # slope if known, deg (NaN: unknown, walk the level gait) [-20.0, 20.0]
    hold_pp: -1  # -1 walk; 0..7 stop at that PP and hold it (static learning) [-1, 7]
    hold_after_steps: 0  # complete steps before the PP is held [0, 100000]
    setpoint_period: 0.028  # s between setpoints [0.0005, 1.0]
    wait_for_corrections: false  # lockstep: wait for the adaptive unit's correction of each tick
    lockstep: true  # emit the setpoint for each joint-state stamp
