foreach(name cloud_statistics compare describe_sample evaluation feature_cache feature_table paper_reference regression report)
  agpush_add_test(${name} LIBS agpush::pipeline agpush_pipeline_test_support)
endforeach()
