# The robot_agent roscpp node, and the scenario tools iq_run and iq_replay.
add_library(iq_node_config STATIC src/robot_config.cpp)
target_include_directories(iq_node_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(iq_node_config PUBLIC iq_exec iq_agent iq_perception iq_yaml PRIVATE yaml-cpp::yaml-cpp iq_warnings)

add_executable(robot_agent src/robot_agent_node.cpp)
target_link_libraries(robot_agent PRIVATE iq_node_config iq_exec iq_agent iq_perception iq::ros iq::lcm
                                          iq_lcmtypes CLI11::CLI11 nlohmann_json::nlohmann_json iq_warnings)

# The report of a run (report.json, trajectories.png, timeline.png) from its LCM log, with the
# world and the robots' cameras from the scenario (report_scene.cpp: the world and robot-config
# parsers; run_report.hpp and report_scene.hpp include standard headers and nlohmann only).
add_library(iq_run_report STATIC src/run_report.cpp src/report_scene.cpp src/tracking_metrics.cpp src/monitoring_metrics.cpp)
target_include_directories(iq_run_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(iq_run_report PUBLIC nlohmann_json::nlohmann_json iq_net
                                    PRIVATE iq_sim iq_node_config iq_core iq_yaml iq::lcm iq_lcmtypes iq::opencv
                                            yaml-cpp::yaml-cpp iq_warnings)

add_executable(iq_run src/iq_run.cpp)
# iq_sim: the world parser, for the checks of a task against its world (a box to push, a goal marker).
target_link_libraries(iq_run PRIVATE iq_run_report iq_sim iq_exec iq_core iq_yaml iq::lcm iq_lcmtypes yaml-cpp::yaml-cpp CLI11::CLI11
                             iq_warnings)
add_dependencies(iq_run robot_agent sim_ode)

# The attacker of the authentication test (test/agent/auth_e2e_test.cpp): replays a captured LCM
# log into a live run and forges set-ups, assignments and status with a wrong key.
add_executable(iq_lcm_attack src/iq_lcm_attack.cpp)
target_link_libraries(iq_lcm_attack PRIVATE iq_net iq_agent iq::lcm iq_lcmtypes CLI11::CLI11 iq_warnings)

# Table 7.7 and Fig. 7.16 from tracking runs' report.json (docs/results/tracking.md).
add_executable(iq_tracking_summary src/iq_tracking_summary.cpp)
target_link_libraries(iq_tracking_summary PRIVATE iq_run_report nlohmann_json::nlohmann_json iq::opencv CLI11::CLI11 iq_warnings)

add_executable(iq_replay src/iq_replay.cpp)
target_link_libraries(iq_replay PRIVATE iq_run_report CLI11::CLI11 iq_warnings)

if(IQ_BUILD_ALLOCATION)  # the PNG uses the shared plotting code in auctioneer/tools
  add_executable(iq_column_summary src/iq_column_summary.cpp)
  target_link_libraries(iq_column_summary PRIVATE iq_plot nlohmann_json::nlohmann_json CLI11::CLI11 iq_warnings)
  add_executable(iq_loss_summary src/iq_loss_summary.cpp)
  target_link_libraries(iq_loss_summary PRIVATE iq_plot nlohmann_json::nlohmann_json CLI11::CLI11 iq_warnings)
  add_executable(iq_formation_summary src/iq_formation_summary.cpp)
  target_link_libraries(iq_formation_summary PRIVATE iq_plot iq::lcm iq_lcmtypes iq_yaml
                                                     nlohmann_json::nlohmann_json CLI11::CLI11 iq_warnings)
endif()

# Alg. 12 (robot_agent --auction) needs the allocation library's auction client.
if(IQ_BUILD_ALLOCATION)
  target_link_libraries(robot_agent PRIVATE iq_exec_auction)
  target_compile_definitions(robot_agent PRIVATE IQ_HAVE_BIDDER=1)
endif()
if(IQ_BUILD_ALLOCATION)
  add_dependencies(iq_run auctioneer)  # scenarios with an auction block start it
endif()
