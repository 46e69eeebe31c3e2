add_library(parkrl_render
  birdseye.cpp
  montage.cpp
  episode_view.cpp
  video.cpp
  plot.cpp
)
target_link_libraries(parkrl_render PUBLIC parkrl_scenario PRIVATE opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio)
# Headers under internal/ are this library's own (they name heavy
# dependencies or implementation types): reachable only from its sources,
# which include them by bare name. tests/layout checks no one else does.
target_include_directories(parkrl_render PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/internal)
