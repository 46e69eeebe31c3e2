add_library(parkrl_trainer
  probe_envs.cpp
  parking_batch_env.cpp
  ppo.cpp
  sac.cpp
  train_config_yaml.cpp
  curriculum.cpp
  checkpoint.cpp
  agent.cpp
  imitation.cpp
  trainer.cpp
  evaluate.cpp
  stats.cpp
  metrics.cpp
  metrics_report.cpp
  progress_log.cpp
  comparison.cpp
  communicator.cpp
  tensorboard.cpp
  safetensors.cpp
)
target_link_libraries(parkrl_trainer PUBLIC parkrl_env parkrl_core Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json yaml-cpp Boost::headers OpenMP::OpenMP_CXX)
target_include_directories(parkrl_trainer PUBLIC ${PROJECT_SOURCE_DIR})

# Data-parallel training over MPI (issue 7): built when MPI is found and
# PARKRL_MPI is on; without it the single-process program is the same.
if(PARKRL_MPI AND MPI_CXX_FOUND)
  target_sources(parkrl_trainer PRIVATE mpi_communicator.cpp)
  target_compile_definitions(parkrl_trainer PRIVATE PARKRL_HAVE_MPI)
  target_link_libraries(parkrl_trainer PRIVATE MPI::MPI_CXX)
endif()
