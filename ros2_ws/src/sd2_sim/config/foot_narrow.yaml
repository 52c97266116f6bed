# The narrow foot: the SD-2 as sessions 1-20 ran it (docs/climb.md "Session 21: the wide foot is the
# default"). Its toe and heel contact points sit under the ankle's sagittal plane (RobotParams.toe_outward,
# heel_outward 0; the default robot has them 10 mm outward), the level gait's joint angles are the same
# (`python -m sd2_bringup.gait_design --foot narrow` gives the same PPs), df_bal and the level reference
# are measured on it (gait_level_narrow.yaml, `scripts/record_level_reference.py --foot narrow`), and the
# landing re-seek is off as it was then. Every number in docs/climb.md before session 21 is this robot's.
# A parameter overlay for run_stack.py / sweep.py / climb_trace.py, run from the project root:
#   python scripts/run_stack.py climb --slope 5 --params ros2_ws/src/sd2_sim/config/foot_narrow.yaml
sim_node:
  ros__parameters:
    toe_outward: 0.0    # m
    heel_outward: 0.0   # m
gait_memory:
  ros__parameters:
    gait_file: ros2_ws/src/sd2_control/config/gait_level_narrow.yaml
adaptive_unit:
  ros__parameters:
    gait_file: ros2_ws/src/sd2_control/config/gait_level_narrow.yaml
    su_landing_restop: false
