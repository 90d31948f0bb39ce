# The CLI: main.cc dispatches to one thin file per subcommand.
add_library(agpush_cli STATIC
  catalogue.cc
  cloud_file.cc
  command.cc
  output_paths.cc
  compare.cc
  describe.cc
  evaluate.cc
  evaluation_args.cc
  generate.cc
  import_real.cc
  inspect.cc
  merge.cc
  convert.cc
  option_flags.cc
  paper.cc
  plan.cc
  plan_eval.cc
  predict.cc
  progress.cc
  shard_environment.cc
  show.cc
  subcommand_table.cc
  sweep.cc
  train.cc
)
agpush_set_target_defaults(agpush_cli)
# Its headers are included as "agpush/<name>.h", from tools/.
target_include_directories(agpush_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(agpush_cli PUBLIC agpush::features agpush::sim agpush::pipeline CLI11::CLI11)

add_executable(agpush main.cc)
agpush_set_target_defaults(agpush)
set_target_properties(agpush PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tools)
target_link_libraries(agpush PRIVATE agpush_cli)
install(TARGETS agpush RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
