# The wide foot (docs/climb.md "The wide foot"): a model variant of the SD-2 whose toe and heel contact
# points sit 10 mm outward of the ankle's sagittal plane (RobotParams.toe_outward, heel_outward; the
# default robot has them under the ankle), the plate widened with them, and the default level gait's
# joint angles unchanged (`python -m sd2_bringup.gait_design --foot wide` gives the same PPs), so the
# COG stands 10 mm further inside each stance triangle on the lateral side; df_bal and the level
# reference are measured on it (gait_level_wide.yaml, `scripts/record_level_reference.py --foot wide`).
# Its sole plate meets the ground as the default robot's does (RobotParams.sole_plate_contact; session 9's
# tables ran without it, session 20's with it: docs/climb.md "Session 20: the wide foot with the sole plate").
# A parameter overlay for run_stack.py / sweep.py, run from the project root:
#   python scripts/run_stack.py climb --slope 5 --params ros2_ws/src/sd2_sim/config/foot_wide.yaml
sim_node:
  ros__parameters:
    toe_outward: 0.01    # m (0.02 in the first table of docs/climb.md "The wide foot")
    heel_outward: 0.01   # m
gait_memory:
  ros__parameters:
    gait_file: ros2_ws/src/sd2_control/config/gait_level_wide.yaml
adaptive_unit:
  ros__parameters:
    gait_file: ros2_ws/src/sd2_control/config/gait_level_wide.yaml
