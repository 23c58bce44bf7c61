#include "studies/prediction_data.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include "core/random.h"
#include "imaging/error_model.h"
#include "studies/command_support.h"
#include "studies/csv.h"
#include "studies/csv_reader.h"
#include "studies/observation.h"

namespace throwcam {
namespace {

constexpr std::uint64_t kSplitTag = 0x73706c6974ULL;  // "split"
const char* const kHeader =
    "throw,split,frame,t_s,role,x_m,y_m,z_m,sigma_mm,true_x_m,true_y_m,true_z_m";

}  // namespace

FlightPrior FlightPriorOf(const Study& study) {
  FlightPrior p;
  p.object = study.object;
  p.environment = study.environment;
  p.capture = study.capture;
  p.drag_jitter = study.launch.jitter.drag_coefficient;
  return p;
}

DatasetBuild BuildDataset(const Study& study, const DatasetOptions& options) {
  const PredictionOptions& po = study.prediction;
  std::string names;
  for (const std::string& n : po.cameras) names += (names.empty() ? "" : ",") + n;
  const std::vector<int> indices = SelectCameras(study, names);
  const std::vector<Camera> all = study.MakeCameras();
  std::vector<Camera> cameras;
  DatasetBuild out;
  for (int i : indices) {
    cameras.push_back(all[static_cast<size_t>(i)]);
    out.cameras.push_back(all[static_cast<size_t>(i)].name);
  }

  ObserveOptions observe;
  observe.pipeline = options.sensor.empty() ? po.sensor : options.sensor;
  observe.threads = options.threads;
  const int total = po.throws + po.TestThrows();
  THROWCAM_CHECK(options.first_throw >= 0 && options.first_throw <= total, "first throw",
                 options.first_throw);
  observe.first_throw = options.first_throw;
  observe.throws = options.throws < 0 ? total - options.first_throw
                                      : std::min(options.throws, total - options.first_throw);
  observe.show_progress = options.show_progress;
  const std::vector<ThrowObservation> throws = ObserveThrows(study, cameras, indices, observe);

  // Validation throws: a seeded shuffle of the training range, the first share of it.
  std::vector<int> order(static_cast<size_t>(po.throws));
  std::iota(order.begin(), order.end(), 0);
  Rng rng(static_cast<std::uint64_t>(study.seed), kSplitTag);
  rng.Shuffle(order);
  const auto validation_count = static_cast<size_t>(
      std::max(1.0, std::round(po.validation_fraction * po.throws)));
  std::vector<bool> is_validation(static_cast<size_t>(po.throws), false);
  for (size_t i = 0; i < validation_count && i < order.size(); ++i)
    is_validation[static_cast<size_t>(order[i])] = true;

  PredictionDataset& data = out.data;
  data.observed_frames = po.observed_frames;
  data.predicted_frames = po.predicted_frames;
  data.fps = study.capture.fps;
  const int needed = po.observed_frames + po.predicted_frames;
  for (size_t item = 0; item < throws.size(); ++item) {
    const ThrowObservation& t = throws[item];
    const auto i = static_cast<size_t>(options.first_throw) + item;
    if (t.truth.frames() < needed) {
      ++out.excluded_short;
      continue;
    }
    PredictionSample s;
    s.throw_index = static_cast<int>(i);
    s.split = static_cast<int>(i) >= po.throws ? Split::kTest
              : is_validation[i]               ? Split::kValidation
                                               : Split::kTrain;
    bool lost = false;
    for (int k = 0; k < po.observed_frames; ++k) {
      const FrameObservation& f = t.frames[static_cast<size_t>(k)];
      if (!f.reconstruction.ok()) {
        lost = true;
        break;
      }
      const Vec3& x = f.reconstruction.position_m;
      // The estimate's own covariance (fused); the analytic model's where it has none.
      Mat3 cov = f.reconstruction.covariance_m2;
      if (!(cov.trace() > 0)) {
        const auto predicted = PredictCovariance(cameras, x, study.object.radius_m,
                                                 study.imaging.noise_model);
        if (predicted) cov = *predicted;
      }
      s.observed.t_s.push_back(t.truth.t_s[static_cast<size_t>(k)]);
      s.observed.position_m.push_back(x);
      s.observed.sigma_m.push_back(cov.trace() > 0 ? std::sqrt(cov.trace() / 3.0) : 0.0);
      s.observed_truth_m.push_back(t.truth.position_m[static_cast<size_t>(k)]);
    }
    if (lost) {
      ++out.excluded_lost;
      continue;
    }
    for (int k = 0; k < po.observed_frames; ++k) {
      out.observed_error_sum_mm += 1000.0 * (s.observed.position_m[static_cast<size_t>(k)] -
                                             s.observed_truth_m[static_cast<size_t>(k)])
                                                .norm();
      ++out.observed_error_count;
    }
    for (int k = po.observed_frames; k < needed; ++k) {
      s.future_t_s.push_back(t.truth.t_s[static_cast<size_t>(k)]);
      s.future_m.push_back(t.truth.position_m[static_cast<size_t>(k)]);
    }
    data.samples.push_back(std::move(s));
  }
  return out;
}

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
