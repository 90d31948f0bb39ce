foreach(name assets depth_frame embedded_scenarios generator import_real model_cache object_split sample scenario seeds)
  agpush_add_test(${name} LIBS agpush::pipeline agpush_pipeline_test_support)
endforeach()

# The ROS bag form of import-real, when this build reads bags (bag_reader.h).
if(AGPUSH_ROSBAG_BUILT)
  agpush_add_test(bag_reader LIBS agpush::pipeline agpush_pipeline_test_support)
endif()
