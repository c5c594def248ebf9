# robot_agent: the IQ-ASyMTRe reasoning core (no ROS, no LCM), and its command-line tools.

add_library(iq_core STATIC
  src/core/information.cpp
  src/core/rule_parser.cpp
  src/core/solution_space.cpp
  src/core/min_iis.cpp
  src/core/config.cpp
  src/core/instantiation.cpp
  src/core/iq_measure.cpp
  src/core/motion.cpp
  src/core/se2.cpp
  src/core/info_value.cpp
  src/core/conversions.cpp
  src/core/solution_tree.cpp
)
# Parsing stays out of iq_core's public interface: its headers need only iq/yaml/error.hpp (no
# yaml-cpp), and the YAML reader and yaml-cpp are private (link-only, as iq_core is static).
target_include_directories(iq_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                          $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/common/include>
                                          $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(iq_core PUBLIC Eigen3::Eigen PRIVATE iq_yaml yaml-cpp::yaml-cpp $<BUILD_INTERFACE:iq_warnings>)

add_executable(iq_reason tools/iq_reason.cpp)
target_link_libraries(iq_reason PRIVATE iq_core CLI11::CLI11 nlohmann_json::nlohmann_json iq_warnings)

add_executable(core_bench tools/core_bench.cpp)
target_link_libraries(core_bench PRIVATE iq_core benchmark::benchmark iq_warnings)
target_compile_definitions(core_bench PRIVATE IQ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The distributed layer (Alg. 2 over a Transport; LCM adapter; the in-memory bus of the tests).
add_library(iq_agent STATIC
  src/agent/coalition_agent.cpp
  src/agent/agent_counters.cpp
  src/agent/coalition_search.cpp
  src/agent/helper_provisions.cpp
  src/agent/info_store.cpp
  src/agent/membership_monitor.cpp
  src/agent/problem.cpp
  src/agent/setup_negotiation.cpp
  src/agent/lcm_transport.cpp
  src/agent/wire_codec.cpp
  src/agent/memory_bus.cpp
)
target_include_directories(iq_agent PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(iq_agent PUBLIC iq_core iq_lcmtypes iq_net PRIVATE iq_warnings)

# Execution layer and the ROS node need the simulator's perception library and ROS.
if(IQ_BUILD_SIMULATION)
  add_subdirectory(exec)
  add_subdirectory(node)
endif()

add_executable(agent_bench tools/agent_bench.cpp)
target_link_libraries(agent_bench PRIVATE iq_agent CLI11::CLI11 iq_warnings)
target_compile_definitions(agent_bench PRIVATE IQ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(IQ_BUILD_ALLOCATION)  # the PNG plot uses the shared plotting code in auctioneer/tools
  target_link_libraries(agent_bench PRIVATE iq_plot)
  target_compile_definitions(agent_bench PRIVATE IQ_HAVE_PLOT=1)
endif()

# Alg. 12: the robot side of the auction, on top of the agent and the auction client.
if(IQ_BUILD_ALLOCATION)
  add_library(iq_bidder STATIC src/agent/task_bidder.cpp)
  target_link_libraries(iq_bidder PUBLIC iq_agent iq_auction PRIVATE iq_lcmtypes iq_warnings)
  # Alg. 12 around Alg. 7: a won task executed and its end reported (the node's auction session).
  add_library(iq_exec_auction STATIC exec/src/auction_session.cpp)
  target_link_libraries(iq_exec_auction PUBLIC iq_exec iq_bidder PRIVATE iq_warnings)
endif()

# Table 7.17: feasible coalitions from capabilities (and by geometry with --world).
add_executable(iq_feasible tools/iq_feasible.cpp)
target_link_libraries(iq_feasible PRIVATE iq_core iq_yaml CLI11::CLI11 nlohmann_json::nlohmann_json yaml-cpp::yaml-cpp iq_warnings)
# Table 7.4: possible and executable two-robot coalitions and their costs, by geometry.
add_executable(iq_table7_4 tools/iq_table7_4.cpp)
target_link_libraries(iq_table7_4 PRIVATE iq_core iq_yaml CLI11::CLI11 nlohmann_json::nlohmann_json yaml-cpp::yaml-cpp iq_warnings)
# Table 7.17: the table, CSV and bar chart from iq_run reports and iq_feasible outputs.
add_executable(iq_table7_17_summary tools/iq_table7_17_summary.cpp)
target_link_libraries(iq_table7_17_summary PRIVATE iq::opencv CLI11::CLI11 nlohmann_json::nlohmann_json iq_warnings)
