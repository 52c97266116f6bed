# The landing stop seeks the ground again (docs/climb.md "Session 19"): at a landing PP the gait memory keeps
# (trained: held and released) and whose foot ended the last landing in the air, the next landing phase takes
# back the roll travel the stop removed in earlier steps, so the foot comes down again until it touches.
# Off by default. Measured (batch backend, one edge, 8 steps, -3..+10 deg x seeds 0-19): 66 of 100 climbs
# against 74, but 15 of them meet every target of the climb issue at the last step (X/L within 0.15 of level,
# support-margin ratio 0.8 or more at every PP, 2 steps without training at the end) against 2.
# A parameter overlay for run_stack.py / sweep.py / climb_trace.py, run from the project root:
#   python scripts/run_stack.py climb --slope 5 --params ros2_ws/src/sd2_learning/config/landing_restop.yaml
adaptive_unit:
  ros__parameters:
    su_landing_restop: true
    su_landing_restop_max_deg: 90.0   # deg per joint and landing: all of the stop (1 deg: measured, fewer meet the margin)
