agpush_add_library(sim SOURCES
  src/back_projection.cc
  src/camera.cc
  src/catalogue.cc
  src/depth_image.cc
  src/depth_noise.cc
  src/depth_renderer.cc
  src/euclidean_clustering.cc
  src/labels.cc
  src/mass_properties.cc
  src/mesh.cc
  src/object_model.cc
  src/physics_world.cc
  src/plane_fit.cc
  src/png_encoder.cc
  src/primitive_meshes.cc
  src/projector_shadows.cc
  src/push_monitor.cc
  src/clutter.cc
  src/push_simulation.cc
  src/resting_poses.cc
  src/segmentation.cc
  src/solid.cc
  src/table_frame.cc
  src/table_surface.cc
)
# The per-pixel and per-point loops select with ?: between values the
# compiler must otherwise assume could trap (a float conversion of a NaN's
# product), which keeps them scalar. agpush never reads the floating-point
# exception flags, and the option changes no computed value, only whether a
# loop may evaluate both sides and vectorise.
set_source_files_properties(src/back_projection.cc src/depth_image.cc src/depth_noise.cc src/projector_shadows.cc
                            src/segmentation.cc src/table_surface.cc
                            PROPERTIES COMPILE_OPTIONS -fno-trapping-math)
# Bullet stays PRIVATE: BT_USE_DOUBLE_PRECISION (from bullet-float64's
# pkg-config) must reach only the files that include Bullet, so public headers
# name Bullet types only by forward declaration (physics_world.h) and hold
# them behind pointers. yaml-cpp (through agpush::yaml) is PRIVATE too: the
# catalogue is read in catalogue.cc and no public header exposes YAML. PCL is
# PUBLIC: segmentation.h, table_surface.h and others take PCL clouds.
target_link_libraries(agpush_sim
  PUBLIC agpush::base agpush::features agpush::pcl Eigen3::Eigen
  PRIVATE agpush::yaml assimp::assimp PkgConfig::BULLET PkgConfig::OSMESA PkgConfig::LIBDEFLATE)
