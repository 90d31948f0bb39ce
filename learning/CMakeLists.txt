agpush_add_library(learning SOURCES
  src/agpush_forest.cc
  src/cross_validation.cc
  src/dataset_checks.cc
  src/forest.cc
  src/figure_drawing.cc
  src/forest_file.cc
  src/importance.cc
  src/metrics.cc
  src/plots.cc
  src/regression_cv.cc
  src/rtrees_backend.cc
  src/seeding.cc
)
# Only Eigen appears in the public headers, OpenCV stays behind them, except in
# figure_drawing.h, which figure code includes from targets that link OpenCV.
target_link_libraries(agpush_learning
  PUBLIC agpush::base Eigen3::Eigen
  PRIVATE agpush_opencv::ml agpush_opencv::imgproc agpush_opencv::core Threads::Threads)
