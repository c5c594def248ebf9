# The robot_agent roscpp node, and the scenario tools iq_run and iq_replay.
add_library(iq_node_config STATIC src/robot_config.cpp)
target_include_directories(iq_node_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(iq_node_config PUBLIC iq_exec iq_agent iq_perception PRIVATE yaml-cpp::yaml-cpp iq_warnings)

add_executable(robot_agent src/robot_agent_node.cpp)
target_link_libraries(robot_agent PRIVATE iq_node_config iq_exec iq_agent iq_perception iq::ros iq::lcm
                                          iq_lcmtypes CLI11::CLI11 nlohmann_json::nlohmann_json iq_warnings)
