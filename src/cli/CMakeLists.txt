add_library(parkrl_cli_lib
  app.cpp
  flag_checks.cpp
  key_value_flag.cpp
  tracker_flag.cpp
  traffic_flag.cpp
  mask_flag.cpp
  escape_flag.cpp
  atomic_dir.cpp
  generate_cmd.cpp
  bench_cmd.cpp
  bench_plan.cpp
  bench_decide.cpp
  bench_clone.cpp
  scan_cmd.cpp
  drive_cmd.cpp
  train_cmd.cpp
  eval_cmd.cpp
  render_cmd.cpp
  compare_cmd.cpp
  tiers_cmd.cpp
  plan_cmd.cpp
  export_cmd.cpp
)
target_link_libraries(parkrl_cli_lib PUBLIC parkrl_onnx_export parkrl_trainer parkrl_env parkrl_plan parkrl_sim_pcl parkrl_sim parkrl_scenario parkrl_render parkrl_sumo
  PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json)
add_executable(parkrl main.cpp)
target_link_libraries(parkrl PRIVATE parkrl_cli_lib CLI11::CLI11)
