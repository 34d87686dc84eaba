<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>tplatform_core</name>
  <version>0.1.0</version>
  <description>What the T-Platform packages share: the parameter declarations, topic names, the platform model of Section III (eqs. (1)-(17)) with its generated kernels, rosbag2 I/O with the project's messages, and the rclpy adapters of the nodes (entry point, declared parameters, draining subscriptions, diagnostics).</description>
  <maintainer email="maintainers@tplatform.example.org">T-Platform maintainers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <exec_depend>builtin_interfaces</exec_depend>
  <exec_depend>rcl_interfaces</exec_depend>
  <exec_depend>ament_index_python</exec_depend>
  <exec_depend>tplatform_interfaces</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-sympy</exec_depend>
  <exec_depend>python3-numba</exec_depend>
  <!-- rosbags and mcap have no Ubuntu package: their rosdep keys (rosdistro python.yaml)
       are pip keys, which rosdep installs with pip. rosdistro has no key for mcap itself;
       mcap-ros2-support is the key whose pip package depends on it (bagio.salvage reads
       damaged MCAP files with mcap's stream reader). -->
  <exec_depend>python3-rosbags-pip</exec_depend>
  <exec_depend>mcap-ros2-support</exec_depend>

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
