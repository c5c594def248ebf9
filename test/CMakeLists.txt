# Test suites, one folder per layer. Every suite registers with CTest; `ctest` runs them all.
add_subdirectory(core)
if(IQ_BUILD_ALLOCATION)
  add_subdirectory(alloc)
endif()
if(IQ_BUILD_SIMULATION)
  add_subdirectory(sim)
endif()
add_subdirectory(agent)
