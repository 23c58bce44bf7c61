throwcam_add_library(prediction
  SOURCES dataset.cc physics_predictor.cc knn_predictor.cc catch_filter.cc part_filter.cc
  DEPS throwcam::dynamics throwcam::imaging Eigen3::Eigen)

# LibTorch stays here: only bilstm.cc includes it.
throwcam_add_library(prediction_bilstm
  SOURCES bilstm.cc
  DEPS throwcam::prediction ${TORCH_LIBRARIES})
