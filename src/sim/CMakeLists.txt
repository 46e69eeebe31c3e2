add_library(parkrl_sim
  ode_runtime.cpp
  ackermann.cpp
  parking_check.cpp
  world.cpp
  ray_scanner.cpp
  bench_drive.cpp
)
target_link_libraries(parkrl_sim PUBLIC parkrl_scenario parkrl_core PRIVATE PkgConfig::ODE Threads::Threads)

# PCL only here: clouds and PCD files (docs/toolchain.md: name the components).
add_library(parkrl_sim_pcl point_cloud.cpp)
target_link_libraries(parkrl_sim_pcl PUBLIC parkrl_sim ${PCL_LIBRARIES})
target_include_directories(parkrl_sim_pcl SYSTEM PUBLIC ${PCL_INCLUDE_DIRS})
target_compile_definitions(parkrl_sim_pcl PUBLIC ${PCL_DEFINITIONS})
parkrl_internal_headers(parkrl_sim)
