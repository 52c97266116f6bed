# The wide foot (foot_wide.yaml: toe and heel contact points 10 mm outward of the ankles, its own gait file)
# with the sensor unit's landing re-seek (sd2_learning/config/landing_restop.yaml: at a trained landing PP
# whose foot ended the last landing in the air, the landing stop's roll change is taken back so the foot
# seeks the ground again). The combination that meets the climb's margin target most often (docs/climb.md
# "Session 20: the wide foot with the sole plate"): one --params file, as run_stack.py and sweep.py take one.
# +10 deg seed 5 meets every target with it (tests/test_wide_foot.py):
#   python scripts/run_stack.py climb --slope 10 --seed 5 --backend batch \
#     --params ros2_ws/src/sd2_sim/config/foot_wide_restop.yaml
sim_node:
  ros__parameters:
    toe_outward: 0.01    # m
    heel_outward: 0.01   # m
gait_memory:
  ros__parameters:
    gait_file: ros2_ws/src/sd2_control/config/gait_level_wide.yaml
adaptive_unit:
  ros__parameters:
    gait_file: ros2_ws/src/sd2_control/config/gait_level_wide.yaml
    su_landing_restop: true
    su_landing_restop_max_deg: 90.0   # deg per joint and landing: all of the stop
