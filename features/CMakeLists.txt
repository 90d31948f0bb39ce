agpush_add_library(features SOURCES
  src/action_features.cc
  src/agosf.cc
  src/agsf.cc
  src/descriptor_input.cc
  src/gfpfh.cc
  src/grounding.cc
  src/grsd.cc
  src/neighbour_search.cc
  src/object_cloud.cc
  src/octree_cells.cc
  src/pcd_file.cc
  src/omsegi.cc
  src/pfh.cc
  src/push_action.cc
  src/registry.cc
  src/trajectory.cc
  src/vfh.cc
)
# PCL and Eigen types appear in the public headers, so they are PUBLIC.
target_link_libraries(agpush_features PUBLIC agpush::base agpush::pcl Eigen3::Eigen PRIVATE nanoflann::nanoflann)
