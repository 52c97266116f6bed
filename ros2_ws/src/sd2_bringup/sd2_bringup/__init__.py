"""sd2_bringup: recording (rosbag2-layout MCAP), bag analysis and launch tooling.

The cores (`mcap_bag`, `bag_analysis`) import no ROS module; `recorder_node`
is the rclpy shell.
"""
