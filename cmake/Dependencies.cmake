# Every third-party dependency of the stack, found once, exposed as an imported target.
# All of them come from Debian 12 packages installed by scripts/install_deps.sh.

find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)

# --- header-only / small libraries -----------------------------------------------------------
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)

if(NOT TARGET yaml-cpp::yaml-cpp)
  add_library(yaml-cpp::yaml-cpp INTERFACE IMPORTED)
  target_link_libraries(yaml-cpp::yaml-cpp INTERFACE yaml-cpp)
endif()

# --- inter-robot bus ------------------------------------------------------------------------
pkg_check_modules(LCM REQUIRED IMPORTED_TARGET lcm)
add_library(iq::lcm ALIAS PkgConfig::LCM)
# libsodium: crypto_auth of the message envelope (common/include/iq/net/auth.hpp)
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)
add_library(iq::sodium ALIAS PkgConfig::SODIUM)
find_program(LCM_GEN lcm-gen REQUIRED)
find_program(LCM_LOGGER lcm-logger REQUIRED)
find_program(LCM_LOGPLAYER lcm-logplayer REQUIRED)

# --- optimisation (exact optimum of the allocation problems) -------------------------------
pkg_check_modules(CBC REQUIRED IMPORTED_TARGET cbc osi-cbc)
add_library(iq::cbc ALIAS PkgConfig::CBC)

# --- vision, point clouds, physics, rendering ---------------------------------------------
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
add_library(iq_opencv INTERFACE)
target_include_directories(iq_opencv SYSTEM INTERFACE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(iq_opencv INTERFACE ${OpenCV_LIBS})
add_library(iq::opencv ALIAS iq_opencv)

pkg_check_modules(APRILTAG REQUIRED IMPORTED_TARGET apriltag)
add_library(iq_apriltag INTERFACE)
target_link_libraries(iq_apriltag INTERFACE PkgConfig::APRILTAG)
target_include_directories(iq_apriltag SYSTEM INTERFACE /usr/include/apriltag)
add_library(iq::apriltag ALIAS iq_apriltag)

pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
add_library(iq::ode ALIAS PkgConfig::ODE)

pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
add_library(iq::osmesa ALIAS PkgConfig::OSMESA)

# PCL is heavy: only perception's point-cloud translation unit includes it.
find_package(PCL 1.12 REQUIRED COMPONENTS common search kdtree segmentation filters)
add_library(iq_pcl INTERFACE)
target_include_directories(iq_pcl SYSTEM INTERFACE ${PCL_INCLUDE_DIRS})
# Only the components perception uses (not ${PCL_LIBRARIES}, which drags in VTK and Qt).
target_link_libraries(iq_pcl INTERFACE ${PCL_COMMON_LIBRARIES} ${PCL_SEARCH_LIBRARIES}
                      ${PCL_KDTREE_LIBRARIES} ${PCL_SEGMENTATION_LIBRARIES} ${PCL_FILTERS_LIBRARIES})
target_compile_definitions(iq_pcl INTERFACE ${PCL_DEFINITIONS})
add_library(iq::pcl ALIAS iq_pcl)

# --- ROS 1 (Debian's roscpp; found through pkg-config, no catkin workspace needed) -----------
pkg_check_modules(ROS REQUIRED IMPORTED_TARGET roscpp rosconsole roscpp_serialization rostime
                  std_msgs sensor_msgs geometry_msgs nav_msgs rosgraph_msgs tf2_ros tf2_msgs)
add_library(iq_ros INTERFACE)
target_link_libraries(iq_ros INTERFACE PkgConfig::ROS)
add_library(iq::ros ALIAS iq_ros)
find_program(ROSTEST_EXECUTABLE rostest PATHS /usr/bin NO_DEFAULT_PATH)
find_program(ROSCORE_EXECUTABLE roscore PATHS /usr/bin NO_DEFAULT_PATH)
