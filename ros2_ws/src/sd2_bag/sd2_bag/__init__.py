"""sd2_bag: the run's bag in the rosbag2 layout (MCAP), without rosbag2.

`mcap_bag` (writer, metadata.yaml, tolerant reading, recovery) and the
analysis (`analysis` numbers, `plots` figures, `report` both) import no ROS
module; `recorder_node` and `replay` are the rclpy shells.
"""
