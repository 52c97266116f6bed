<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>sd2_learning</name>
  <version>0.1.0</version>
  <description>The adaptive unit of Salatian, Yi and Zheng (1997): neural reinforcement learning of slope gaits from toe-heel force differences.</description>
  <maintainer email="dev@example.com">sd2 developers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>sd2_msgs</exec_depend>
  <exec_depend>sd2_control</exec_depend>
  <exec_depend>sd2_common</exec_depend>
  <exec_depend>python3-numpy</exec_depend>

  <test_depend>ament_flake8</test_depend>
  <test_depend>ament_pep257</test_depend>
  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
