# iq_exec: the execution layer of IQ-ASyMTRe+ (no ROS): motor schemas, Algorithm 3 (formation
# control for sensor constraints), Algorithm 7 (the main loop with Alg. 4 and relaxation), and the
# adapters from raw sensing to information payloads (marker geometry, GPS/odometry registration).
add_library(iq_exec STATIC
  src/motor_schemas.cpp
  src/formation_control.cpp
  src/iq_execution.cpp
  src/ms_registry.cpp
  src/push_box.cpp
  src/track.cpp
  src/explore.cpp
  src/robot_io.cpp
  src/task_session.cpp
  src/localization.cpp)
target_include_directories(iq_exec PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(iq_exec PUBLIC iq_agent iq_core Eigen3::Eigen nlohmann_json::nlohmann_json PRIVATE iq_yaml yaml-cpp::yaml-cpp iq_warnings)
