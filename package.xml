<?xml version="1.0"?>
<!-- ROS 1 package manifest of the whole stack. roslaunch/rostest find its nodes through it: in a
     checkout with the repository root on ROS_PACKAGE_PATH (build/bin/...), and when installed
     (the Debian packages of docs/deploy.md) as /usr/share/iq_coalition/package.xml with the nodes
     in /usr/lib/iq_coalition/. The build itself is plain CMake (no catkin workspace); every
     non-ROS dependency below is a rosdep key (ros/rosdistro rosdep/base.yaml), and
     scripts/install_deps.sh installs the Debian packages they resolve to. -->
<package format="2">
  <name>iq_coalition</name>
  <version>0.1.0</version>
  <description>Coalition formation and execution in multi-robot tasks (IQ-ASyMTRe, Zhang 2012):
    robot agents, auctioneer, ODE/OSMesa simulator and AprilTag/PCL perception.</description>
  <maintainer email="developers@iq-coalition.org">iq_coalition developers</maintainer>
  <license>BSD</license>

  <buildtool_depend>cmake</buildtool_depend>
  <buildtool_depend>pkg-config</buildtool_depend>

  <!-- ROS 1 (the node shells of robot_agent and sim_ode) -->
  <depend>roscpp</depend>
  <depend>rosconsole</depend>
  <depend>std_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_msgs</depend>
  <exec_depend>roslaunch</exec_depend>
  <exec_depend>rosout</exec_depend>
  <exec_depend>rostopic</exec_depend>
  <exec_depend>rosparam</exec_depend>

  <!-- the inter-robot bus (lcm-gen at build time; lcm-logger at run time) -->
  <depend>liblcm-dev</depend>
  <depend>libglib-dev</depend>
  <!-- reasoning core, configs, tools -->
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <depend>nlohmann-json-dev</depend>
  <build_depend>cli11</build_depend>
  <depend>spdlog</depend>
  <depend>fmt</depend>
  <!-- task allocation: the exact optimum (CBC) -->
  <depend>coinor-libcbc-dev</depend>
  <depend>coinor-libcgl-dev</depend>
  <depend>coinor-libosi-dev</depend>
  <depend>coinor-libclp-dev</depend>
  <depend>coinor-libcoinutils-dev</depend>
  <!-- perception and simulation -->
  <depend>libopencv-dev</depend>
  <depend>apriltag</depend>
  <depend>libpcl-all-dev</depend>
  <depend>opende</depend>
  <depend>libosmesa6-dev</depend>

  <test_depend>rostest</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>libgmock-dev</test_depend>
  <test_depend>benchmark</test_depend>
</package>
