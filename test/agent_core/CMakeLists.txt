# Tests of the distributed layer (robot_agent/src/agent): real LCM multicast on loopback, one
# port per test so tests can run in parallel.
add_executable(agent_core_tests coalition_agent_test.cpp)
target_link_libraries(agent_core_tests PRIVATE iq_agent iq_lcmtypes GTest::gtest_main iq_warnings)
target_compile_definitions(agent_core_tests PRIVATE IQ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(agent_core_tests DISCOVERY_MODE PRE_TEST TEST_PREFIX "agent_core.")
add_test(NAME agent_core.agent_bench_help COMMAND agent_bench --help)

if(IQ_BUILD_ALLOCATION)
  add_executable(task_bidder_tests task_bidder_test.cpp)
  target_link_libraries(task_bidder_tests PRIVATE iq_bidder nlohmann_json::nlohmann_json GTest::gtest_main iq_warnings)
  target_compile_definitions(task_bidder_tests PRIVATE IQ_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             IQ_AUCTIONEER="$<TARGET_FILE:auctioneer>")
  add_dependencies(task_bidder_tests auctioneer)
  gtest_discover_tests(task_bidder_tests DISCOVERY_MODE PRE_TEST TEST_PREFIX "agent_core.")
endif()

# Table 7.17: iq_feasible's capability-only count on a real configuration, and its bad-input error.
add_test(NAME agent_core.iq_feasible_pairs
         COMMAND ${CMAKE_COMMAND} -DIQ_FEASIBLE=$<TARGET_FILE:iq_feasible>
                 -DSCENARIO=${PROJECT_SOURCE_DIR}/config/scenarios/table7_17_1.yaml
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/iq_feasible_pairs.json
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/iq_feasible_check.cmake)
set_tests_properties(agent_core.iq_feasible_pairs PROPERTIES TIMEOUT 300)
add_test(NAME agent_core.iq_feasible_help COMMAND iq_feasible --help)
add_test(NAME agent_core.iq_table7_17_summary_help COMMAND iq_table7_17_summary --help)
