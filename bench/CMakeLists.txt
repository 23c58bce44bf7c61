add_executable(dynamics_bench dynamics_bench.cc)
target_link_libraries(dynamics_bench PRIVATE throwcam::dynamics benchmark::benchmark)

add_executable(imaging_bench imaging_bench.cc)
target_link_libraries(imaging_bench PRIVATE throwcam::workflows benchmark::benchmark)
target_compile_definitions(imaging_bench PRIVATE THROWCAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(prediction_bench prediction_bench.cc)
target_link_libraries(prediction_bench PRIVATE throwcam::prediction_bilstm benchmark::benchmark)
