foreach(name consistency convert feature_packs inspect layout merge meta poses_csv reader sample_picture sample_source samples_csv samples_writer targets)
  agpush_add_test(${name} LIBS agpush::pipeline agpush_pipeline_test_support)
endforeach()
agpush_add_test(tar_pack LIBS agpush::pipeline agpush_test_support PkgConfig::LIBARCHIVE)
