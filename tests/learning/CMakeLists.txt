add_library(agpush_learning_test_support STATIC synthetic_data.cc)
agpush_set_target_defaults(agpush_learning_test_support)
target_include_directories(agpush_learning_test_support PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(agpush_learning_test_support PUBLIC Eigen3::Eigen)

foreach(name cross_validation importance metrics seeding)
  agpush_add_test(${name} LIBS agpush::learning agpush_learning_test_support)
endforeach()
# These two look inside OpenCV (its RNG and thread count, decoded PNGs).
agpush_add_test(forest LIBS agpush::learning agpush_learning_test_support agpush_opencv::core Threads::Threads)
agpush_add_test(plots LIBS agpush::learning agpush_opencv::imgcodecs agpush_opencv::core)
