# Test support: a gtest main that fails any test which writes to stderr (a
# logged warning), plus the data paths CMake knows.
add_library(agpush_test_support STATIC support/test_main.cc support/test_data.cc support/run_command.cc)
agpush_set_target_defaults(agpush_test_support)
target_include_directories(agpush_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(agpush_test_support PUBLIC GTest::gtest GTest::gmock Eigen3::Eigen)
get_filename_component(AGPUSH_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" ABSOLUTE)
target_compile_definitions(agpush_test_support PRIVATE
  AGPUSH_SHARED_DIR="${AGPUSH_SHARED_DIR}"
  AGPUSH_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  AGPUSH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  AGPUSH_BINARY_DIR="${PROJECT_BINARY_DIR}")

include(GoogleTest)
add_subdirectory(base)
add_subdirectory(yaml)
add_subdirectory(features)
add_subdirectory(sim)
add_subdirectory(learning)
add_subdirectory(pipeline)
add_subdirectory(cli)
add_subdirectory(e2e)
add_subdirectory(browser)
if(AGPUSH_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(AGPUSH_FUZZ)
  add_subdirectory(fuzz)
endif()
if(AGPUSH_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# The house limit on function length (tools/scripts/function_lengths.sh):
# seconds of ctags, so it runs with every test command.
add_test(NAME FunctionLengths COMMAND ${PROJECT_SOURCE_DIR}/tools/scripts/function_lengths.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(FunctionLengths PROPERTIES LABELS "function_lengths" TIMEOUT 60)
