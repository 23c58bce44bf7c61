// dataset.csv, the file of the prediction dataset that `dataset` writes and `train`,
// `evaluate` and `predict` read: one row per frame,
//   throw,split,frame,t_s,role,x_m,y_m,z_m,sigma_mm,true_x_m,true_y_m,true_z_m
// where 'observed' rows carry the reconstruction (x_m ...) and its sigma beside the truth, and
// 'actual' rows the truth only.
#pragma once

#include <filesystem>
#include <string>

#include "prediction/dataset.h"
#include "studies/study.h"

namespace throwcam {

// The rows of `data`, with the header line first when `header`.
std::string DatasetCsv(const PredictionDataset& data, bool header = true);
// Reads dataset.csv; InputError at file:line:col when it is malformed or does not have the
// study's observed and predicted frame counts.
PredictionDataset ReadDataset(const std::filesystem::path& path, const Study& study);

}  // namespace throwcam
