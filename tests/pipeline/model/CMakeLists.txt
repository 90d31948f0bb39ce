foreach(name model_file plan_evaluation planning push_input training)
  agpush_add_test(${name} LIBS agpush::pipeline agpush_pipeline_test_support)
endforeach()
