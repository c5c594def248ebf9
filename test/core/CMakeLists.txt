# Unit tests of the reasoning core (robot_agent/core). IQ_SOURCE_DIR lets tests find config/.
add_executable(core_tests
  information_test.cpp
  rule_parser_test.cpp
  solution_space_test.cpp
  min_iis_test.cpp
  config_test.cpp
  instantiation_test.cpp
  iq_measure_test.cpp
  conversions_test.cpp
)
target_link_libraries(core_tests PRIVATE iq_core iq_yaml GTest::gtest_main iq_warnings)
target_compile_definitions(core_tests PRIVATE IQ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(core_tests DISCOVERY_MODE PRE_TEST TEST_PREFIX "core." PROPERTIES LABELS core_unit)

add_test(NAME core.iq_reason_help COMMAND iq_reason --help)
add_test(NAME core.iq_reason_bad_file COMMAND iq_reason ${PROJECT_SOURCE_DIR}/test/core/data/bad_rule.yaml)
set_tests_properties(core.iq_reason_bad_file PROPERTIES WILL_FAIL TRUE)
add_test(NAME core.iq_reason_table7_2_json
         COMMAND iq_reason ${PROJECT_SOURCE_DIR}/config/experiments/table7_2.yaml --json)
set_tests_properties(core.iq_reason_table7_2_json PROPERTIES
  PASS_REGULAR_EXPRESSION "\"num_potential_solutions\": 11")
add_test(NAME core.core_bench_help COMMAND core_bench --help)

add_executable(lcm_types_tests lcm_roundtrip_test.cpp)
target_link_libraries(lcm_types_tests PRIVATE iq_lcmtypes GTest::gtest_main)
gtest_discover_tests(lcm_types_tests DISCOVERY_MODE PRE_TEST TEST_PREFIX "lcm." PROPERTIES LABELS core_unit)
