# The learning side, in four libraries whose link lines state the boundaries
# (docs/architecture.md, "Folders"):
#   parkrl_rl          rl/     MLP, Adam, PPO, SAC, buffers, communicators: no env
#   parkrl_run_io      io/     checkpoints, safetensors, TensorBoard, progress.csv
#   parkrl_eval_stats  stats/  episode metrics, bootstrap, Welch, comparisons
#   parkrl_trainer     .       the run YAML, curriculum, imitation, the loop,
#                              evaluation: the only one that sees the env
add_library(parkrl_rl
  rl/ppo.cpp
  rl/sac.cpp
  rl/communicator.cpp
  rl/rank_payload.cpp
)
target_link_libraries(parkrl_rl PUBLIC parkrl_core Eigen3::Eigen PRIVATE OpenMP::OpenMP_CXX)
target_include_directories(parkrl_rl PUBLIC ${PROJECT_SOURCE_DIR})

# Data-parallel training over MPI: built when MPI is found and
# PARKRL_MPI is on; without it the single-process program is the same.
if(PARKRL_MPI AND MPI_CXX_FOUND)
  target_sources(parkrl_rl PRIVATE rl/mpi_communicator.cpp)
  target_compile_definitions(parkrl_rl PRIVATE PARKRL_HAVE_MPI)
  target_link_libraries(parkrl_rl PRIVATE MPI::MPI_CXX)
endif()

add_library(parkrl_run_io
  io/checkpoint.cpp
  io/safetensors.cpp
  io/tensorboard.cpp
  io/progress_log.cpp
)
target_link_libraries(parkrl_run_io PUBLIC parkrl_core PRIVATE nlohmann_json::nlohmann_json Boost::headers)
target_include_directories(parkrl_run_io PUBLIC ${PROJECT_SOURCE_DIR})

add_library(parkrl_eval_stats
  stats/stats.cpp
  stats/metrics.cpp
  stats/metrics_report.cpp
  stats/comparison.cpp
  stats/tiers_table.cpp
)
target_link_libraries(parkrl_eval_stats PUBLIC parkrl_scenario parkrl_run_io PRIVATE nlohmann_json::nlohmann_json Boost::headers)
target_include_directories(parkrl_eval_stats PUBLIC ${PROJECT_SOURCE_DIR})

add_library(parkrl_trainer
  parking_batch_env.cpp
  train_config_yaml.cpp
  curriculum.cpp
  agent.cpp
  imitation.cpp
  trainer.cpp
  run_state.cpp
  widen_inputs.cpp
  progress_reporter.cpp
  evaluate.cpp
)
target_link_libraries(parkrl_trainer PUBLIC parkrl_rl parkrl_run_io parkrl_eval_stats parkrl_env parkrl_core
  PRIVATE nlohmann_json::nlohmann_json yaml-cpp Boost::headers OpenMP::OpenMP_CXX)
target_include_directories(parkrl_trainer PUBLIC ${PROJECT_SOURCE_DIR})
parkrl_internal_headers(parkrl_trainer)  # the loop's own stages (run_state, progress_reporter)

# A trained actor as an ONNX model (export/): ONNX's protobuf classes stay
# inside this library (Debian's libonnx-dev and libprotobuf-dev).
find_package(Protobuf REQUIRED)
find_package(ONNX 1.12 CONFIG REQUIRED)
add_library(parkrl_onnx_export export/onnx_export.cpp)
target_link_libraries(parkrl_onnx_export PUBLIC parkrl_trainer PRIVATE onnx onnx_proto)
target_include_directories(parkrl_onnx_export PUBLIC ${PROJECT_SOURCE_DIR})
