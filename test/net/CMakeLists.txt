# iq_net alone: the authenticated envelope (pure functions, no clock, no network), label agent_unit.
add_executable(net_auth_tests net_auth_test.cpp)
target_link_libraries(net_auth_tests PRIVATE iq_net GTest::gtest_main iq_warnings)
gtest_discover_tests(net_auth_tests DISCOVERY_MODE PRE_TEST TEST_PREFIX "net."
                     PROPERTIES LABELS agent_unit)
