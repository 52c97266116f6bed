# Strain-gauge readings under SD-2's feet (paper Fig. 3): one gauge at the toe
# and one at the heel contact point of each foot, normal to the sole. The third
# contact point of each foot carries no gauge.
std_msgs/Header header  # stamp: time of the reading (sim time in simulation)
float64 left_toe        # N, left foot toe gauge
float64 left_heel       # N, left foot heel gauge
float64 right_toe       # N, right foot toe gauge
float64 right_heel      # N, right foot heel gauge
