<?xml version="1.0"?>
<!-- ROS 1 package manifest of the whole stack, so that roslaunch/rostest find its nodes (for
     example build/bin/sim_ode) when ROS_PACKAGE_PATH includes the repository root. The build
     itself is plain CMake (no catkin workspace). -->
<package format="2">
  <name>iq_coalition</name>
  <version>0.1.0</version>
  <description>Coalition formation and execution in multi-robot tasks (IQ-ASyMTRe, Zhang 2012):
    robot agents, auctioneer, ODE/OSMesa simulator and AprilTag/PCL perception.</description>
  <maintainer email="dev@example.org">iq_coalition developers</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>rosconsole</depend>
  <depend>std_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_msgs</depend>
  <test_depend>rostest</test_depend>
</package>
