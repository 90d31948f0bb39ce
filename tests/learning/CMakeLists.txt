add_library(agpush_learning_test_support STATIC synthetic_data.cc)
agpush_set_target_defaults(agpush_learning_test_support)
target_include_directories(agpush_learning_test_support PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(agpush_learning_test_support PUBLIC Eigen3::Eigen)

foreach(name cross_validation importance metrics regression_cv seeding)
  agpush_add_test(${name} LIBS agpush::learning agpush_learning_test_support)
endforeach()
# These two look inside OpenCV (its RNG and thread count, decoded PNGs).
agpush_add_test(forest LIBS agpush::learning agpush_learning_test_support agpush_opencv::core Threads::Threads)
agpush_add_test(plots LIBS agpush::learning agpush_opencv::imgcodecs agpush_opencv::core)
# These test the agpush forest's internals (learning/src headers: its pieces,
# its growing and importance stages) and its model file.
foreach(name agpush_forest forest_file forest_grow forest_importance)
  agpush_add_test(${name} LIBS agpush::learning agpush_learning_test_support)
  target_include_directories(${name}_test PRIVATE ${PROJECT_SOURCE_DIR}/learning/src)
endforeach()
# Accuracy against scikit-learn's on the same folds (numbers stored in
# tests/data/sklearn; CI has no scikit-learn).
agpush_add_test(forest_accuracy LIBS agpush::learning TIMEOUT 900)
