<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>sd2_bringup</name>
  <version>0.1.0</version>
  <description>Stack launcher (every node as its own process), scenarios, batch runner (the cores in one loop), run monitor and gait design for the SD-2 graph.</description>
  <maintainer email="dev@example.com">sd2 developers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>sd2_bag</exec_depend>
  <exec_depend>sd2_common</exec_depend>
  <exec_depend>sd2_msgs</exec_depend>
  <exec_depend>sd2_sim</exec_depend>
  <exec_depend>sd2_control</exec_depend>
  <exec_depend>sd2_learning</exec_depend>
  <exec_depend>std_srvs</exec_depend>
  <exec_depend>python3-mujoco</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>

  <test_depend>ament_flake8</test_depend>
  <test_depend>ament_pep257</test_depend>
  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
