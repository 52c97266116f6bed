<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>sd2_bag</name>
  <version>0.1.0</version>
  <description>Recording and reading the SD-2 graph's bag without rosbag2: a rosbag2-layout MCAP writer with crash recovery, the recorder node, replay, and the run analysis (X/L traces, training traces, figures).</description>
  <maintainer email="dev@example.com">sd2 developers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>rcl_interfaces</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>sd2_common</exec_depend>
  <exec_depend>sd2_control</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <!-- mcap==1.6.0 and mcap-ros2-support==0.6.0 have no rosdep key: pinned in requirements.txt -->

  <test_depend>ament_flake8</test_depend>
  <test_depend>ament_pep257</test_depend>
  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
