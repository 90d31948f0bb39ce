foreach(name urdf_object catalogue_import catalogue_check)
  agpush_add_test(${name} LIBS agpush::pipeline)
endforeach()
