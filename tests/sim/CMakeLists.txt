foreach(name mesh labels mass_properties catalogue object_model physics_world push_simulation camera
             primitive_meshes depth_renderer depth_noise projector_shadows back_projection euclidean_clustering
             segmentation table_surface clutter solid resting_poses)
  agpush_add_test(${name} LIBS agpush::sim)
endforeach()
# libpng and zlib read agpush's own PNGs independently of its encoder.
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)
agpush_add_test(depth_image LIBS agpush::sim agpush_opencv::imgcodecs PNG::PNG)
agpush_add_test(png_encoder LIBS agpush::sim agpush_opencv::imgcodecs PNG::PNG ZLIB::ZLIB)
