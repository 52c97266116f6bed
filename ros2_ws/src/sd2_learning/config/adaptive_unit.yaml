# Adaptive unit (paper section 3.3): the paper's constants as defaults, in its units (deg, 0.1 N).
# Units in each description (also: the cores' docstrings). SI units except where
# the name says _deg or the paper's 0.1 N unit is named.
adaptive_unit:
  ros__parameters:
    c1: 0.025  # AUParams.c1 [0.0, 10.0]
    c2: 0.008  # AUParams.c2 [0.0, 10.0]
    dq_deg: 0.015  # AUParams.dq_deg [1e-05, 5.0]
    eps_units: 10.0  # AUParams.eps_units [0.0, 10000.0]
    force_unit_n: 0.1  # AUParams.force_unit_n [1e-06, 100.0]
    s1_threshold: 10.0  # AUParams.s1_threshold [0.0, 1000000.0]
    s2_threshold: 10.0  # AUParams.s2_threshold [0.0, 1000000.0]
    noise_amplitude: 1.0  # AUParams.noise_amplitude [0.0, 100.0]
    ud_signal: error  # AUParams.ud_signal
    mode: static  # DriverConfig.mode
    pp: 2  # DriverConfig.pp [0, 7]
    settle_setpoints: 36  # DriverConfig.settle_setpoints [0, 100000]
    max_training_steps: 20000  # DriverConfig.max_training_steps [1, 10000000]
    df_bal_source: pp  # DriverConfig.df_bal_source
    train_every: 4  # DriverConfig.train_every [1, 1000]
    df_window: 2  # DriverConfig.df_window [1, 1000]
    disable_swing_ankle: true  # DriverConfig.disable_swing_ankle
    converge_rule: window  # DriverConfig.converge_rule (window: mean df error of the last converge_window steps within eps; paper: the first reading within eps)
    converge_window: 10  # DriverConfig.converge_window [1, 10000]
    seed: 0  # selection-noise seed [0, 2147483647]
    round: 1  # training round number (neurons carried between rounds by file) [1, 100000]
    neurons_in: ''  # JSON of neuron values to start from (empty: all zero, paper STEP 1)
    neurons_out: ''  # JSON the neuron values are written to at the end of the round
    gait_file: ''  # gait YAML with df_bal per PP (empty: sd2_control's gait_level.yaml)
    lockstep: true  # answer every foot-force stamp with a correction
