# Unit tests of the shared YAML reader (common/): getters, range checks, unknown keys, lines.
add_executable(yaml_reader_tests reader_test.cpp)
target_link_libraries(yaml_reader_tests PRIVATE iq_yaml GTest::gtest_main iq_warnings)
gtest_discover_tests(yaml_reader_tests DISCOVERY_MODE PRE_TEST TEST_PREFIX "yaml.")
