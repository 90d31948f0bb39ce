# agpush::pipeline: what the CLI subcommands share above the three modules
# (reading datasets, feature tables with their cache, evaluation reports).
agpush_add_library(pipeline SOURCES
  src/dataset_reader.cc
  src/feature_table.cc
  src/paper_reference.cc
  src/progress.cc
)
target_link_libraries(agpush_pipeline PUBLIC agpush::features agpush::sim Threads::Threads)
