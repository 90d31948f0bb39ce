foreach(name check csv enum_names field_count field_list files hash names npy numbers option_error parallel random)
  agpush_add_test(${name} LIBS agpush::base)
endforeach()
# zlib builds a PNG by hand, independently of any encoder of agpush's.
find_package(ZLIB REQUIRED)
agpush_add_test(png LIBS agpush::base ZLIB::ZLIB)
