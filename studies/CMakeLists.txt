throwcam_add_library(studies
  SOURCES study.cc yaml_archive.cc study_loader.cc output_dir.cc command_support.cc
          simulate_command.cc params_command.cc calibration_file.cc backgrounds.cc
          observation.cc observe_command.cc render_command.cc
          calibrate_noise_command.cc track_command.cc
          check_model_command.cc grid_command.cc
          plan_command.cc subsets_command.cc
          csv_reader.cc prediction_data.cc
  DEPS throwcam::dynamics throwcam::imaging throwcam::planner throwcam::prediction yaml-cpp
       nlohmann_json::nlohmann_json opencv_imgcodecs)

# The commands that use the Bi-LSTM (and report, which runs them): the only part of the
# executable that links LibTorch.
throwcam_add_library(prediction_commands
  SOURCES prediction_commands.cc report_command.cc
  DEPS throwcam::studies throwcam::prediction_bilstm)

add_executable(throwcam main.cc)
target_compile_options(throwcam PRIVATE ${THROWCAM_WARNINGS})
target_link_libraries(throwcam PRIVATE throwcam::prediction_commands CLI11::CLI11)
