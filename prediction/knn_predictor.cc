#include "prediction/knn_predictor.h"

#include <algorithm>
#include <numeric>

#include "core/check.h"

namespace throwcam {

KnnPredictor::KnnPredictor(const std::vector<const PredictionSample*>& training, int neighbours)
    : neighbours_(neighbours) {
  THROWCAM_CHECK(!training.empty() && neighbours >= 1, "training throws", training.size(),
                 "neighbours", neighbours);
  observed_frames_ = training.front()->observed.frames();
  predicted_frames_ = static_cast<int>(training.front()->future_m.size());
  for (const PredictionSample* s : training) {
    THROWCAM_CHECK(s->observed.frames() == observed_frames_ &&
                       static_cast<int>(s->future_m.size()) == predicted_frames_,
                   "throw", s->throw_index, "has another shape");
    for (const Vec3& p : s->observed.position_m) inputs_.insert(inputs_.end(), p.data(), p.data() + 3);
    for (const Vec3& p : s->future_m) outputs_.insert(outputs_.end(), p.data(), p.data() + 3);
  }
}

PredictedTrack KnnPredictor::Predict(const ObservedTrack& observed,
                                     const std::vector<double>& future_t_s) const {
  THROWCAM_CHECK(observed.frames() == observed_frames_, "k-NN was built on", observed_frames_,
                 "observed frames, got", observed.frames());
  THROWCAM_CHECK(static_cast<int>(future_t_s.size()) == predicted_frames_,
                 "k-NN predicts", predicted_frames_, "frames, asked for", future_t_s.size());
  const size_t in = 3 * static_cast<size_t>(observed_frames_);
  const size_t count = inputs_.size() / in;
  std::vector<std::pair<double, size_t>> distance(count);
  for (size_t j = 0; j < count; ++j) {
    double d = 0.0;
    const double* x = &inputs_[j * in];
    for (size_t f = 0; f < static_cast<size_t>(observed_frames_); ++f) {
      for (size_t c = 0; c < 3; ++c) {
        const double e = x[3 * f + c] - observed.position_m[f][static_cast<Eigen::Index>(c)];
        d += e * e;
      }
    }
    distance[j] = {d, j};  // ties go to the earlier training throw
  }
  const auto k = std::min(static_cast<size_t>(neighbours_), count);
  std::partial_sort(distance.begin(), distance.begin() + static_cast<std::ptrdiff_t>(k),
                    distance.end());
  PredictedTrack out;
  out.future_m.assign(static_cast<size_t>(predicted_frames_), Vec3::Zero());
  const size_t o = 3 * static_cast<size_t>(predicted_frames_);
  for (size_t n = 0; n < k; ++n) {
    const double* y = &outputs_[distance[n].second * o];
    for (size_t f = 0; f < static_cast<size_t>(predicted_frames_); ++f)
      out.future_m[f] += Vec3(y[3 * f], y[3 * f + 1], y[3 * f + 2]) / static_cast<double>(k);
  }
  return out;
}

MeanFuturePredictor::MeanFuturePredictor(const std::vector<const PredictionSample*>& training) {
  THROWCAM_CHECK(!training.empty(), "no training throws");
  mean_.assign(training.front()->future_m.size(), Vec3::Zero());
  for (const PredictionSample* s : training) {
    THROWCAM_CHECK(s->future_m.size() == mean_.size(), "throw", s->throw_index,
                   "has another shape");
    for (size_t k = 0; k < mean_.size(); ++k)
      mean_[k] += s->future_m[k] / static_cast<double>(training.size());
  }
}

PredictedTrack MeanFuturePredictor::Predict(const ObservedTrack& /*observed*/,
                                            const std::vector<double>& future_t_s) const {
  THROWCAM_CHECK(future_t_s.size() == mean_.size(), "predicts", mean_.size(),
                 "frames, asked for", future_t_s.size());
  return PredictedTrack{mean_, std::nullopt};
}

}  // namespace throwcam
