# Tests of the distributed layer (robot_agent/src/agent).
#
# Deterministic unit tests (label agent_unit): the agents on the in-memory bus (MemoryBus) in
# simulated time, no sockets and no sleeps; `ctest -L agent_unit` runs them (with the auction
# protocol tests of test/auction).
add_executable(agent_core_tests coalition_agent_test.cpp memory_bus_test.cpp)
target_link_libraries(agent_core_tests PRIVATE iq_agent iq_lcmtypes GTest::gtest_main iq_warnings)
target_compile_definitions(agent_core_tests PRIVATE IQ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(agent_core_tests DISCOVERY_MODE PRE_TEST TEST_PREFIX "agent_core."
                     PROPERTIES LABELS agent_unit)
add_test(NAME agent_core.agent_bench_help COMMAND agent_bench --help)
# The agent's parts alone (their private headers in robot_agent/src/agent), label agent_unit.
add_executable(agent_parts_tests agent_parts_test.cpp)
target_include_directories(agent_parts_tests PRIVATE ${PROJECT_SOURCE_DIR}/robot_agent/src/agent)
target_link_libraries(agent_parts_tests PRIVATE iq_agent GTest::gtest_main iq_warnings)
target_compile_definitions(agent_parts_tests PRIVATE IQ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(agent_parts_tests DISCOVERY_MODE PRE_TEST TEST_PREFIX "agent_core."
                     PROPERTIES LABELS agent_unit)

# The real LcmTransport: UDP multicast on loopback, its own port (label agent_lcm).
add_executable(lcm_transport_tests lcm_transport_test.cpp)
target_link_libraries(lcm_transport_tests PRIVATE iq_agent iq_lcmtypes iq::lcm GTest::gtest_main iq_warnings)
target_compile_definitions(lcm_transport_tests PRIVATE IQ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(lcm_transport_tests DISCOVERY_MODE PRE_TEST TEST_PREFIX "agent_core."
                     PROPERTIES LABELS agent_lcm)

if(IQ_BUILD_ALLOCATION)
  # Alg. 11 + 12 on the bus: the Auctioneer class in-process and AuctionClients on the bus.
  add_executable(task_bidder_tests task_bidder_test.cpp)
  target_link_libraries(task_bidder_tests PRIVATE iq_bidder iq_exec_auction iq_lcmtypes nlohmann_json::nlohmann_json GTest::gtest_main iq_warnings)
  target_compile_definitions(task_bidder_tests PRIVATE IQ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(task_bidder_tests DISCOVERY_MODE PRE_TEST TEST_PREFIX "agent_core."
                       PROPERTIES LABELS agent_unit)
  # The same scenarios with the real `auctioneer` process over real LCM (ports 7721, 7722).
  add_executable(task_bidder_process_tests task_bidder_process_test.cpp)
  target_link_libraries(task_bidder_process_tests PRIVATE iq_bidder nlohmann_json::nlohmann_json GTest::gtest_main iq_warnings)
  target_compile_definitions(task_bidder_process_tests PRIVATE IQ_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             IQ_AUCTIONEER="$<TARGET_FILE:auctioneer>")
  add_dependencies(task_bidder_process_tests auctioneer)
  gtest_discover_tests(task_bidder_process_tests DISCOVERY_MODE PRE_TEST TEST_PREFIX "agent_core.process."
                       PROPERTIES LABELS agent_lcm)
endif()
# Table 7.17: iq_feasible's capability-only count on a real configuration, and its bad-input error.
add_test(NAME agent_core.iq_feasible_pairs
         COMMAND ${CMAKE_COMMAND} -DIQ_FEASIBLE=$<TARGET_FILE:iq_feasible>
                 -DSCENARIO=${PROJECT_SOURCE_DIR}/config/scenarios/table7_17_1.yaml
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/iq_feasible_pairs.json
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/iq_feasible_check.cmake)
set_tests_properties(agent_core.iq_feasible_pairs PROPERTIES TIMEOUT 300)
add_test(NAME agent_core.iq_feasible_help COMMAND iq_feasible --help)
# Table 7.4 (Fig. 7.1): possible / executable two-robot coalitions and their costs, by geometry.
add_test(NAME agent_core.iq_table7_4_counts
         COMMAND ${CMAKE_COMMAND} -DIQ_TABLE74=$<TARGET_FILE:iq_table7_4>
                 -DSCENARIO=${PROJECT_SOURCE_DIR}/config/scenarios/table7_4.yaml
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/iq_table7_4.json
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/iq_table7_4_check.cmake)
add_test(NAME agent_core.iq_table7_4_help COMMAND iq_table7_4 --help)
add_test(NAME agent_core.iq_table7_17_summary_help COMMAND iq_table7_17_summary --help)
# Table 7.17: Exec. as the union of the followers' executable member sets, not the sum of counts.
add_test(NAME agent_core.iq_table7_17_union
         COMMAND ${CMAKE_COMMAND} -DSUMMARY=$<TARGET_FILE:iq_table7_17_summary>
                 -DDIR=${CMAKE_CURRENT_BINARY_DIR}/t717_union -P ${CMAKE_CURRENT_SOURCE_DIR}/iq_table7_17_union_check.cmake)
