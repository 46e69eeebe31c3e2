add_library(parkrl_env
  scenario_sampler.cpp
  observation.cpp
  reward.cpp
  action_map.cpp
  parking_env.cpp
  vec_env.cpp
  rollout.cpp
  builtin_controllers.cpp
  held_out_seeds.cpp
  scripted_driver.cpp
  route_guide.cpp
  planner_driver.cpp
  shot_assist.cpp
  demonstrations.cpp
  replan_teacher.cpp
)
target_link_libraries(parkrl_env PUBLIC parkrl_sim parkrl_plan parkrl_scenario PRIVATE OpenMP::OpenMP_CXX)
