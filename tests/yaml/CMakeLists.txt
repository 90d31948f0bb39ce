agpush_add_test(yaml_reader LIBS agpush::yaml)
agpush_add_test(fields LIBS agpush::yaml)
