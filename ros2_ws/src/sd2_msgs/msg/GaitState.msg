# Where the gait memory is in the static gait (paper section 2.2). A step has
# 8 phases; phase k moves linearly from PP(k-1) to PP(k); PP k is the posture at
# the end of phase k, PP0 the end of phase 8.
std_msgs/Header header          # stamp: time of the setpoint this state belongs to
uint8 pp                        # 0..7, the PP the current phase moves towards (= phase mod 8)
uint8 phase                     # 1..8
uint16 setpoint_index           # 0..setpoints_per_phase-1, index of the setpoint within the phase
uint16 setpoints_per_phase      # 250 by default
uint32 step_count               # complete steps (8 phases) walked so far
float64 setpoint_period         # s, time between setpoints
string gait_id                  # name of the gait in use, e.g. "level" or "slope_+5.0deg"
bool learned                    # true if the gait was learned (not designed)
float64 gait_slope_deg          # deg, slope the gait was made for (NaN if unknown)
bool holding                    # true while the gait is held at a PP (static learning)
