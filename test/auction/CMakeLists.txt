# Tests of the auction layer (auctioneer/src/auction, Zhang 2012 Ch. 6).
#
# Protocol pieces, the bids-to-allocation adapter, the tasks file and AuctionClient's validation:
# deterministic, no sockets (the client is fed the bytes LCM would deliver); label agent_unit.
add_executable(auction_protocol_tests protocol_test.cpp)
target_link_libraries(auction_protocol_tests PRIVATE iq_auction GTest::gtest_main iq_warnings)
target_compile_definitions(auction_protocol_tests PRIVATE IQ_TASKS_DIR="${PROJECT_SOURCE_DIR}/config/tasks")
gtest_discover_tests(auction_protocol_tests DISCOVERY_MODE PRE_TEST TEST_PREFIX "auction."
                     PROPERTIES LABELS agent_unit)

# The real `auctioneer` process with AuctionClients over real LCM multicast on loopback, one port
# per test (UniqueUrl) so tests can run in parallel.
add_executable(auction_tests auctioneer_process_test.cpp)
target_link_libraries(auction_tests PRIVATE iq_auction GTest::gtest_main iq_warnings)
target_compile_definitions(auction_tests PRIVATE
  IQ_AUCTIONEER="$<TARGET_FILE:auctioneer>"
  IQ_TASKS_DIR="${PROJECT_SOURCE_DIR}/config/tasks")
add_dependencies(auction_tests auctioneer)
gtest_discover_tests(auction_tests DISCOVERY_MODE PRE_TEST TEST_PREFIX "auction.")

# The auctioneer's journal (issue 15, item 4): file format, replay and kill/restart at every
# record, in simulated time with a scripted team; no sockets. Label agent_unit.
add_executable(auction_journal_tests journal_test.cpp)
target_link_libraries(auction_journal_tests PRIVATE iq_auction GTest::gtest_main iq_warnings)
gtest_discover_tests(auction_journal_tests DISCOVERY_MODE PRE_TEST TEST_PREFIX "auction."
                     PROPERTIES LABELS agent_unit)
