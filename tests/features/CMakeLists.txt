foreach(name
    action_features agosf agsf descriptor_input gfpfh grounding grsd neighbour_search object_cloud pcd_file
    octree_cells omsegi pfh push_action registry trajectory vfh)
  agpush_add_test(${name} LIBS agpush::features agpush_features_test_support)
endforeach()

add_library(agpush_features_test_support STATIC synthetic_clouds.cc)
agpush_set_target_defaults(agpush_features_test_support)
target_include_directories(agpush_features_test_support PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(agpush_features_test_support PUBLIC agpush::features agpush_test_support)
