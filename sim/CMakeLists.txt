agpush_add_library(sim SOURCES
  src/dataset_layout.cc
  src/mesh.cc
  src/samples_csv.cc
  src/samples_writer.cc
)
target_link_libraries(agpush_sim
  PUBLIC agpush::features Eigen3::Eigen
  PRIVATE assimp::assimp)
