# Simulator ground truth, for analysis only: never fed to the controller or
# the adaptive unit (a real robot has none of it).
std_msgs/Header header                  # stamp: sim time
float64 slope_deg                       # deg, slope of the ground under the robot (uphill positive)
geometry_msgs/Point com                 # m, whole-body centre of mass, world frame
float64 cog_x_slope                     # m, COG projection (along gravity) onto the ground, distance along the slope (+x uphill)
float64 cog_y                           # m, COG lateral position, world y
float64 left_heel_x_slope               # m, left heel contact point, distance along the slope
float64 right_heel_x_slope              # m, right heel contact point, distance along the slope
float64 foot_length                     # m, toe-to-heel contact distance L
float64 torso_roll                      # rad, torso roll in the world frame
float64 torso_pitch                     # rad, torso pitch in the world frame
float64 torso_yaw                       # rad, torso heading about the world vertical (0: facing +x, up the slope; + left)
bool left_contact                       # left foot touches the ground
bool right_contact                      # right foot touches the ground
float64[] contact_forces                # N, true normal forces [l_toe, l_heel, l_third, r_toe, r_heel, r_third]
geometry_msgs/Point[] support_polygon   # m, world frame, convex hull of the loaded contact points
float64 support_margin                  # m, signed distance of the COG projection inside the support polygon (negative outside)
bool fell                               # a fall was detected
string fall_reason                      # why (empty if not fallen)
