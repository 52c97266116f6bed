"""What every sd2 node shares (no simulator, no MuJoCo).

The robot's joint order (`robot`), the parameter layer (`params`), atomic
files and JSON without NaN (`fileio`), relative topic names (`topics`), the
pairing of foot forces with gait states (`ticks`), the DDS discovery default
(`discovery`); only `ros_utils` imports rclpy.
"""
