# The third point on the heel gauge, on the default robot (docs/climb.md "Session 22"): the toe-heel lines
# 10 mm outward and the landing re-seek as the default, but the third contact point's load is read by the heel
# gauge alone (RobotParams.third_point_toe_share 0; default: the lever rule, 1/4 to the toe gauge), so a foot
# on heel and third point with its toe hanging reads an unloaded toe. df_bal and the level reference
# re-measured for it (gait_level_wide_heelgauge.yaml: `python -m sd2_bringup.gait_design --foot
# wide_heelgauge`, `scripts/record_level_reference.py --foot wide_heelgauge`).
# A parameter overlay for run_stack.py / sweep.py, run from the project root:
#   python scripts/run_stack.py climb --slope -6 --params ros2_ws/src/sd2_sim/config/foot_wide_heelgauge.yaml
sim_node:
  ros__parameters:
    third_point_toe_share: 0.0
gait_memory:
  ros__parameters:
    gait_file: ros2_ws/src/sd2_control/config/gait_level_wide_heelgauge.yaml
adaptive_unit:
  ros__parameters:
    gait_file: ros2_ws/src/sd2_control/config/gait_level_wide_heelgauge.yaml
