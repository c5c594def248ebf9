# Install rules, the CMake package iq_coalition (find_package(iq_coalition) with targets iq::core,
# iq::yaml, iq::alloc, iq::perception) and the Debian packages built by CPack (docs/deploy.md).
#
# Layout under the prefix (/usr in the Debian packages):
#   bin/                          the executables
#   lib/iq_coalition/NODE         links to bin/NODE, where roslaunch looks for pkg="iq_coalition"
#   lib/libiq_*.a, include/iq/    the libraries (static) and their headers
#   lib/cmake/iq_coalition/       iq_coalitionConfig.cmake, its version file and the targets
#   share/iq_coalition/           package.xml, launch/, config/ (the default configuration)
#
# Components (one Debian package each): config, robot, auctioneer, sim, dev.

include(CMakePackageConfigHelpers)

set(IQ_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/iq_coalition)
set(IQ_SHARE_DIR ${CMAKE_INSTALL_DATADIR}/iq_coalition)

# --- executables ------------------------------------------------------------------------------
install(TARGETS robot_agent RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT robot)
set(IQ_ROS_NODES robot_agent)
if(IQ_BUILD_ALLOCATION)
  install(TARGETS auctioneer iq_alloc_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT auctioneer)
  list(APPEND IQ_ROS_NODES auctioneer)
endif()
set(IQ_SIM_TOOLS iq_reason iq_feasible iq_table7_4 iq_table7_17_summary)
if(IQ_BUILD_SIMULATION)
  list(APPEND IQ_SIM_TOOLS sim_ode iq_run iq_replay perception_probe)
  list(APPEND IQ_ROS_NODES sim_ode)
  if(IQ_BUILD_ALLOCATION)
    list(APPEND IQ_SIM_TOOLS iq_column_summary iq_formation_summary iq_loss_summary)
  endif()
endif()
install(TARGETS ${IQ_SIM_TOOLS} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT sim)

# roslaunch finds a node of pkg="iq_coalition" in PREFIX/lib/iq_coalition/ (catkin's libexec
# place; Debian's ROS looks in /usr): relative links to bin/, installed with their executables.
foreach(node ${IQ_ROS_NODES})
  set(link ${CMAKE_BINARY_DIR}/ros_libexec/${node})
  file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/ros_libexec)
  file(CREATE_LINK ../../${CMAKE_INSTALL_BINDIR}/${node} ${link} SYMBOLIC)
  if(node STREQUAL "robot_agent")
    set(comp robot)
  elseif(node STREQUAL "auctioneer")
    set(comp auctioneer)
  else()
    set(comp sim)
  endif()
  install(FILES ${link} DESTINATION ${CMAKE_INSTALL_LIBDIR}/iq_coalition COMPONENT ${comp})
endforeach()

# --- configuration, ROS manifest, launch files ------------------------------------------------
install(DIRECTORY ${PROJECT_SOURCE_DIR}/config/ DESTINATION ${IQ_SHARE_DIR}/config COMPONENT config)
install(FILES ${PROJECT_SOURCE_DIR}/package.xml DESTINATION ${IQ_SHARE_DIR} COMPONENT config)
install(FILES ${PROJECT_SOURCE_DIR}/launch/robot.launch DESTINATION ${IQ_SHARE_DIR}/launch COMPONENT robot)
install(FILES ${PROJECT_SOURCE_DIR}/launch/sim.launch DESTINATION ${IQ_SHARE_DIR}/launch COMPONENT sim)
if(IQ_BUILD_ALLOCATION)
  install(FILES ${PROJECT_SOURCE_DIR}/launch/auctioneer.launch DESTINATION ${IQ_SHARE_DIR}/launch
          COMPONENT auctioneer)
endif()

# --- libraries, headers, the CMake package ----------------------------------------------------
# Static libraries: executables that link them need no library path at run time, and a
# downstream project links them like any other. Each export set is one component of the CMake
# package, so that find_package(iq_coalition COMPONENTS core) needs only Eigen and yaml-cpp.
set_target_properties(iq_core PROPERTIES EXPORT_NAME core)
set_target_properties(iq_yaml PROPERTIES EXPORT_NAME yaml)
install(TARGETS iq_yaml iq_core EXPORT iq_coalition_core
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/common/include/iq ${PROJECT_SOURCE_DIR}/robot_agent/include/iq
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT dev
        PATTERN "agent" EXCLUDE)  # the distributed layer (LCM) is not exported
install(EXPORT iq_coalition_core NAMESPACE iq:: FILE iq_coalition-core-targets.cmake
        DESTINATION ${IQ_CMAKE_DIR} COMPONENT dev)
set(IQ_EXPORTED_COMPONENTS core)
if(IQ_BUILD_ALLOCATION)
  set_target_properties(iq_alloc PROPERTIES EXPORT_NAME alloc)
  install(TARGETS iq_alloc EXPORT iq_coalition_alloc ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/auctioneer/include/iq DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
          COMPONENT dev PATTERN "auction" EXCLUDE)  # the auction layer (LCM) is not exported
  install(EXPORT iq_coalition_alloc NAMESPACE iq:: FILE iq_coalition-alloc-targets.cmake
          DESTINATION ${IQ_CMAKE_DIR} COMPONENT dev)
  list(APPEND IQ_EXPORTED_COMPONENTS alloc)
