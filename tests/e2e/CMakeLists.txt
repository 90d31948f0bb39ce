add_library(agpush_e2e_support STATIC dataset_compare.cc)
agpush_set_target_defaults(agpush_e2e_support)
target_include_directories(agpush_e2e_support PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(agpush_e2e_support PUBLIC agpush::features)

agpush_add_test(describe_cli LIBS agpush::features)
agpush_add_test(generate_cli LIBS agpush::pipeline agpush_e2e_support TIMEOUT 600)
# The CLI must be built before its end-to-end tests run.
add_dependencies(describe_cli_test agpush)
add_dependencies(generate_cli_test agpush)
agpush_add_test(python_readers LIBS agpush::pipeline)
add_dependencies(python_readers_test agpush)
agpush_add_test(evaluate_cli LIBS agpush::pipeline agpush_pipeline_test_support)
add_dependencies(evaluate_cli_test agpush)
agpush_add_test(sweep_cli LIBS agpush::features)
add_dependencies(sweep_cli_test agpush)

# A real one-node Slurm cluster runs the generation array and the merge.
add_test(NAME slurm.generate_array_merge
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:agpush>
          ${PROJECT_BINARY_DIR}/test-scratch/slurm)
set_tests_properties(slurm.generate_array_merge PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 RUN_SERIAL TRUE)
