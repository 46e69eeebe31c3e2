add_library(parkrl_core
  geometry.cpp
  rng.cpp
  error.cpp
  text_file.cpp
  stale_files.cpp
)
target_include_directories(parkrl_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(parkrl_core PUBLIC Eigen3::Eigen)
