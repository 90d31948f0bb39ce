foreach(name mesh)
  agpush_add_test(${name} LIBS agpush::sim)
endforeach()
