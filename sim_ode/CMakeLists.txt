# The simulator: world loading, ODE physics, OSMesa rendering, ray-cast laser, fault injection
# (iq_sim, no ROS), and the roscpp node sim_ode (ROS headers only in src/ros_bridge.cpp).
add_library(iq_sim STATIC
  src/world.cpp
  src/physics.cpp
  src/renderer.cpp
  src/image_io.cpp
  src/simulator.cpp)
target_include_directories(iq_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(iq_sim
  PUBLIC iq_perception iq_yaml Eigen3::Eigen
  PRIVATE yaml-cpp::yaml-cpp iq::ode iq::osmesa iq::apriltag iq::opencv iq_warnings)

add_executable(perception_probe src/perception_probe.cpp)
target_link_libraries(perception_probe PRIVATE iq_sim iq_perception nlohmann_json::nlohmann_json
                                               CLI11::CLI11 iq_warnings)

add_executable(perception_bench src/perception_bench.cpp)
target_link_libraries(perception_bench PRIVATE iq_sim iq_perception nlohmann_json::nlohmann_json
                                               CLI11::CLI11 iq::opencv iq_warnings)
target_compile_definitions(perception_bench PRIVATE IQ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(sim_ode src/ros_bridge.cpp src/ground_truth_lcm.cpp)
target_link_libraries(sim_ode PRIVATE iq_sim iq::ros iq::lcm iq_lcmtypes CLI11::CLI11 iq_warnings)


# A C++ subscriber on every image and scan topic, for the simulator density benchmark
# (scripts/sim_density.sh; ROS headers only in this file).
add_executable(sim_topic_sink src/topic_sink.cpp)
target_link_libraries(sim_topic_sink PRIVATE iq::ros nlohmann_json::nlohmann_json CLI11::CLI11 iq_warnings)
