# iq_yaml: the one YAML reader (typed getters, range checks, unknown keys, FILE:LINE errors)
# shared by every loader. It depends on yaml-cpp only, so iq_core, iq_perception, iq_sim and
# iq_auction all link it without a cycle.
add_library(iq_yaml STATIC src/reader.cpp)
target_include_directories(iq_yaml PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                          $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(iq_yaml PUBLIC yaml-cpp::yaml-cpp PRIVATE $<BUILD_INTERFACE:iq_warnings>)

# iq_net: seeded message-fault injection on receive (loss, delay, duplication, reordering) and the
# authenticated envelope of every inter-robot and auction message (libsodium crypto_auth), used by
# the robots' transport, the auction client, the auctioneer and the run's readers.
add_library(iq_net STATIC src/net_faults.cpp src/net_auth.cpp)
target_include_directories(iq_net PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(iq_net PRIVATE iq::sodium $<BUILD_INTERFACE:iq_warnings>)

# Google Benchmark timings of the envelope (docs/results/reliability.md, "Authenticated messages").
add_executable(net_auth_gbench tools/net_auth_gbench.cpp)
target_link_libraries(net_auth_gbench PRIVATE iq_net benchmark::benchmark $<BUILD_INTERFACE:iq_warnings>)
