# The adaptive unit after one training step (paper section 3.3, STEPS 0-11).
std_msgs/Header header          # stamp: time of the foot-force reading used
uint32 training_step            # training steps so far in this round
uint32 round                    # training round (1 = first)
uint8 pp                        # 0..7, PP being trained
float64 df                      # N, f_heel - f_toe summed over both feet (eq. 4)
float64 df_bal                  # N, df recorded for this PP on level ground
float64 df_error                # N, df_bal - df (eq. 10, the paper's df_new)
float64 z                       # N, reinforcement signal (eq. 11)
uint8 ud                        # 1 climbing up, 0 climbing down (eqs. 5-6)
uint8 joint                     # chosen joint neuron jn: 1 hip pitch pair, 2 left ankle pitch, 3 right ankle pitch; 0 none
int8 direction                  # +1 increase, -1 decrease the joint angle; 0 none
float64 dq                      # rad, size of the change applied this step (0 if none)
float64[] w                     # joint neuron values w(j, pp), j = 1..3 (3 values, dimensionless)
float64[] v                     # direction neuron values v(ud, j, h, pp) for this pp, index (ud*3 + (j-1))*2 + h (12 values)
float64[] joint_change          # rad, accumulated change of the 8 joints at this PP in this round
bool converged                  # |df - df_bal| < eps
bool active                     # false when learning is disabled or the round ended
