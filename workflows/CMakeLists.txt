# What a study runs, as functions on structs (docs/architecture.md): no CLI, no JSON, no stdout.
throwcam_add_library(workflows
  SOURCES observed_camera.cc checkpoint.cc planning.cc observe.cc simulate.cc render.cc
          calibrate_noise.cc rank_statistics.cc check_model.cc shard.cc grid_run.cc plan.cc subsets.cc scene_view.cc
          track.cc dataset.cc catch_error.cc identify.cc cross_validate.cc calibrate_rig.cc
          network.cc parts.cc
  DEPS throwcam::studies Ceres::ceres)

# The workflows of the trained predictors: the only ones that link LibTorch.
throwcam_add_library(workflows_prediction
  SOURCES predictors.cc train.cc evaluate.cc predict.cc
  DEPS throwcam::workflows throwcam::prediction_bilstm)
