find_package(benchmark REQUIRED)
add_executable(sinew_bench bench_update.cpp)
target_link_libraries(sinew_bench PRIVATE sinew_io benchmark::benchmark)
target_compile_definitions(sinew_bench PRIVATE SINEW_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")

add_executable(sinew_bench_render bench_render.cpp)
target_link_libraries(sinew_bench_render PRIVATE sinew_io sinew_render sinew_headless benchmark::benchmark)
target_compile_definitions(sinew_bench_render PRIVATE SINEW_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")

# The crowd path: K1/K2/K3 and the streaming-copy memory bound (bench/results/, docs/performance.md).
add_executable(sinew_bench_batch bench_batch.cpp)
target_link_libraries(sinew_bench_batch PRIVATE sinew_io benchmark::benchmark)
target_compile_definitions(sinew_bench_batch PRIVATE SINEW_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")

add_executable(sinew_bench_physics bench_physics.cpp)
target_link_libraries(sinew_bench_physics PRIVATE sinew_physics sinew_io benchmark::benchmark)
target_include_directories(sinew_bench_physics PRIVATE ${PROJECT_SOURCE_DIR}/src/physics)  # articulation.hpp
target_compile_definitions(sinew_bench_physics PRIVATE SINEW_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")

# The human as an MJCF ragdoll, for bench/mujoco/ragdoll.py (MuJoCo's mj_step beside sinew's).
add_executable(sinew_ragdoll_mjcf mujoco/ragdoll_mjcf.cpp)
target_link_libraries(sinew_ragdoll_mjcf PRIVATE sinew_physics sinew_io)
target_include_directories(sinew_ragdoll_mjcf PRIVATE ${PROJECT_SOURCE_DIR}/src/physics)  # articulation.hpp
