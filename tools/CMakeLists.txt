add_subdirectory(pipeline)
if(AGPUSH_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# The CLI: main.cc dispatches to one thin file per subcommand.
add_library(agpush_cli STATIC
  agpush/catalogue.cc
  agpush/cloud_file.cc
  agpush/command.cc
  agpush/output_paths.cc
  agpush/compare.cc
  agpush/describe.cc
  agpush/evaluate.cc
  agpush/evaluation_args.cc
  agpush/generate.cc
  agpush/import_real.cc
  agpush/inspect.cc
  agpush/merge.cc
  agpush/convert.cc
  agpush/paper.cc
  agpush/plan.cc
  agpush/plan_eval.cc
  agpush/predict.cc
  agpush/progress.cc
  agpush/shard_environment.cc
  agpush/show.cc
  agpush/sweep.cc
  agpush/train.cc
)
agpush_set_target_defaults(agpush_cli)
target_include_directories(agpush_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(agpush_cli PUBLIC agpush::features agpush::sim agpush::pipeline CLI11::CLI11)

add_executable(agpush agpush/main.cc)
agpush_set_target_defaults(agpush)
target_link_libraries(agpush PRIVATE agpush_cli)
install(TARGETS agpush RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
