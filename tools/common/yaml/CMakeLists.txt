# agpush::yaml: strict reading of agpush's YAML files (catalogue, scenarios,
# sweeps, manifests). Its own target so that yaml-cpp reaches only sim and the
# pipeline, never learning.
agpush_add_library(yaml SOURCES src/fields.cc src/yaml_reader.cc)
# yaml_reader.h exposes YAML::Node and Eigen vectors.
target_link_libraries(agpush_yaml PUBLIC agpush::base yaml-cpp Eigen3::Eigen)
