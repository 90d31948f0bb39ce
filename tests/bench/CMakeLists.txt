# Google Benchmark programs: they print tables (with ratios to a baseline run
# in the same process) and are never timed tests.
find_package(benchmark REQUIRED)
add_library(agpush_bench_support STATIC ratio_reporter.cc)
agpush_set_target_defaults(agpush_bench_support)
target_include_directories(agpush_bench_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(agpush_bench_support PUBLIC benchmark::benchmark)

add_executable(features_bench features_bench.cc)
agpush_set_target_defaults(features_bench)
target_link_libraries(features_bench PRIVATE agpush::features agpush_bench_support)
target_compile_definitions(features_bench PRIVATE AGPUSH_SHARED_DIR="${AGPUSH_SHARED_DIR}")

add_executable(physics_bench physics_bench.cc)
agpush_set_target_defaults(physics_bench)
target_link_libraries(physics_bench PRIVATE agpush::sim agpush_bench_support)
target_compile_definitions(physics_bench PRIVATE AGPUSH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(physics_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)

# The agpush side of tools/scripts/bench/rf_compare.sh (RTrees vs scikit-learn and
# ranger on the same CSV matrices).
add_executable(rf_bench rf_bench.cc)
agpush_set_target_defaults(rf_bench)
target_link_libraries(rf_bench PRIVATE agpush::learning)

add_executable(render_bench render_bench.cc)
agpush_set_target_defaults(render_bench)
target_link_libraries(render_bench PRIVATE agpush::sim agpush_bench_support)
target_compile_definitions(render_bench PRIVATE AGPUSH_SHARED_DIR="${AGPUSH_SHARED_DIR}")

# Depth PNG encoders side by side: OpenCV (libpng + zlib) against agpush's
# container (sim/png_encoder.h) around libdeflate, zlib and ISA-L. ISA-L is a
# candidate only here, so the benchmark builds without it.
find_package(ZLIB REQUIRED)
pkg_check_modules(ISAL IMPORTED_TARGET libisal)
add_executable(png_bench png_bench.cc)
agpush_set_target_defaults(png_bench)
target_link_libraries(png_bench PRIVATE agpush::sim agpush_opencv::imgcodecs ZLIB::ZLIB benchmark::benchmark)
target_compile_definitions(png_bench PRIVATE AGPUSH_SHARED_DIR="${AGPUSH_SHARED_DIR}")
if(ISAL_FOUND)
  target_link_libraries(png_bench PRIVATE PkgConfig::ISAL)
  target_compile_definitions(png_bench PRIVATE AGPUSH_BENCH_HAVE_ISAL)
endif()

# Every usable pose of an imported catalogue: placed, seen, pushed, and its
# simplified mesh against the full one (README, "Household objects").
add_executable(catalogue_check catalogue_check.cc)
agpush_set_target_defaults(catalogue_check)
target_link_libraries(catalogue_check PRIVATE agpush::pipeline)
