# agpush::pipeline: what the CLI subcommands share above the three modules
# (the dataset format, generation, feature tables with their cache, evaluation
# and reports). It links all three modules; the modules never link it.
agpush_add_library(pipeline SOURCES
  src/dataset_layout.cc
  src/dataset_reader.cc
  src/feature_table.cc
  src/paper_reference.cc
  src/progress.cc
  src/samples_csv.cc
  src/samples_writer.cc
  src/scenario.cc
)
target_link_libraries(agpush_pipeline PUBLIC agpush::features agpush::sim Threads::Threads)
# Scenarios default to agpush's own object catalogue.
target_compile_definitions(agpush_pipeline PRIVATE AGPUSH_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
