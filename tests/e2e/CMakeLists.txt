agpush_add_test(describe_cli LIBS agpush::features agpush::pipeline)
agpush_add_test(generate_cli LIBS agpush::pipeline SOURCES dataset_compare.cc TIMEOUT 600)
agpush_add_test(python_readers LIBS agpush::pipeline)
agpush_add_test(evaluate_cli LIBS agpush::pipeline agpush_pipeline_test_support)
agpush_add_test(sweep_cli LIBS agpush::features)
agpush_add_test(model_cli LIBS agpush::pipeline agpush_pipeline_test_support)
agpush_add_test(show_cli)
agpush_add_test(packs_cli LIBS agpush::base SOURCES dataset_compare.cc TIMEOUT 600)
agpush_add_test(crash_resume LIBS agpush::base SOURCES dataset_compare.cc TIMEOUT 900)
agpush_add_test(bad_input_cli LIBS agpush::pipeline agpush_pipeline_test_support SOURCES dataset_compare.cc)
# The CLI must be built before its end-to-end tests run.
foreach(test describe_cli generate_cli packs_cli python_readers evaluate_cli sweep_cli model_cli show_cli crash_resume bad_input_cli)
  add_dependencies(${test}_test agpush)
endforeach()

# A real one-node Slurm cluster runs the generation array and the merge.
add_test(NAME slurm.generate_array_merge
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:agpush>
          ${PROJECT_BINARY_DIR}/test-scratch/slurm)
set_tests_properties(slurm.generate_array_merge PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 RUN_SERIAL TRUE)
