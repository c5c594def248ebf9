# Deploy tests (label deploy): the install tree is a usable CMake package (a downstream project
# builds against it and runs), and the Debian packages build, unpack into a clean root and run
# from there (scripts/package_check.sh). Both need the full build (every component installed).
if(IQ_BUILD_ALLOCATION AND IQ_BUILD_SIMULATION AND NOT IQ_FUZZ)
  add_test(NAME deploy.install_downstream
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_downstream.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  add_test(NAME deploy.package_check
           COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/package_check.sh ${CMAKE_BINARY_DIR})
  set_tests_properties(deploy.install_downstream deploy.package_check PROPERTIES LABELS deploy TIMEOUT 900)
endif()
