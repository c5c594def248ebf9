# Deploy tests (label deploy): the install tree is a usable CMake package (a downstream project
# builds against it and runs), and the Debian packages build, unpack into a clean root and run
# from there (scripts/package_check.sh). Both need the full build (every component installed).
if(IQ_BUILD_ALLOCATION AND IQ_BUILD_SIMULATION AND NOT IQ_FUZZ)
  add_test(NAME deploy.install_downstream
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_downstream.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  add_test(NAME deploy.package_check
           COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/package_check.sh ${CMAKE_BINARY_DIR})
  set_tests_properties(deploy.install_downstream deploy.package_check PROPERTIES LABELS deploy TIMEOUT 900)
  # Robots on separate hosts (network namespaces; skipped where they cannot be made): the pair
  # scenario across two robot hosts and the sim host, and again with the helper's link down
  # for 3 s mid-task (scripts/netns_hosts.sh --partition).
  add_test(NAME deploy.netns_pair
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/netns_check.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}
                   ${PROJECT_SOURCE_DIR}/config/scenarios/pair.yaml 7921 11421)
  add_test(NAME deploy.netns_partition
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/netns_check.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}
                   ${PROJECT_SOURCE_DIR}/config/scenarios/pair.yaml 7922 11422 r1:10:3 t_r2)
  set_tests_properties(deploy.netns_pair deploy.netns_partition PROPERTIES LABELS deploy TIMEOUT 600
                       SKIP_RETURN_CODE 77)
endif()
