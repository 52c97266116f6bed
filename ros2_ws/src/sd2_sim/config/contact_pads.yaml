# Contact pads (docs/climb.md "Session 12"): a model variant of the SD-2 whose three contact points per
# foot resist spinning about their normal as pads of finite size do (MuJoCo condim 4, torsional friction
# 0.02 m per N of load: a pad of about 30 mm radius at friction 1). The default robot's points have
# sliding friction only (condim 3). Measured: -3 deg climbed 24 of 30 seeds (default 17), +7 deg 2 of 30
# (default 3). A parameter overlay for run_stack.py / sweep.py, run from the project root:
#   python scripts/run_stack.py climb --slope -3 --params ros2_ws/src/sd2_sim/config/contact_pads.yaml
sim_node:
  ros__parameters:
    sole_plate_contact: false   # the variant as measured (before session 18 the plate met no ground)
    contact_condim: 4
    torsional_friction: 0.02   # m (MuJoCo's torsional coefficient: torque per N of normal force)
