foreach(name mesh labels mass_properties catalogue object_model physics_world push_simulation yaml_reader)
  agpush_add_test(${name} LIBS agpush::sim)
endforeach()
