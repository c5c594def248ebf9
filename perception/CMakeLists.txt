# Environmental perceptual schemas: AprilTag fiducials from images, laser clusters from point
# clouds (PCL), k-means environment sampling. PCL is included by laser_eps_pcl.cpp only.
add_library(iq_perception STATIC
  src/tag_map.cpp
  src/fiducial_eps.cpp
  src/fiducial_rig.cpp
  src/laser_eps.cpp
  src/laser_eps_pcl.cpp)
target_include_directories(iq_perception PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(iq_perception
  PUBLIC Eigen3::Eigen iq_core iq_yaml
  PRIVATE yaml-cpp::yaml-cpp iq::apriltag iq::pcl iq_warnings)
