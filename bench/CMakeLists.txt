add_executable(dynamics_bench dynamics_bench.cc)
target_link_libraries(dynamics_bench PRIVATE throwcam::dynamics benchmark::benchmark)
