# libFuzzer targets (-DIQ_FUZZ=ON with clang-14; test/fuzz/README.md). Each target drives one
# decoder+validator or one file loader through the function production calls; the ctest label
# `fuzz` runs each for IQ_FUZZ_SECONDS from its seeds.
set(IQ_FUZZ_SECONDS 20 CACHE STRING "seconds each fuzz target runs under ctest -L fuzz")
set(IQ_FUZZ_CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
set(IQ_FUZZ_WORK ${CMAKE_BINARY_DIR}/fuzz)
add_custom_target(iq_fuzz_all)
# Loaders that may let other exceptions out than their documented FILE:LINE error: built with
# IQ_FUZZ_TOLERATE_LOADER_LEAKS, which tolerates yaml-cpp's exceptions and std::ios_base::failure
# (crashes, sanitizer reports and every other exception still fail). Empty since the shared YAML
# reader (iq::yaml) was merged: every loader target must throw its own error
# (test/fuzz/regressions/<target> keeps the inputs that used to escape).
set(IQ_FUZZ_SEED 1 CACHE STRING "libFuzzer -seed of the CI runs (everything random is seeded)")
set(IQ_FUZZ_KNOWN_FAILING ""
    CACHE STRING "loader fuzz targets that tolerate yaml-cpp and ifstream exceptions (known loader bugs)" FORCE)

# iq_add_fuzzer(NAME SOURCE DEFINE LIBS SEED_DIRS): the target fuzz_NAME and its ctest fuzz.NAME,
# which runs it with a corpus in build-fuzz/fuzz/NAME (new inputs) seeded from SEED_DIRS;
# a failing input lands in build-fuzz/fuzz/NAME-crash-*.
function(iq_add_fuzzer name source define libs seeds)
  add_executable(fuzz_${name} ${source})
  target_compile_definitions(fuzz_${name} PRIVATE ${define} IQ_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
  target_include_directories(fuzz_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(fuzz_${name} PRIVATE ${libs} iq_yaml spdlog::spdlog iq_warnings)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(iq_fuzz_all fuzz_${name})
  set(work ${IQ_FUZZ_WORK}/${name})
  # Inputs that once failed (test/fuzz/regressions/NAME) are run first, every time.
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    set(seeds "${seeds} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}")
  endif()
  set(leaks "")
  if(name IN_LIST IQ_FUZZ_KNOWN_FAILING)
    target_compile_definitions(fuzz_${name} PRIVATE IQ_FUZZ_TOLERATE_LOADER_LEAKS)
    # yaml-cpp leaks its read buffer when std::ifstream throws under it (a directory as a file).
    set(leaks "-detect_leaks=0")
  endif()
  add_test(NAME fuzz.${name}
           COMMAND sh -c "mkdir -p ${work} && exec $<TARGET_FILE:fuzz_${name}> -max_total_time=${IQ_FUZZ_SECONDS} -seed=${IQ_FUZZ_SEED} -timeout=20 -rss_limit_mb=2048 -print_final_stats=1 ${leaks} -artifact_prefix=${work}- ${work} ${seeds}")
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 300)
  if(leaks)  # and no leak check at exit either
    set_tests_properties(fuzz.${name} PROPERTIES ENVIRONMENT "ASAN_OPTIONS=halt_on_error=1:abort_on_error=1:detect_leaks=0")
  endif()
endfunction()

# What the agents receive: WireCodec::Dispatch (LcmTransport's handler) into a CoalitionAgent.
foreach(ch info request setup heartbeat)
  string(SUBSTRING ${ch} 0 1 first)
  string(TOUPPER ${first} first)
  string(SUBSTRING ${ch} 1 -1 rest)
  iq_add_fuzzer(agent_${ch} fuzz_agent_wire.cpp "IQ_FUZZ_CHANNEL=iq::agent::k${first}${rest}Channel"
                iq_agent "${IQ_FUZZ_CORPUS}/agent_${ch}")
endforeach()

# The envelope of authenticated messages: AuthReceiver::Open, OpenEnvelope, ParseAuthKey.
iq_add_fuzzer(auth_open fuzz_auth_open.cpp IQ_FUZZ_AUTH iq_net "${IQ_FUZZ_CORPUS}/auth_open")

if(IQ_BUILD_ALLOCATION)
  # What the auctioneer receives: Auctioneer::HandleBid / HandleStatus / HandleHeartbeat.
  iq_add_fuzzer(auctioneer_bid fuzz_auctioneer.cpp IQ_FUZZ_BID iq_auction "${IQ_FUZZ_CORPUS}/auctioneer_bid")
  iq_add_fuzzer(auctioneer_status fuzz_auctioneer.cpp IQ_FUZZ_STATUS iq_auction "${IQ_FUZZ_CORPUS}/auctioneer_status")
  iq_add_fuzzer(auctioneer_heartbeat fuzz_auctioneer.cpp IQ_FUZZ_HEARTBEAT iq_auction "${IQ_FUZZ_CORPUS}/agent_heartbeat")
  # What a robot's AuctionClient (the bidder's side, Alg. 12) receives: AuctionClient::Deliver.
  foreach(ch announce assign status plan)
    string(TOUPPER ${ch} up)
    iq_add_fuzzer(client_${ch} fuzz_auction_client.cpp IQ_FUZZ_${up} iq_auction "${IQ_FUZZ_CORPUS}/client_${ch}")
  endforeach()
  # The tasks file (auctioneer --tasks) and the allocation instance JSON (iq_alloc --instance).
  iq_add_fuzzer(tasks_file fuzz_loader.cpp IQ_FUZZ_TASKS iq_auction "${PROJECT_SOURCE_DIR}/config/tasks")
  iq_add_fuzzer(alloc_instance_json fuzz_loader.cpp IQ_FUZZ_ALLOC_INSTANCE iq_alloc "${PROJECT_SOURCE_DIR}/config/alloc")

  # The seeds of the LCM targets, and a check that the committed ones are still what the wire
  # format encodes.
  add_executable(fuzz_seeds fuzz_seeds.cpp)
  target_compile_definitions(fuzz_seeds PRIVATE IQ_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
  target_link_libraries(fuzz_seeds PRIVATE iq_agent iq_auction spdlog::spdlog iq_warnings)
  add_dependencies(iq_fuzz_all fuzz_seeds)
  add_test(NAME fuzz.seeds_reproduce
           COMMAND sh -c "rm -rf ${IQ_FUZZ_WORK}/seeds && $<TARGET_FILE:fuzz_seeds> ${IQ_FUZZ_WORK}/seeds && diff -r ${IQ_FUZZ_WORK}/seeds ${IQ_FUZZ_CORPUS}")
  set_tests_properties(fuzz.seeds_reproduce PROPERTIES LABELS fuzz)
endif()

# The rules file (Def. 3.2.4) and the reasoning experiment (iq_reason).
iq_add_fuzzer(rules_file fuzz_loader.cpp IQ_FUZZ_RULES iq_core "${PROJECT_SOURCE_DIR}/config/rules")
iq_add_fuzzer(experiment fuzz_loader.cpp IQ_FUZZ_EXPERIMENT iq_core "${PROJECT_SOURCE_DIR}/config/experiments")

if(IQ_BUILD_SIMULATION)
  # The robot config (robot_agent --config), the scenario (as the report reads it), the world
  # (sim_ode --world) and the tag map.
  iq_add_fuzzer(robot_config fuzz_loader.cpp IQ_FUZZ_ROBOT_CONFIG iq_node_config "${PROJECT_SOURCE_DIR}/config/robots")
  iq_add_fuzzer(scenario fuzz_loader.cpp IQ_FUZZ_SCENARIO iq_run_report "${PROJECT_SOURCE_DIR}/config/scenarios")
  iq_add_fuzzer(world fuzz_loader.cpp IQ_FUZZ_WORLD iq_sim "${PROJECT_SOURCE_DIR}/config/worlds")
  iq_add_fuzzer(tag_map fuzz_loader.cpp IQ_FUZZ_TAG_MAP iq_perception "${PROJECT_SOURCE_DIR}/config/tags")
  # The LCM log as iq_replay and iq_run's report read it (ground truth, status, heartbeats).
  iq_add_fuzzer(replay_log fuzz_replay_log.cpp IQ_FUZZ_REPLAY "iq_run_report;iq_lcmtypes" "${IQ_FUZZ_CORPUS}/replay_log")
endif()

# The deterministic unit tests (labels agent_unit and core_unit: no ROS, no LCM sockets, no
# processes), built here with ASan + UBSan as well.
add_custom_target(iq_sanitized_unit_tests)
foreach(t agent_core_tests task_bidder_tests auction_protocol_tests exec_tests core_tests lcm_types_tests
          robot_config_tests)
  if(TARGET ${t})
    add_dependencies(iq_sanitized_unit_tests ${t})
  endif()
endforeach()
