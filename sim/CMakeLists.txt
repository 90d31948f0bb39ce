agpush_add_library(sim SOURCES
  src/back_projection.cc
  src/camera.cc
  src/depth_image.cc
  src/depth_noise.cc
  src/depth_renderer.cc
  src/mesh.cc
  src/plane_fit.cc
  src/primitive_meshes.cc
  src/segmentation.cc
  src/table_frame.cc
)
target_link_libraries(agpush_sim
  PUBLIC agpush::features Eigen3::Eigen
  PRIVATE assimp::assimp PkgConfig::OSMESA agpush_opencv::imgcodecs)
