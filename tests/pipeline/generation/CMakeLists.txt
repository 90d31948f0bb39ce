foreach(name assets depth_frame embedded_scenarios generator import_real model_cache object_split sample scenario seeds)
  agpush_add_test(${name} LIBS agpush::pipeline agpush_pipeline_test_support)
endforeach()
