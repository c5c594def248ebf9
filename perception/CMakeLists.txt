# Environmental perceptual schemas: AprilTag fiducials from images, laser clusters from point
# clouds (PCL), k-means environment sampling. PCL is included by laser_eps_pcl.cpp only.
add_library(iq_perception STATIC
  src/tag_map.cpp
  src/fiducial_eps.cpp
  src/fiducial_rig.cpp
  src/laser_eps.cpp
  src/laser_eps_pcl.cpp)
target_include_directories(iq_perception PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Its public headers need only iq/yaml/error.hpp (through iq_core); the reader is private.
target_link_libraries(iq_perception
  PUBLIC Eigen3::Eigen iq_core
  PRIVATE iq_yaml yaml-cpp::yaml-cpp iq::apriltag $<BUILD_INTERFACE:iq::pcl> $<BUILD_INTERFACE:iq_warnings>)
# Installed (cmake/Install.cmake), the static library's link-only PCL dependency is the PCL
# libraries' files themselves, so that a downstream project need not find PCL (whose CMake
# package pulls in VTK, Qt and MPI).
foreach(lib ${PCL_COMMON_LIBRARIES} ${PCL_SEARCH_LIBRARIES} ${PCL_KDTREE_LIBRARIES}
            ${PCL_SEGMENTATION_LIBRARIES} ${PCL_FILTERS_LIBRARIES})
  if(TARGET ${lib} AND lib MATCHES "^pcl_")
    get_target_property(file ${lib} LOCATION)
    target_link_libraries(iq_perception PRIVATE $<INSTALL_INTERFACE:${file}>)
  endif()
endforeach()
