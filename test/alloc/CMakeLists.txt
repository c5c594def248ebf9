# Tests of the allocation library (auctioneer/, Zhang 2012 Ch. 5) and of its command-line tools.

add_executable(alloc_tests
  test_helpers.cpp
  instance_io_test.cpp
  greedy_test.cpp
  dependencies_test.cpp
  optimum_test.cpp
  stats_test.cpp
  cli_test.cpp
  fleet_test.cpp
)
target_link_libraries(alloc_tests PRIVATE iq_alloc GTest::gtest_main GTest::gmock iq_warnings)
target_compile_definitions(alloc_tests PRIVATE
  IQ_ALLOC_CLI="$<TARGET_FILE:iq_alloc_cli>"
  IQ_ALLOC_BENCH="$<TARGET_FILE:alloc_bench>"
  IQ_ALLOC_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../config/alloc")
add_dependencies(alloc_tests iq_alloc_cli alloc_bench)
gtest_discover_tests(alloc_tests DISCOVERY_MODE PRE_TEST TEST_PREFIX "alloc.")
