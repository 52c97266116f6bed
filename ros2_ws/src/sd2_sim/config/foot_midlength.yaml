# The mid-length foot (docs/climb.md "The mid-length foot"): a model variant of the SD-2 whose
# third contact point sits at mid-length (RobotParams.third_point_back 0; the default robot has it a
# quarter foot behind the centre), with its own level gait (the COG 25/25/30 mm medial at PP1/2/3,
# `python -m sd2_bringup.gait_design --foot midlength`). Measured (10 seeds per slope): it climbs
# downhill (-3 deg 8/10, -5 deg 6/10; the default robot 0/10), +3 deg 10/10, +5 3/10, +7 2/10; but its
# level gait alone no longer reaches PP2 on 7 deg (static learning trains PP1 first: static_approach)
# and pseudo-dynamic learning on 5 deg (E6) falls in 9 of 10 seeds.
# A parameter overlay for run_stack.py / sweep.py, run from the project root:
#   python scripts/run_stack.py climb --slope -3 --params ros2_ws/src/sd2_sim/config/foot_midlength.yaml
sim_node:
  ros__parameters:
    sole_plate_contact: false   # the variant as measured (before session 18 the plate met no ground)
    toe_outward: 0.0            # m, and the toe-heel lines under the ankles (before session 21)
    heel_outward: 0.0           # m
    third_point_back: 0.0     # fraction of L behind the foot centre
gait_memory:
  ros__parameters:
    gait_file: ros2_ws/src/sd2_control/config/gait_level_midlength.yaml
adaptive_unit:
  ros__parameters:
    su_landing_restop: false   # as measured (before session 21)
    gait_file: ros2_ws/src/sd2_control/config/gait_level_midlength.yaml
    static_approach: true
    static_approach_tolerance_xl: 0.25   # foot lengths
    # the variant as measured (session 5, before the roll reflex of session 7): with the reflex its
    # uniform -3 deg climb ends with a margin ratio of 0.49 at PP0 (>= 0.8 without); with the reflex
    # it climbs 34 of 70 cells on -10..+7 deg (29 without) with smaller margins (docs/climb.md)
    su_roll_reflex: false
