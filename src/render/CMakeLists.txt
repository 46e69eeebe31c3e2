add_library(parkrl_render
  birdseye.cpp
  montage.cpp
  episode_view.cpp
  video.cpp
  plot.cpp
)
target_link_libraries(parkrl_render PUBLIC parkrl_scenario PRIVATE opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio)
parkrl_internal_headers(parkrl_render)
