add_library(parkrl_trainer
  probe_envs.cpp
  parking_batch_env.cpp
  ppo.cpp
  sac.cpp
  train_config_yaml.cpp
  curriculum.cpp
  checkpoint.cpp
  agent.cpp
  trainer.cpp
  evaluate.cpp
  tensorboard.cpp
  safetensors.cpp
)
target_link_libraries(parkrl_trainer PUBLIC parkrl_env parkrl_core Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json yaml-cpp)
target_include_directories(parkrl_trainer PUBLIC ${PROJECT_SOURCE_DIR})
