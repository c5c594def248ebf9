# auctioneer: the task-allocation library (ST-MR-IA, ST-MR-IA-TD; Zhang 2012, Ch. 5) and its tools.
# No ROS, no LCM in iq_alloc.

add_library(iq_alloc STATIC
  src/problem.cpp
  src/assignment_space.cpp
  src/greedy.cpp
  src/allocation.cpp
  src/optimum.cpp
  src/instance_io.cpp
  src/generators.cpp
  src/stats.cpp
  src/memory.cpp
  src/fleet.cpp
)
target_include_directories(iq_alloc PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(iq_alloc PUBLIC nlohmann_json::nlohmann_json PRIVATE iq::cbc $<BUILD_INTERFACE:iq_warnings>)

add_executable(iq_alloc_cli tools/iq_alloc.cpp)
set_target_properties(iq_alloc_cli PROPERTIES OUTPUT_NAME iq_alloc)
target_link_libraries(iq_alloc_cli PRIVATE iq_alloc CLI11::CLI11 iq_warnings)


# Line plots as PNG (OpenCV), shared by the bench tools of the stack.
add_library(iq_plot STATIC tools/plot.cpp)
target_include_directories(iq_plot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tools)
target_link_libraries(iq_plot PUBLIC iq::opencv PRIVATE iq_warnings)

# The experiments of Sec. 7.3 and 7.4 (CSV, PNG plots through OpenCV, markdown) and the speed targets.
add_executable(alloc_bench tools/alloc_bench.cpp)
target_link_libraries(alloc_bench PRIVATE iq_alloc iq_plot CLI11::CLI11 iq_warnings)

# Google Benchmark timings of the heuristics and the optimum.
add_executable(alloc_gbench tools/alloc_gbench.cpp)
target_link_libraries(alloc_gbench PRIVATE iq_alloc benchmark::benchmark iq_warnings)

# The auction layer (Zhang 2012, Ch. 6): robot-side AuctionClient (Alg. 12), the transport-neutral
# Auctioneer (Alg. 11), the bids-to-ST-MR-IA adapter, the tasks file; LCM lives here, not in iq_alloc.
add_library(iq_auction STATIC
  src/auction/protocol.cpp
  src/auction/auction_client.cpp
  src/auction/bid_allocation.cpp
  src/auction/task_file.cpp
  src/auction/auctioneer.cpp
  src/auction/journal.cpp
)
target_include_directories(iq_auction PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(iq_auction PUBLIC iq_alloc iq_yaml iq_net iq_lcmtypes iq::lcm nlohmann_json::nlohmann_json
                      PRIVATE yaml-cpp::yaml-cpp spdlog::spdlog iq_warnings)

add_executable(auctioneer tools/auctioneer.cpp)
target_link_libraries(auctioneer PRIVATE iq_auction CLI11::CLI11 spdlog::spdlog iq_warnings)
