# Per-joint actuator command from the PI controller to the robot (or simulator).
uint8 MODE_VOLTAGE=0    # command is the amplifier output voltage, V (SD-2: -12..12 V)
uint8 MODE_TORQUE=1     # command is the joint torque, N m
std_msgs/Header header  # stamp: time of the joint state this command answers (lockstep key)
uint8 mode              # MODE_VOLTAGE or MODE_TORQUE
string[] name           # joint names, same order as command
float64[] command       # V (MODE_VOLTAGE) or N m (MODE_TORQUE)
