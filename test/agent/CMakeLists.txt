# Agent-layer tests: gtest units of the execution layer, and end-to-end scenario tests that run
# real processes (roscore, sim_ode, robot_agent, lcm-logger through iq_run).
if(IQ_BUILD_SIMULATION)
  add_executable(exec_tests exec_test.cpp)
  target_link_libraries(exec_tests PRIVATE iq_exec iq_agent iq_core iq_yaml yaml-cpp::yaml-cpp nlohmann_json::nlohmann_json GTest::gtest_main iq_warnings)
  target_compile_definitions(exec_tests PRIVATE IQ_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
  gtest_discover_tests(exec_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS agent_unit)
  # Box pushing: the box EPS (laser scan matching), the push-box-to-goal controller, Alg. 7 on it.
  add_executable(push_box_tests push_box_test.cpp)
  target_link_libraries(push_box_tests PRIVATE iq_exec iq_agent iq_core iq_yaml yaml-cpp::yaml-cpp GTest::gtest_main iq_warnings)
  target_compile_definitions(push_box_tests PRIVATE IQ_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
  gtest_discover_tests(push_box_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS agent_unit)
  # The track MS (Table 7.7): target memory, VFH on scans of sim_ode's laser, Algorithm 4's tracker.
  add_executable(track_tests track_test.cpp)
  target_link_libraries(track_tests PRIVATE iq_exec iq_agent iq_core iq_sim iq_yaml yaml-cpp::yaml-cpp GTest::gtest_main iq_warnings)
  target_compile_definitions(track_tests PRIVATE IQ_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
  gtest_discover_tests(track_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS agent_unit)
  # The explore and monitor MS classes (Fig. 7.2) on constructed sightings and laser points.
  add_executable(explore_tests explore_test.cpp)
  target_link_libraries(explore_tests PRIVATE iq_exec iq_agent iq_core GTest::gtest_main iq_warnings)
  gtest_discover_tests(explore_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS agent_unit)
  # The monitoring measures (sensing graph, connectivity, provided positions' error) and picture.
  add_executable(monitoring_tests monitoring_test.cpp)
  target_link_libraries(monitoring_tests PRIVATE iq_run_report iq::opencv GTest::gtest_main iq_warnings)
  gtest_discover_tests(monitoring_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS agent_unit)
  # The robot_agent node's config (hardware.camera and its rig of cameras).
  add_executable(robot_config_tests robot_config_test.cpp)
  target_link_libraries(robot_config_tests PRIVATE iq_node_config yaml-cpp::yaml-cpp GTest::gtest_main iq_warnings)
  target_compile_definitions(robot_config_tests PRIVATE IQ_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
  gtest_discover_tests(robot_config_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS core_unit)
  # The run report's trajectories.png: walls grey, camera views where the cameras look; a
  # scenario or world that does not parse is refused naming its file.
  add_executable(report_tests report_test.cpp)
  target_link_libraries(report_tests PRIVATE iq_run_report iq::lcm iq_lcmtypes iq::opencv GTest::gtest_main iq_warnings)
  target_compile_definitions(report_tests PRIVATE IQ_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
  gtest_discover_tests(report_tests DISCOVERY_MODE PRE_TEST)
  # iq_replay answers --help, and refuses a scenario whose world does not parse, naming the file.
  add_test(NAME iq_tracking_summary_help COMMAND iq_tracking_summary --help)
  set_tests_properties(iq_tracking_summary_help PROPERTIES PASS_REGULAR_EXPRESSION "--figure")
  # iq_loss_summary answers --help and names a run folder without a report (exit 2).
  add_test(NAME iq_loss_summary_help COMMAND iq_loss_summary --help)
  set_tests_properties(iq_loss_summary_help PROPERTIES PASS_REGULAR_EXPRESSION "--out")
  add_test(NAME iq_loss_summary_rejects_missing_report
           COMMAND sh -c "$<TARGET_FILE:iq_loss_summary> /nonexistent/run1 2>&1; echo exit=$?")
  set_tests_properties(iq_loss_summary_rejects_missing_report PROPERTIES
                       PASS_REGULAR_EXPRESSION "/nonexistent/run1/report.json: cannot open.*exit=2")
  add_test(NAME iq_replay_help COMMAND iq_replay --help)
  set_tests_properties(iq_replay_help PROPERTIES PASS_REGULAR_EXPRESSION "--scenario")
  add_test(NAME iq_replay_rejects_bad_world
           COMMAND sh -c "$<TARGET_FILE:iq_replay> ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_report_scenario.yaml --scenario ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_report_scenario.yaml --out /tmp/iq_replay_rejects_bad_world 2>&1; echo exit=$?")
  set_tests_properties(iq_replay_rejects_bad_world PROPERTIES
                       PASS_REGULAR_EXPRESSION "bad_report_world.yaml:[0-9]+: .*exit=2")
  # robot_agent --check refuses a rig with a gap, with its file and line and exit code 2.
  add_test(NAME robot_check_rejects_rig_gap
           COMMAND sh -c "$<TARGET_FILE:robot_agent> --config ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_robot_rig_gap.yaml --check 2>&1; echo exit=$?")
  set_tests_properties(robot_check_rejects_rig_gap PROPERTIES
                       PASS_REGULAR_EXPRESSION "bad_robot_rig_gap.yaml:38: hardware.camera.rig leaves a gap from 30 to 40 deg.*exit=2")
endif()

if(IQ_BUILD_SIMULATION)
  add_executable(e2e_tests e2e_test.cpp)
  target_link_libraries(e2e_tests PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main iq_warnings)
  target_compile_definitions(e2e_tests PRIVATE IQ_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
                                               IQ_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
  add_dependencies(e2e_tests iq_run robot_agent sim_ode)
  if(IQ_BUILD_ALLOCATION)
    add_dependencies(e2e_tests auctioneer)
  endif()
  # One CTest test per scenario, each on its own LCM port (data/*.yaml) and its own roscore port.
  foreach(pair IN ITEMS "e2e_pair_goal:FollowerReachesItsGoalWithTheLeaderItSees"
                        "e2e_kill_helper:HelperKilledMidTaskIsReplaced"
                        "e2e_camera_fault:CameraFaultRelaxesAndStops"
                        "e2e_fig7_1:Fig71EveryFollowerReachesItsGoal"
                        "e2e_fig7_1_auction:AuctionAssignsEachFollowerItsTaskWithTheCoalitionItBid"
                        "e2e_auctioneer_restarts:AuctioneerKilledThreeTimesResumesFromItsJournal"
                        "e2e_robot_restart:RobotKilledAndRestartedRejoinsAndItsOldCoalitionIsReleased"
                        "e2e_auction_winner_restart:AuctionWinnerKilledAndRestartedGetsItsTaskBackAndDoesIt"
                        "e2e_fig7_12_relax:Fig712CameraFaultRelaxesToTheRobotBehindInOneOfThreeRuns"
                        "e2e_localiser_beside:FollowerLocalisedByARobotBesideItReachesItsGoal"
                        "e2e_localiser_behind_swapped:FollowerSeenFromBehindByTheLocaliserReachesItsGoal"
                        "e2e_fig7_9_a_push_box:Fig79aPusherBringsTheBoxWithin03mOfItsGoal"
                        "e2e_fig7_9_c_push_box:Fig79cThePusherGetsTheGoalThroughTheIntermediateRobot"
                        "e2e_fig7_15_push_in_line:Fig715TwoRobotsPushTheBoxInLineFourMetres"
                        "e2e_fig7_34_ims:Fig734TheFollowerWithoutALeaderFindsOneAndEveryTaskIsDone"
                        "e2e_table7_7_track:Table77IqTrackerKeepsTheTargetInViewHalfTheTime"
                        "e2e_fig7_2_monitoring:Fig72TargetsGetAGlobalPositionThroughCoalitions")
    string(REPLACE ":" ";" parts "${pair}")
    list(GET parts 0 name)
    list(GET parts 1 case)
    add_test(NAME ${name} COMMAND e2e_tests --gtest_filter=EndToEnd.${case})
    set_tests_properties(${name} PROPERTIES TIMEOUT 240 LABELS e2e RUN_SERIAL TRUE)
  endforeach()
endif()

# Every scenario shipped in config/scenarios validates: its world loads (sim_ode --check), every
# robot config and task parses (robot_agent --check), the auction's tasks load (auctioneer --check).
if(IQ_BUILD_SIMULATION)
  file(GLOB iq_scenarios CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/config/scenarios/*.yaml
                                           ${PROJECT_SOURCE_DIR}/config/scenarios/variants/*.yaml)
  foreach(scenario IN LISTS iq_scenarios)
    get_filename_component(stem ${scenario} NAME_WE)
    add_test(NAME scenario_check_${stem} COMMAND iq_run --check ${scenario})
    set_tests_properties(scenario_check_${stem} PROPERTIES TIMEOUT 60 LABELS scenario_check)
  endforeach()
  # The monitoring scenario (Fig. 7.2): a monitor target that is not a target of the world, and a
  # misspelt MS class, each refused with its file and line.
  add_test(NAME scenario_check_rejects_monitor_unknown_target
           COMMAND sh -c "$<TARGET_FILE:iq_run> --check ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_scenario_monitor_target.yaml 2>&1; echo exit=$?")
  set_tests_properties(scenario_check_rejects_monitor_unknown_target PROPERTIES LABELS scenario_check
                       PASS_REGULAR_EXPRESSION "bad_scenario_monitor_target.yaml:10: no target 'target9' in world.*exit=2")
  add_test(NAME scenario_check_rejects_monitor_unknown_ms_class
           COMMAND sh -c "$<TARGET_FILE:iq_run> --check ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_scenario_monitor_class.yaml 2>&1; echo exit=$?")
  set_tests_properties(scenario_check_rejects_monitor_unknown_ms_class PROPERTIES LABELS scenario_check
                       PASS_REGULAR_EXPRESSION "unknown MS class 'explorer'.*bad_scenario_monitor_class.yaml:10: robot r4.*exit=2")
  # A broken scenario is refused with its file and line and exit code 2.
  add_test(NAME scenario_check_rejects_unknown_key
           COMMAND sh -c "$<TARGET_FILE:iq_run> --check ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_scenario_unknown_key.yaml 2>&1; echo exit=$?")
  set_tests_properties(scenario_check_rejects_unknown_key PROPERTIES
                       PASS_REGULAR_EXPRESSION "bad_scenario_unknown_key.yaml:5: unknown key 'robts'.*exit=2")
  add_test(NAME scenario_check_rejects_bad_goal_offset
           COMMAND sh -c "$<TARGET_FILE:iq_run> --check ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_scenario_goal_offset.yaml 2>&1; echo exit=$?")
  set_tests_properties(scenario_check_rejects_bad_goal_offset PROPERTIES
                       PASS_REGULAR_EXPRESSION "bad_scenario_goal_offset.yaml:9: key 'robots\\[[0-9]+\\].task.goal_offset': must be \\[x, y\\].*exit=2")
  add_test(NAME scenario_check_rejects_bad_event_action
           COMMAND sh -c "$<TARGET_FILE:iq_run> --check ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_scenario_event.yaml 2>&1; echo exit=$?")
  set_tests_properties(scenario_check_rejects_bad_event_action PROPERTIES
                       PASS_REGULAR_EXPRESSION "bad_scenario_event.yaml:9: key 'events\\[0\\].action': must be one of 'kill' or 'fault' \\(got 'explode'\\).*exit=2")
  add_test(NAME scenario_check_rejects_bad_formation_offset
           COMMAND sh -c "$<TARGET_FILE:iq_run> --check ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_scenario_formation_offset.yaml 2>&1; echo exit=$?")
  set_tests_properties(scenario_check_rejects_bad_formation_offset PROPERTIES
                       PASS_REGULAR_EXPRESSION "bad_scenario_formation_offset.yaml:12: key 'robots\\[1\\].task.offset': must be \\[x, y\\].*exit=2")
  # The summary tools read scenarios through the same reader: file, line, key, exit code 2.
  if(IQ_BUILD_ALLOCATION)
    add_test(NAME formation_summary_rejects_bad_offset
             COMMAND sh -c "$<TARGET_FILE:iq_formation_summary> /nonexistent_run --scenario ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_scenario_formation_offset.yaml --out /tmp 2>&1; echo exit=$?")
    set_tests_properties(formation_summary_rejects_bad_offset PROPERTIES
                         PASS_REGULAR_EXPRESSION "bad_scenario_formation_offset.yaml:12: key 'robots\\[1\\].task.offset': must be \\[x, y\\].*exit=2")
  endif()
  add_test(NAME iq_feasible_rejects_unknown_robot_key
           COMMAND sh -c "$<TARGET_FILE:iq_feasible> ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_scenario_robot_key.yaml 2>&1; echo exit=$?")
  set_tests_properties(iq_feasible_rejects_unknown_robot_key PROPERTIES
                       PASS_REGULAR_EXPRESSION "bad_scenario_robot_key.yaml:9: unknown key 'confg' in robot \\(allowed: id, config.*exit=2")
  # A robot config with a value out of range is refused with its file and line and exit code 2.
  add_test(NAME robot_check_rejects_bad_keep_view_quality
           COMMAND sh -c "$<TARGET_FILE:robot_agent> --config ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_robot_keep_view.yaml --check 2>&1; echo exit=$?")
  set_tests_properties(robot_check_rejects_bad_keep_view_quality PROPERTIES
                       PASS_REGULAR_EXPRESSION "bad_robot_keep_view.yaml:45: key 'execution.keep_view_quality': must be in \\[0, 1\\].*exit=2")
  # An MS class with no registered controller, in a robot config and as a scenario's task.
  add_test(NAME robot_check_rejects_unknown_ms_class
           COMMAND sh -c "$<TARGET_FILE:robot_agent> --config ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_robot_unknown_ms.yaml --check 2>&1; echo exit=$?")
  set_tests_properties(robot_check_rejects_unknown_ms_class PROPERTIES
                       PASS_REGULAR_EXPRESSION "bad_robot_unknown_ms.yaml:18:.*MS class 'push-box-to-nowhere' has no registered controller.*exit=2")
  # track: a tracker that is not registered (in the scenario, and on the command line), a target
  # path that leaves the floor and a target with no tag (the world's line).
  add_test(NAME scenario_check_rejects_unknown_tracker
           COMMAND sh -c "$<TARGET_FILE:iq_run> --check ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_scenario_tracker.yaml 2>&1; echo exit=$?")
  set_tests_properties(scenario_check_rejects_unknown_tracker PROPERTIES
                       PASS_REGULAR_EXPRESSION "bad_scenario_tracker.yaml:9: no tracker 'potential-fields' is registered \\(registered: iq, vfh\\).*exit=2")
  add_test(NAME iq_run_rejects_unknown_tracker_option
           COMMAND sh -c "$<TARGET_FILE:iq_run> --check ${PROJECT_SOURCE_DIR}/config/scenarios/table7_7_config1.yaml --tracker nope 2>&1; echo exit=$?")
  set_tests_properties(iq_run_rejects_unknown_tracker_option PROPERTIES
                       PASS_REGULAR_EXPRESSION "--tracker: no tracker 'nope' is registered \\(registered: iq, vfh\\).*exit=2")
  add_test(NAME scenario_check_rejects_target_path_off_floor
           COMMAND sh -c "$<TARGET_FILE:iq_run> --check ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_scenario_target_off_floor.yaml 2>&1; echo exit=$?")
  set_tests_properties(scenario_check_rejects_target_path_off_floor PROPERTIES
                       PASS_REGULAR_EXPRESSION "bad_target_off_floor.yaml:13: target 'target1': path waypoint 1 .* leaves the floor.*exit=2")
  add_test(NAME scenario_check_rejects_target_without_tag
           COMMAND sh -c "$<TARGET_FILE:iq_run> --check ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_scenario_target_no_tag.yaml 2>&1; echo exit=$?")
  set_tests_properties(scenario_check_rejects_target_without_tag PROPERTIES
                       PASS_REGULAR_EXPRESSION "bad_target_no_tag.yaml:5: target 'target1' has no tag.*exit=2")
  # push-box-to-goal: a box without a tag, and a goal marker the world does not contain.
  add_test(NAME scenario_check_rejects_box_without_tag
           COMMAND sh -c "$<TARGET_FILE:iq_run> --check ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_scenario_box_no_tag.yaml 2>&1; echo exit=$?")
  set_tests_properties(scenario_check_rejects_box_without_tag PROPERTIES
                       PASS_REGULAR_EXPRESSION "bad_scenario_box_no_tag.yaml:8: box 'box2' of world .*bad_box_world.yaml \\(line 16\\) carries no AprilTag.*exit=2")
  add_test(NAME scenario_check_rejects_missing_goal_marker
           COMMAND sh -c "$<TARGET_FILE:iq_run> --check ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_scenario_goal_missing.yaml 2>&1; echo exit=$?")
  set_tests_properties(scenario_check_rejects_missing_goal_marker PROPERTIES
                       PASS_REGULAR_EXPRESSION "bad_scenario_goal_missing.yaml:9: the goal 'goal_far' is not a tagged marker of world .*exit=2")
  # push-box-in-line: a robot without a bumper and without a rule to approximate its contact.
  add_test(NAME scenario_check_rejects_in_line_without_contact
           COMMAND sh -c "$<TARGET_FILE:iq_run> --check ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_scenario_in_line_no_contact.yaml 2>&1; echo exit=$?")
  set_tests_properties(scenario_check_rejects_in_line_without_contact PROPERTIES
                       PASS_REGULAR_EXPRESSION "bad_scenario_in_line_no_contact.yaml:16: robot r2 .*pusher_inline_no_bumper_no_rule.yaml. is assigned push-box-in-line, all of whose implementations need F_B.box1, local., but no sensor of it yields F_B.*no feasible solution.*exit=2")
  add_test(NAME scenario_check_rejects_unknown_ms_class
           COMMAND sh -c "$<TARGET_FILE:iq_run> --check ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_scenario_unknown_ms.yaml 2>&1; echo exit=$?")
  set_tests_properties(scenario_check_rejects_unknown_ms_class PROPERTIES
                       PASS_REGULAR_EXPRESSION "unknown MS class 'fly-to-the-moon'.*bad_scenario_unknown_ms.yaml:9: robot r2.*exit=2")
endif()

if(IQ_BUILD_SIMULATION AND IQ_BUILD_ALLOCATION)
  # Authenticated messages with the real components: an attacker replays a capture of the run and
  # forges set-ups and assignments with a wrong key; all rejected, the outcome unchanged.
  add_executable(auth_e2e_tests auth_e2e_test.cpp)
  target_link_libraries(auth_e2e_tests PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main iq_warnings)
  target_compile_definitions(auth_e2e_tests PRIVATE IQ_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
                                                    IQ_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
  add_dependencies(auth_e2e_tests iq_run iq_replay iq_lcm_attack robot_agent sim_ode auctioneer)
  add_test(NAME e2e_auth_attack COMMAND auth_e2e_tests)
  set_tests_properties(e2e_auth_attack PROPERTIES TIMEOUT 240 LABELS e2e RUN_SERIAL TRUE)
endif()

if(IQ_BUILD_SIMULATION)
  # A malformed team key file is refused with its file and line, exit code 2, and its text is
  # not shown (robot_agent --auth-key; iq_replay --key).
  add_test(NAME robot_check_rejects_bad_auth_key
           COMMAND sh -c "$<TARGET_FILE:robot_agent> --config ${PROJECT_SOURCE_DIR}/config/robots/follower.yaml --auth-key ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_auth.key --check 2>&1; echo exit=$?")
  set_tests_properties(robot_check_rejects_bad_auth_key PROPERTIES
                       PASS_REGULAR_EXPRESSION "bad_auth.key:2: the key must be 64 hex digits \\(32 bytes\\), this line has 63 characters.*exit=2"
                       FAIL_REGULAR_EXPRESSION "ababab")
  add_test(NAME iq_replay_rejects_bad_auth_key
           COMMAND sh -c "$<TARGET_FILE:iq_replay> /dev/null --key ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_auth.key 2>&1; echo exit=$?")
  set_tests_properties(iq_replay_rejects_bad_auth_key PROPERTIES
                       PASS_REGULAR_EXPRESSION "bad_auth.key:2: the key must be 64 hex digits.*exit=2")
endif()
if(IQ_BUILD_SIMULATION)
  add_test(NAME iq_lcm_attack_help COMMAND iq_lcm_attack --help)
  set_tests_properties(iq_lcm_attack_help PROPERTIES PASS_REGULAR_EXPRESSION "--replay-capture-again")
endif()
