find_package(GTest REQUIRED)
include(GoogleTest)

# Tiny environments with known optima for the learners' tests (support/).
add_library(parkrl_test_support support/probe_envs.cpp)
target_include_directories(parkrl_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(parkrl_test_support PUBLIC parkrl_rl)

add_executable(parkrl_tests
  core/geometry_test.cpp
  core/rng_test.cpp
  core/text_file_test.cpp
  core/error_test.cpp
  core/stale_files_test.cpp
  sumo/readers_test.cpp
  sumo/sumo_oracle_test.cpp
  sumo/traffic_test.cpp
  scenario/traffic_scenario_test.cpp
  sim/world_traffic_test.cpp
  plan/traffic_escape_test.cpp
  plan/traffic_yield_test.cpp
  plan/parking_manoeuvres_test.cpp
  scenario/spec_yaml_test.cpp
  scenario/generator_test.cpp
  scenario/scenario_json_test.cpp
  scenario/scenario_export_test.cpp
  render/birdseye_test.cpp
  scenario/vehicle_yaml_test.cpp
  scenario/episode_json_test.cpp
  sim/parking_check_test.cpp
  sim/world_test.cpp
  env/reward_test.cpp
  env/parking_env_test.cpp
  env/episode_prefetch_test.cpp
  env/action_map_test.cpp
  env/action_mask_test.cpp
  env/map_slot_edge_test.cpp
  env/map_lines_test.cpp
  env/scripted_driver_test.cpp
  env/controller_test.cpp
  env/stall_escape_test.cpp
  env/pose_history_test.cpp
  trainer/widen_inputs_test.cpp
  trainer/rl/math_test.cpp
  trainer/rl/ppo_test.cpp
  trainer/rl/gear_head_test.cpp
  trainer/rl/sac_test.cpp
  trainer/io/checkpoint_test.cpp
  trainer/train_test.cpp
  trainer/run_file_keys_test.cpp
  trainer/curriculum_test.cpp
  trainer/stats/metrics_test.cpp
  trainer/rl/synced_stats_test.cpp
  render/episode_view_test.cpp
  sim/ray_scanner_test.cpp
  plan/reeds_shepp_test.cpp
  plan/footprint_checker_test.cpp
  plan/hybrid_astar_test.cpp
  plan/route_planner_test.cpp
  plan/path_start_test.cpp
  plan/path_tracker_test.cpp
  env/planner_driver_test.cpp
  env/route_guide_test.cpp
  env/replan_teacher_test.cpp
  env/slot_observation_test.cpp
  trainer/imitation_test.cpp
  trainer/rl/rank_payload_test.cpp
  trainer/io/progress_log_test.cpp
  trainer/stats/metrics_report_test.cpp
  trainer/stats/comparison_test.cpp
  trainer/stats/tiers_table_test.cpp
  scenario/occupancy_test.cpp
  render/montage_test.cpp
)
target_include_directories(parkrl_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(parkrl_tests PRIVATE parkrl_test_support parkrl_trainer parkrl_env parkrl_plan parkrl_sim_pcl parkrl_sim parkrl_scenario parkrl_render parkrl_sumo SUMO::libsumocpp nlohmann_json::nlohmann_json yaml-cpp GTest::gtest_main)
target_compile_definitions(parkrl_tests PRIVATE
  PARKRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}" PARKRL_BINARY="$<TARGET_FILE:parkrl>")
gtest_discover_tests(parkrl_tests PROPERTIES ENVIRONMENT "SUMO_HOME=/usr/share/sumo" DISCOVERY_TIMEOUT 60)

# Internal headers stay inside their module (tests/layout).
add_test(NAME Layout.InternalHeadersStayInTheirModule
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/layout/internal_headers.cmake)

# The ONNX export against a real runtime: OpenCV's dnn module reads the models.
find_package(OpenCV 4 REQUIRED COMPONENTS dnn)
add_executable(parkrl_onnx_tests trainer/export/onnx_export_test.cpp)
target_include_directories(parkrl_onnx_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(parkrl_onnx_tests PRIVATE parkrl_onnx_export parkrl_trainer opencv_dnn GTest::gtest_main)
target_compile_definitions(parkrl_onnx_tests PRIVATE PARKRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(parkrl_onnx_tests PROPERTIES ENVIRONMENT "SUMO_HOME=/usr/share/sumo" DISCOVERY_TIMEOUT 60)

# The command line's parsing and flag checks (the CLI library; nothing runs).
add_executable(parkrl_cli_tests cli/flags_test.cpp cli/tracker_flag_test.cpp cli/traffic_flag_test.cpp cli/mask_flag_test.cpp)
target_include_directories(parkrl_cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(parkrl_cli_tests PRIVATE PARKRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(parkrl_cli_tests PRIVATE parkrl_cli_lib CLI11::CLI11 GTest::gtest_main)
gtest_discover_tests(parkrl_cli_tests DISCOVERY_TIMEOUT 60)

add_subdirectory(cli)
add_subdirectory(bench)

# Data-parallel training: mpirun -np 2 on loopback (README.md, data-parallel training).
if(TARGET MPI::MPI_CXX AND PARKRL_MPI)
  find_program(PARKRL_MPIRUN mpirun)
  add_executable(parkrl_mpi_check mpi/mpi_check.cpp)
  target_include_directories(parkrl_mpi_check PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(parkrl_mpi_check PRIVATE parkrl_test_support parkrl_trainer)
  if(PARKRL_MPIRUN)
    add_test(NAME mpi.two_ranks
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi/mpi_test.sh $<TARGET_FILE:parkrl_mpi_check> $<TARGET_FILE:parkrl> ${PROJECT_SOURCE_DIR})
    set_tests_properties(mpi.two_ranks PROPERTIES ENVIRONMENT "SUMO_HOME=/usr/share/sumo" TIMEOUT 300)
  endif()
endif()

# The Python package (tests/python, unittest): one ctest per file, Debian's
# interpreter, the build tree's package on the path.
if(TARGET parkrl_python)
  foreach(name env vec_env scenarios policy)
    add_test(NAME python.${name}
      COMMAND ${Python3_EXECUTABLE} -m unittest -v test_${name}
      WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
    set_tests_properties(python.${name} PROPERTIES TIMEOUT 600
      ENVIRONMENT "PYTHONPATH=${PARKRL_PYTHON_DIR};SUMO_HOME=/usr/share/sumo;PARKRL_BINARY=$<TARGET_FILE:parkrl>")
  endforeach()
  # The PyTorch example runs end to end (two updates, two evaluation episodes).
  add_test(NAME python.example_ppo_torch
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/ppo_torch.py --steps 2048 --eval-episodes 2)
  set_tests_properties(python.example_ppo_torch PROPERTIES TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${PARKRL_PYTHON_DIR};SUMO_HOME=/usr/share/sumo")
endif()
