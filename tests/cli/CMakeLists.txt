foreach(name command evaluation_args progress shard_environment subcommand_table subcommands)
  agpush_add_test(${name} LIBS agpush_cli)
endforeach()
# Triggers each mapped field's check, one of them in EvaluateDataset.
agpush_add_test(option_flags LIBS agpush_cli agpush_pipeline_test_support)
