find_package(benchmark REQUIRED)
add_executable(parkrl_bench_generate generate_bench.cpp)
target_link_libraries(parkrl_bench_generate PRIVATE parkrl_scenario benchmark::benchmark_main)
target_compile_definitions(parkrl_bench_generate PRIVATE PARKRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(parkrl_bench_generate PRIVATE ${PROJECT_SOURCE_DIR}/tests)

add_executable(parkrl_bench_sim sim_bench.cpp)
target_link_libraries(parkrl_bench_sim PRIVATE parkrl_sim benchmark::benchmark_main)
target_compile_definitions(parkrl_bench_sim PRIVATE PARKRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(parkrl_bench_sim PRIVATE ${PROJECT_SOURCE_DIR}/tests)

add_executable(parkrl_bench_env env_bench.cpp)
target_link_libraries(parkrl_bench_env PRIVATE parkrl_env benchmark::benchmark_main)
target_compile_definitions(parkrl_bench_env PRIVATE PARKRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(parkrl_bench_env PRIVATE ${PROJECT_SOURCE_DIR}/tests)

add_executable(parkrl_bench_plan plan_bench.cpp)
target_link_libraries(parkrl_bench_plan PRIVATE parkrl_plan benchmark::benchmark_main)
target_compile_definitions(parkrl_bench_plan PRIVATE PARKRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(parkrl_bench_plan PRIVATE ${PROJECT_SOURCE_DIR}/tests)

add_executable(parkrl_bench_sumo sumo_bench.cpp)
target_link_libraries(parkrl_bench_sumo PRIVATE parkrl_sumo benchmark::benchmark_main)
