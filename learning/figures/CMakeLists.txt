# agpush::figures: the drawing primitives every PNG figure shares. Its header
# exposes OpenCV types, so OpenCV is PUBLIC here and the targets that draw
# (learning, pipeline) link this one PRIVATE.
agpush_add_library(figures SOURCES src/drawing.cc)
target_link_libraries(agpush_figures PUBLIC agpush::base agpush_opencv::imgproc agpush_opencv::core)
