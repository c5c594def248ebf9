# Test suites, one folder per layer. Every suite registers with CTest; `ctest` runs them all.
add_subdirectory(core)
add_subdirectory(alloc)
add_subdirectory(sim)
add_subdirectory(agent)
