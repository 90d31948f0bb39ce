foreach(name mesh camera primitive_meshes depth_renderer depth_noise back_projection segmentation)
  agpush_add_test(${name} LIBS agpush::sim)
endforeach()
agpush_add_test(depth_image LIBS agpush::sim agpush_opencv::imgcodecs)
