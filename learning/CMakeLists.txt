add_subdirectory(figures)

agpush_add_library(learning SOURCES
  src/agpush_forest.cc
  src/cross_validation.cc
  src/dataset_checks.cc
  src/forest.cc
  src/forest_binning.cc
  src/forest_file.cc
  src/forest_grow.cc
  src/forest_importance.cc
  src/forest_split.cc
  src/forest_train.cc
  src/importance.cc
  src/metrics.cc
  src/plots.cc
  src/regression_cv.cc
  src/rtrees_backend.cc
  src/seeding.cc
)
# Only Eigen appears in the public headers; OpenCV (the RTrees backend, and
# the drawing of agpush::figures) stays behind them.
target_link_libraries(agpush_learning
  PUBLIC agpush::base Eigen3::Eigen
  PRIVATE agpush::figures agpush_opencv::ml agpush_opencv::imgproc agpush_opencv::core Threads::Threads)
