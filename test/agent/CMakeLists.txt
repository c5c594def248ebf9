# Agent-layer tests: gtest units of the execution layer, and end-to-end scenario tests that run
# real processes (roscore, sim_ode, robot_agent, lcm-logger through iq_run).
if(IQ_BUILD_SIMULATION)
  add_executable(exec_tests exec_test.cpp)
  target_link_libraries(exec_tests PRIVATE iq_exec iq_agent iq_core yaml-cpp::yaml-cpp GTest::gtest_main iq_warnings)
  target_compile_definitions(exec_tests PRIVATE IQ_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
  gtest_discover_tests(exec_tests DISCOVERY_MODE PRE_TEST)
endif()
