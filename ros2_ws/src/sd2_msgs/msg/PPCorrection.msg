# A primitive-point correction from the adaptive unit: one training step's
# joint change (paper STEP 8), added to PP `pp` by the gait memory.
uint8 MODE_STATIC=0             # applied to the held PP at once
uint8 MODE_PSEUDO_DYNAMIC=1     # applied during the first half of a phase, faded out over the second
uint8 REQUEST_NONE=0            # no change to the walk
uint8 REQUEST_HOLD=1            # climb (sensor unit): PP `pp` reads off its level X/L: hold it from this setpoint on
uint8 REQUEST_RELEASE=2         # climb: PP `pp` is learned (after `delta` is applied): walk on with it
std_msgs/Header header          # stamp: time of the foot-force reading this correction answers
uint8 mode                      # MODE_STATIC or MODE_PSEUDO_DYNAMIC
uint8 pp                        # 0..7, PP the change belongs to
uint32 training_step            # adaptive-unit training step that produced it
string[] name                   # joint names, same order as delta
float64[] delta                 # rad, change of each joint's PP angle in this step (zero if none)
uint8 request                   # REQUEST_*: applied after delta, before the setpoint of this stamp is emitted
