#include "studies/dataset_file.h"

#include <algorithm>
#include <map>

#include "studies/csv_table.h"
#include "studies/csv_writer.h"

namespace throwcam {
namespace {

const char* const kHeader =
    "throw,split,frame,t_s,role,x_m,y_m,z_m,sigma_mm,true_x_m,true_y_m,true_z_m";

}  // namespace

std::string DatasetCsv(const PredictionDataset& data, bool header) {
  CsvWriter csv(kHeader);
  for (const PredictionSample& s : data.samples) {
    auto row = [&](int frame, double t, const char* role, const Vec3* x, double sigma_m,
                   const Vec3& truth) {
      csv.Int(s.throw_index).Text(SplitName(s.split)).Int(frame).Fixed(t, 9).Text(role);
      if (x) {
        for (int c = 0; c < 3; ++c) csv.Fixed((*x)[c], 9);
        csv.Fixed(1000.0 * sigma_m, 6);
      } else {
        csv.Text("").Text("").Text("").Text("");
      }
      for (int c = 0; c < 3; ++c) csv.Fixed(truth[c], 9);
      csv.EndRow();
    };
    for (size_t k = 0; k < s.observed.position_m.size(); ++k) {
      row(static_cast<int>(k), s.observed.t_s[k], "observed", &s.observed.position_m[k],
          s.observed.sigma_m[k], s.observed_truth_m[k]);
    }
    for (size_t k = 0; k < s.future_m.size(); ++k) {
      row(static_cast<int>(s.observed.position_m.size() + k), s.future_t_s[k], "actual", nullptr,
          0.0, s.future_m[k]);
    }
  }
  if (header) return csv.str();
  return csv.str().substr(csv.str().find('\n') + 1);
}

PredictionDataset ReadDataset(const std::filesystem::path& path, const Study& study) {
  const CsvTable csv = CsvTable::Read(path);
  const size_t c_throw = csv.Column("throw"), c_split = csv.Column("split"),
               c_frame = csv.Column("frame"), c_t = csv.Column("t_s"), c_role = csv.Column("role"),
               c_sigma = csv.Column("sigma_mm");
  const size_t c_x[3] = {csv.Column("x_m"), csv.Column("y_m"), csv.Column("z_m")};
  const size_t c_true[3] = {csv.Column("true_x_m"), csv.Column("true_y_m"),
                            csv.Column("true_z_m")};
  PredictionDataset data;
  data.observed_frames = study.prediction.observed_frames;
  data.predicted_frames = study.prediction.predicted_frames;
  data.fps = study.capture.fps;
  const int per_throw = data.observed_frames + data.predicted_frames;
  if (csv.rows() == 0) throw InputError(SourceLocation{csv.file(), 1, 1}, "no throws in the dataset");
  std::map<std::string, Split> splits = {
      {"train", Split::kTrain}, {"validation", Split::kValidation}, {"test", Split::kTest}};
  for (size_t r = 0; r < csv.rows();) {
    PredictionSample s;
    s.throw_index = static_cast<int>(csv.Integer(r, c_throw));
    const auto split = splits.find(csv.Text(r, c_split));
    if (split == splits.end()) {
      throw InputError(csv.At(r, c_split), "split must be train, validation or test, found '" +
                                               csv.Text(r, c_split) + "'");
    }
    s.split = split->second;
    for (int k = 0; k < per_throw; ++k, ++r) {
      if (r >= csv.rows() || csv.Integer(r, c_throw) != s.throw_index) {
        const size_t at = std::min(r, csv.rows() - 1);
        throw InputError(csv.At(at, c_throw),
                         "throw " + std::to_string(s.throw_index) + " has " + std::to_string(k) +
                             " frames; the study's prediction section asks for " +
                             std::to_string(data.observed_frames) + " observed + " +
                             std::to_string(data.predicted_frames) + " predicted");
      }
      if (csv.Integer(r, c_frame) != k) {
        throw InputError(csv.At(r, c_frame), "expected frame " + std::to_string(k));
      }
      const bool observed = k < data.observed_frames;
      if (csv.Text(r, c_role) != (observed ? "observed" : "actual")) {
        throw InputError(csv.At(r, c_role),
                         std::string("expected role '") + (observed ? "observed" : "actual") +
                             "' for frame " + std::to_string(k) + " (the study observes " +
                             std::to_string(data.observed_frames) + " frames)");
      }
      const double t = csv.Number(r, c_t);
      const Vec3 truth(csv.Number(r, c_true[0]), csv.Number(r, c_true[1]),
                       csv.Number(r, c_true[2]));
      if (observed) {
        s.observed.t_s.push_back(t);
        s.observed.position_m.emplace_back(csv.Number(r, c_x[0]), csv.Number(r, c_x[1]),
                                           csv.Number(r, c_x[2]));
        s.observed.sigma_m.push_back(csv.Number(r, c_sigma) / 1000.0);
        s.observed_truth_m.push_back(truth);
      } else {
        s.future_t_s.push_back(t);
        s.future_m.push_back(truth);
      }
    }
    if (r < csv.rows() && csv.Integer(r, c_throw) == s.throw_index) {
      throw InputError(csv.At(r, c_frame),
                       "throw " + std::to_string(s.throw_index) + " has more than " +
                           std::to_string(per_throw) + " frames; the study asks for " +
                           std::to_string(data.observed_frames) + " observed + " +
                           std::to_string(data.predicted_frames) + " predicted");
    }
    data.samples.push_back(std::move(s));
  }
  return data;
}

}  // namespace throwcam
