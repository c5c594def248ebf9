# robot_agent: the IQ-ASyMTRe reasoning core (no ROS, no LCM), and its command-line tools.

add_library(iq_core STATIC
  src/core/information.cpp
  src/core/rule_parser.cpp
)
target_include_directories(iq_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(iq_core PUBLIC Eigen3::Eigen yaml-cpp::yaml-cpp PRIVATE iq_warnings)
