agpush_add_test(describe_cli LIBS agpush::features)
# The CLI must be built before its end-to-end tests run.
add_dependencies(describe_cli_test agpush)
