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
