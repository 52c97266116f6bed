# The wide foot at 20 mm (docs/climb.md "The wide foot"): a model variant of the SD-2 whose toe and heel contact
# points sit 20 mm outward of the ankle's sagittal plane (RobotParams.toe_outward, heel_outward; the
# default robot has them 10 mm outward), the plate widened with them, and the default level gait's
# joint angles unchanged (`python -m sd2_bringup.gait_design --foot wide20` gives the same PPs), so the
# COG stands 20 mm further inside each stance triangle on the lateral side; df_bal and the level
# reference are measured on it (gait_level_wide20.yaml, `scripts/record_level_reference.py --foot wide20`).
# Its sole plate meets the ground as the default robot's does (RobotParams.sole_plate_contact; session 9's
# tables ran without it, session 20's with it: docs/climb.md "Session 20: the wide foot with the sole plate").
# A parameter overlay for run_stack.py / sweep.py, run from the project root:
#   python scripts/run_stack.py climb --slope 7 --params ros2_ws/src/sd2_sim/config/foot_wide20.yaml
sim_node:
  ros__parameters:
    toe_outward: 0.02    # m
    heel_outward: 0.02   # m
gait_memory:
  ros__parameters:
    gait_file: ros2_ws/src/sd2_control/config/gait_level_wide20.yaml
adaptive_unit:
  ros__parameters:
    gait_file: ros2_ws/src/sd2_control/config/gait_level_wide20.yaml
