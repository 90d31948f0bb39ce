agpush_add_library(sim SOURCES
  src/mesh.cc
)
target_link_libraries(agpush_sim
  PUBLIC agpush::features Eigen3::Eigen
  PRIVATE assimp::assimp)
