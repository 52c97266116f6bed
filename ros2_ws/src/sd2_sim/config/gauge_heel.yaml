# The third point on the heel gauge (docs/climb.md "The third point on the heel gauge"): the default
# robot and level gait, but the third contact point's load is read by the heel gauge alone
# (RobotParams.third_point_toe_share 0; default: the lever rule, 1/4 to the toe gauge), with df_bal and
# the level reference re-measured for it (gait_level_heelgauge.yaml:
# `python -m sd2_bringup.gait_design --foot heelgauge`, `scripts/record_level_reference.py --foot heelgauge`).
# A parameter overlay for run_stack.py / sweep.py, run from the project root:
#   python scripts/run_stack.py climb --slope -5 --params ros2_ws/src/sd2_sim/config/gauge_heel.yaml
sim_node:
  ros__parameters:
    sole_plate_contact: false   # the variant as measured (before session 18 the plate met no ground)
    toe_outward: 0.0            # m, and the toe-heel lines under the ankles (before session 21)
    heel_outward: 0.0           # m
    third_point_toe_share: 0.0
gait_memory:
  ros__parameters:
    gait_file: ros2_ws/src/sd2_control/config/gait_level_heelgauge.yaml
adaptive_unit:
  ros__parameters:
    su_landing_restop: false   # as measured (before session 21)
    gait_file: ros2_ws/src/sd2_control/config/gait_level_heelgauge.yaml
