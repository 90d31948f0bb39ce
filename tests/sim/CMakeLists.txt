foreach(name dataset_layout mesh samples_csv samples_writer seeds)
  agpush_add_test(${name} LIBS agpush::sim)
endforeach()
