foreach(name cloud_statistics dataset_layout dataset_reader feature_table import_real paper_reference progress samples_csv samples_writer scenario seeds shard_environment sweep)
  agpush_add_test(${name} LIBS agpush::pipeline agpush_pipeline_test_support)
endforeach()

add_library(agpush_pipeline_test_support STATIC small_dataset.cc)
agpush_set_target_defaults(agpush_pipeline_test_support)
target_include_directories(agpush_pipeline_test_support PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(agpush_pipeline_test_support PUBLIC agpush::pipeline agpush_test_support)