endif()
if(IQ_BUILD_SIMULATION)
  # iq_perception links AprilTag and PCL privately (link-only): AprilTag's wrapper target goes
  # along (pkg-config), PCL as its library files (perception/CMakeLists.txt).
  set_target_properties(iq_perception PROPERTIES EXPORT_NAME perception)
  set_target_properties(iq_apriltag PROPERTIES EXPORT_NAME apriltag_link)
  install(TARGETS iq_perception iq_apriltag EXPORT iq_coalition_perception
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/perception/include/iq DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
          COMPONENT dev)
  install(EXPORT iq_coalition_perception NAMESPACE iq:: FILE iq_coalition-perception-targets.cmake
          DESTINATION ${IQ_CMAKE_DIR} COMPONENT dev)
  list(APPEND IQ_EXPORTED_COMPONENTS perception)
endif()

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/iq_coalitionConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/iq_coalitionConfig.cmake
                              INSTALL_DESTINATION ${IQ_CMAKE_DIR}
                              PATH_VARS IQ_SHARE_DIR)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/iq_coalitionConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/iq_coalitionConfig.cmake ${CMAKE_BINARY_DIR}/iq_coalitionConfigVersion.cmake
        DESTINATION ${IQ_CMAKE_DIR} COMPONENT dev)

# --- Debian packages (cpack -G DEB in the build directory; scripts/package_check.sh) ----------
set(CPACK_PACKAGE_NAME iq-coalition)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "iq_coalition developers")
set(CPACK_PACKAGE_CONTACT "iq_coalition developers <developers@iq-coalition.org>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Coalition formation and execution in multi-robot tasks (IQ-ASyMTRe)")
set(CPACK_PACKAGE_DIRECTORY ${CMAKE_BINARY_DIR}/packages)
# cpack stages share/iq_coalition/package.xml under packages/: keep rospack/roslaunch, which
# crawl the checkout (ROS_PACKAGE_PATH), from taking it for a second iq_coalition.
file(WRITE ${CPACK_PACKAGE_DIRECTORY}/CATKIN_IGNORE "")
file(WRITE ${CPACK_PACKAGE_DIRECTORY}/rospack_nosubdirs "")
set(CPACK_GENERATOR DEB)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "https://iq-coalition.org")
set(CPACK_DEBIAN_COMPRESSION_TYPE gzip)
set(CPACK_STRIP_FILES ON)
# Library dependencies from the binaries themselves (dpkg-shlibdeps), plus what is started as a
# program (roscore, lcm-logger, rostopic) listed by hand below.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_COMPONENTS_ALL config robot auctioneer sim dev)
set(v "${PROJECT_VERSION}")
set(CPACK_DEBIAN_CONFIG_PACKAGE_NAME iq-coalition-config)
set(CPACK_DEBIAN_CONFIG_PACKAGE_ARCHITECTURE all)
set(CPACK_COMPONENT_CONFIG_DESCRIPTION
    "iq_coalition: default configuration\n Information types, rules, robot configs, worlds, scenarios, experiments and\n the ROS package manifest, in /usr/share/iq_coalition.")
set(CPACK_DEBIAN_ROBOT_PACKAGE_NAME iq-coalition-robot)
set(CPACK_DEBIAN_ROBOT_PACKAGE_DEPENDS "iq-coalition-config (= ${v})")
set(CPACK_DEBIAN_ROBOT_PACKAGE_RECOMMENDS "ros-core")
set(CPACK_COMPONENT_ROBOT_DESCRIPTION
    "iq_coalition: the per-robot agent\n robot_agent, the ROS 1 node of one robot (perception, distributed IQ-ASyMTRe over\n LCM, IQ-ASyMTRe+ execution, the auction bidder), and launch/robot.launch.")
set(CPACK_DEBIAN_AUCTIONEER_PACKAGE_NAME iq-coalition-auctioneer)
set(CPACK_DEBIAN_AUCTIONEER_PACKAGE_DEPENDS "iq-coalition-config (= ${v})")
set(CPACK_COMPONENT_AUCTIONEER_DESCRIPTION
    "iq_coalition: the auctioneer\n auctioneer (Alg. 11 over LCM) and iq_alloc (one ST-MR-IA instance).")
set(CPACK_DEBIAN_SIM_PACKAGE_NAME iq-coalition-sim)
set(CPACK_DEBIAN_SIM_PACKAGE_DEPENDS
    "iq-coalition-config (= ${v}), iq-coalition-robot (= ${v}), iq-coalition-auctioneer (= ${v}), ros-core, rosout, python3-rostopic, liblcm-bin")
set(CPACK_COMPONENT_SIM_DESCRIPTION
    "iq_coalition: simulator and tools\n sim_ode (ODE physics, OSMesa cameras, ray-cast lasers on ROS 1), iq_run and\n iq_replay (scenarios end to end), iq_reason and the summary tools.")
set(CPACK_DEBIAN_DEV_PACKAGE_NAME iq-coalition-dev)
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS
    "libeigen3-dev, libyaml-cpp-dev, nlohmann-json3-dev, pkg-config, coinor-libcbc-dev, coinor-libosi-dev, libapriltag-dev, libpcl-dev")
set(CPACK_COMPONENT_DEV_DESCRIPTION
    "iq_coalition: libraries and headers\n Static libraries iq::core (reasoning), iq::yaml, iq::alloc (task allocation) and\n iq::perception with headers and the CMake package (find_package(iq_coalition)).")
include(CPack)
