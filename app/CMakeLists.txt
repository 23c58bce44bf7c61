# The throwcam executable: the command table, per command its options, run and writers, the
# output folders and the report. The only folder that knows CLI11, JSON and the terminal.
add_executable(throwcam
  main.cc command.cc output_dir.cc
  commands/simulate.cc commands/observe.cc commands/render.cc commands/track.cc
  commands/calibrate_noise.cc commands/check_model.cc commands/grid.cc commands/plan.cc
  commands/subsets.cc commands/prediction.cc commands/report.cc commands/params.cc
  commands/merge.cc)
target_include_directories(throwcam PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(throwcam PRIVATE ${THROWCAM_WARNINGS})
target_link_libraries(throwcam PRIVATE throwcam::workflows_prediction CLI11::CLI11
                      nlohmann_json::nlohmann_json)
