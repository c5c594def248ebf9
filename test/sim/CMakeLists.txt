# Simulator and perception tests: gtest units (real ODE, real OSMesa, real libapriltag, real
# PCL) and a rostest that runs sim_ode under a real roscore.
set(IQ_SIM_TEST_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(IQ_WORLDS_DIR ${PROJECT_SOURCE_DIR}/config/worlds)

foreach(t test_world test_physics test_render_laser test_perception)
  add_executable(${t} ${t}.cpp)
  target_link_libraries(${t} PRIVATE iq_sim iq_perception GTest::gtest_main iq_warnings)
  target_compile_definitions(${t} PRIVATE IQ_SIM_TEST_DATA="${IQ_SIM_TEST_DATA}"
                                          IQ_WORLDS_DIR="${IQ_WORLDS_DIR}")
  gtest_discover_tests(${t} DISCOVERY_MODE PRE_TEST)
endforeach()

# --- rostest ------------------------------------------------------------------------------
# A package generated in the build tree holds links to this build's sim_ode and test node, so
# roslaunch cannot pick up a binary of another build directory. rostest starts its own master
# on a free port and stops it again.
add_executable(sim_rostest_node rostest/sim_rostest_node.cpp)
target_link_libraries(sim_rostest_node PRIVATE iq::ros GTest::gtest Threads::Threads)
set(IQ_ROSTEST_PKG ${CMAKE_BINARY_DIR}/rostest_pkg/iq_sim_rostest)
set(IQ_ROSTEST_WORLD ${PROJECT_SOURCE_DIR}/config/worlds/rostest_small.yaml)
configure_file(rostest/package.xml.in ${IQ_ROSTEST_PKG}/package.xml COPYONLY)
configure_file(rostest/sim_basic.test.in ${IQ_ROSTEST_PKG}/sim_basic.test @ONLY)
file(CREATE_LINK ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/sim_ode ${IQ_ROSTEST_PKG}/sim_ode SYMBOLIC)
file(CREATE_LINK ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/sim_rostest_node
     ${IQ_ROSTEST_PKG}/sim_rostest_node SYMBOLIC)
# rostest NAME FILE: runs rostest (Debian's /usr/bin first, the generated package on
# ROS_PACKAGE_PATH) on FILE of the generated package.
function(iq_add_rostest name file)
  add_test(NAME ${name}
           COMMAND ${CMAKE_COMMAND} -E env PATH=/usr/bin:/bin ROS_PACKAGE_PATH=${IQ_ROSTEST_PKG}
                   ROS_HOME=${CMAKE_BINARY_DIR}/ros_home ${ROSTEST_EXECUTABLE} --text
                   ${IQ_ROSTEST_PKG}/${file})
  set_tests_properties(${name} PROPERTIES TIMEOUT 180 LABELS rostest)
endfunction()
iq_add_rostest(rostest_sim_basic sim_basic.test)

# The same for a robot with a rig of cameras (config/worlds/rostest_rig.yaml).
add_executable(sim_rig_rostest_node rostest/sim_rig_rostest_node.cpp)
target_link_libraries(sim_rig_rostest_node PRIVATE iq::ros GTest::gtest Threads::Threads)
set(IQ_ROSTEST_RIG_WORLD ${PROJECT_SOURCE_DIR}/config/worlds/rostest_rig.yaml)
configure_file(rostest/sim_rig.test.in ${IQ_ROSTEST_PKG}/sim_rig.test @ONLY)
file(CREATE_LINK ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/sim_rig_rostest_node
     ${IQ_ROSTEST_PKG}/sim_rig_rostest_node SYMBOLIC)
iq_add_rostest(rostest_sim_rig sim_rig.test)

# The simulator density benchmark's harness (scripts/sim_density.sh, docs/benchmarks.md
# "Simulator density") on the ten-robot world for 2 simulated seconds: roscore, sim_ode and
# sim_topic_sink as real processes; the subscriber must get every image and scan topic. (It
# asserts what arrives, not how fast: the speed is the benchmark's.)
add_test(NAME sim_density_ten_robots
         COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/sim_density.sh
                 --world ${PROJECT_SOURCE_DIR}/config/worlds/ten_robots.yaml --sim-seconds 2 --port 11572
                 --build ${CMAKE_BINARY_DIR} --out ${CMAKE_BINARY_DIR}/sim_density_test)
set_tests_properties(sim_density_ten_robots PROPERTIES TIMEOUT 120 LABELS sim)
add_test(NAME sim_topic_sink_help COMMAND sim_topic_sink --help)
set_tests_properties(sim_topic_sink_help PROPERTIES PASS_REGULAR_EXPRESSION "--expect")
