// The physics predictor, the parabola and k-NN baselines and the paper's error measures,
// against closed forms and noise-free CVODE flights.
#include <gtest/gtest.h>

#include <cmath>

#include "core/check.h"
#include "dynamics/cvode_integrator.h"
#include "dynamics/flight_model.h"
#include "dynamics/flight_sensitivity.h"
#include "prediction/dataset.h"
#include "prediction/knn_predictor.h"
#include "prediction/physics_predictor.h"

namespace throwcam {
namespace {

FlightPrior PaperPrior(double drag_jitter) {
  FlightPrior p;
  p.capture.frames = 17;
  p.capture.catch_plane_y_m = 3.2;  // 17 frames for every throw here
  p.drag_jitter = drag_jitter;
  return p;
}

// A noise-free flight: frames 0..16 of a throw from `p0` with `v0` and drag `c_d`.
Trajectory Flight(const FlightPrior& prior, const Vec3& p0, const Vec3& v0, double c_d) {
  ObjectProperties object = prior.object;
  object.drag_coefficient = c_d;
  CvodeIntegrator integrator;
  return integrator.Fly(FlightModel::Make(object, prior.environment, Vec3::Zero()), p0, v0,
                        prior.capture);
}

ObservedTrack Observe(const Trajectory& t, int frames, double sigma_m) {
  ObservedTrack o;
  for (int k = 0; k < frames; ++k) {
    o.t_s.push_back(t.t_s[static_cast<size_t>(k)]);
    o.position_m.push_back(t.position_m[static_cast<size_t>(k)]);
    o.sigma_m.push_back(sigma_m);
  }
  return o;
}

std::vector<double> FutureTimes(const Trajectory& t, int from) {
  return std::vector<double>(t.t_s.begin() + from, t.t_s.end());
}

TEST(PhysicsPredictor, RecoversTheLaunchStateOfNoiseFreeThrows) {
  const FlightPrior prior = PaperPrior(0.0);
  PhysicsOptions options;
  options.drag = DragMode::kFixed;
  const PhysicsPredictor predictor(prior, options);
  const Vec3 launches[][2] = {{Vec3(0, 0, 0), Vec3(0, 10.9, 1.5)},
                              {Vec3(0.05, -0.02, 0.1), Vec3(0.4, 11.3, 1.1)},
                              {Vec3(-0.1, 0.1, -0.05), Vec3(-0.3, 10.6, 2.0)}};
  for (const auto& l : launches) {
    const Trajectory t = Flight(prior, l[0], l[1], prior.object.drag_coefficient);
    ASSERT_EQ(t.frames(), 17);
    const LaunchFit fit = predictor.Fit(Observe(t, 12, 0.0));
    EXPECT_LT((fit.position_m - l[0]).norm(), 1e-6);
    EXPECT_LT((fit.velocity_m_s - l[1]).norm(), 1e-6);
    const PredictedTrack p = predictor.Predict(Observe(t, 12, 0.0), FutureTimes(t, 12));
    ASSERT_EQ(p.future_m.size(), 5u);
    for (size_t k = 0; k < 5; ++k) EXPECT_LT((p.future_m[k] - t.position_m[12 + k]).norm(), 1e-6);
    ASSERT_TRUE(p.catch_m.has_value());
    EXPECT_LT((*p.catch_m - t.catch_event->position_m).norm(), 1e-6);
  }
}

TEST(PhysicsPredictor, FitsTheDragCoefficient) {
  const FlightPrior prior = PaperPrior(0.1);  // nominal 0.35 +/- 0.1
  const PhysicsPredictor predictor(prior, PhysicsOptions{});
  const Vec3 p0(0, 0, 0), v0(0.2, 11.0, 1.5);
  const double true_cd = 0.5;
  const Trajectory t = Flight(prior, p0, v0, true_cd);
  // 1 um positions: the data outweigh the drag prior by far.
  const LaunchFit fit = predictor.Fit(Observe(t, 12, 1e-6));
  EXPECT_NEAR(fit.drag_coefficient, true_cd, 1e-4);
  EXPECT_LT((fit.position_m - p0).norm(), 1e-6);
  EXPECT_LT((fit.velocity_m_s - v0).norm(), 1e-6);
  // With fixed drag the same flight is fitted worse: the drag matters at this accuracy.
  PhysicsOptions fixed;
  fixed.drag = DragMode::kFixed;
  const PredictedTrack wrong = PhysicsPredictor(prior, fixed).Predict(Observe(t, 12, 1e-6),
                                                                       FutureTimes(t, 12));
  EXPECT_GT((wrong.future_m.back() - t.position_m.back()).norm(), 1e-3);
}

TEST(PhysicsPredictor, HandlesLostFramesAndTakesStampsOffTheClockAsTheyAre) {
  const FlightPrior prior = PaperPrior(0.0);
  PhysicsOptions options;
  options.drag = DragMode::kFixed;
  const PhysicsPredictor predictor(prior, options);
  const Trajectory t = Flight(prior, Vec3::Zero(), Vec3(0, 11, 1.5), 0.35);
  ObservedTrack o = Observe(t, 12, 0.0);
  // Frames 3 and 7 lost.
  for (size_t k : {7u, 3u}) {
    o.t_s.erase(o.t_s.begin() + static_cast<long>(k));
    o.position_m.erase(o.position_m.begin() + static_cast<long>(k));
    o.sigma_m.erase(o.sigma_m.begin() + static_cast<long>(k));
  }
  const PredictedTrack p = predictor.Predict(o, FutureTimes(t, 12));
  EXPECT_LT((p.future_m.back() - t.position_m.back()).norm(), 1e-6);
  // A quarter frame late, and the ball where it was then: the same prediction.
  o.t_s[2] += 0.004;
  CvodeOptions tight;
  tight.relative_tolerance = 1e-11;
  tight.absolute_tolerance = 1e-12;
  LiftingFlight model;
  model.drag_per_m = FlightModel::Make(prior.object, prior.environment, Vec3::Zero()).drag_per_m;
  o.position_m[2] =
      SensitivityIntegrator(tight).Fly(model, Vec3::Zero(), Vec3(0, 11, 1.5), {o.t_s[2]}, false)
          .position_m[0];
  const PredictedTrack late = predictor.Predict(o, FutureTimes(t, 12));
  EXPECT_LT((late.future_m.back() - t.position_m.back()).norm(), 1e-6);
}

TEST(ParabolaPredictor, IsExactWithoutDrag) {
  FlightPrior prior = PaperPrior(0.0);
  prior.object.drag_coefficient = 0.0;
  const Vec3 p0(0.01, 0.02, 0.03), v0(0.3, 11, 1.5);
  const Trajectory t = Flight(prior, p0, v0, 0.0);
  const PredictedTrack p =
      ParabolaPredictor(prior).Predict(Observe(t, 12, 0.0), FutureTimes(t, 12));
  for (size_t k = 0; k < 5; ++k) EXPECT_LT((p.future_m[k] - t.position_m[12 + k]).norm(), 1e-8);
  ASSERT_TRUE(p.catch_m.has_value());
  EXPECT_LT((*p.catch_m - t.catch_event->position_m).norm(), 1e-8);
  // And misses by centimetres with the paper's drag: why the physics predictor fits drag.
  const Trajectory d = Flight(prior, p0, v0, 0.35);
  const PredictedTrack q =
      ParabolaPredictor(prior).Predict(Observe(d, 12, 0.0), FutureTimes(d, 12));
  EXPECT_GT((q.future_m.back() - d.position_m.back()).norm(), 5e-3);
}

TEST(KnnPredictor, AveragesTheNearestTrainingThrows) {
  const FlightPrior prior = PaperPrior(0.0);
  std::vector<PredictionSample> samples;
  for (int i = 0; i < 9; ++i) {
    const Trajectory t = Flight(prior, Vec3::Zero(), Vec3(0, 10.6 + 0.1 * i, 1.5), 0.35);
    PredictionSample s;
    s.throw_index = i;
    s.observed = Observe(t, 12, 0.0);
    s.future_t_s = FutureTimes(t, 12);
    s.future_m.assign(t.position_m.begin() + 12, t.position_m.end());
    samples.push_back(s);
  }
  std::vector<const PredictionSample*> train;
  for (const PredictionSample& s : samples) train.push_back(&s);
  // k = 1 on a training throw: its own future.
  const PredictedTrack own = KnnPredictor(train, 1).Predict(samples[4].observed, samples[4].future_t_s);
  for (size_t k = 0; k < 5; ++k) EXPECT_EQ(own.future_m[k], samples[4].future_m[k]);
  // k = 3: the mean of it and its two neighbours (speeds 10.9, 11.0, 11.1).
  const PredictedTrack mean = KnnPredictor(train, 3).Predict(samples[4].observed, samples[4].future_t_s);
  const Vec3 expected =
      (samples[3].future_m[4] + samples[4].future_m[4] + samples[5].future_m[4]) / 3.0;
  EXPECT_LT((mean.future_m[4] - expected).norm(), 1e-12);
}

TEST(MeanFuturePredictor, PredictsTheMeanTrainingFuture) {
  std::vector<PredictionSample> samples(2);
  samples[0].future_m = {Vec3(0, 1, 0), Vec3(0, 2, 0)};
  samples[1].future_m = {Vec3(0, 3, 0), Vec3(0, 4, 2)};
  const MeanFuturePredictor mean({&samples[0], &samples[1]});
  const PredictedTrack p = mean.Predict(ObservedTrack{}, {0.1, 0.2});
  EXPECT_EQ(p.future_m[0], Vec3(0, 2, 0));
  EXPECT_EQ(p.future_m[1], Vec3(0, 3, 1));
}

TEST(PredictionErrors, FollowThePapersEquations) {
  // Errors of 1, 2, 2 mm in the final point, 0 elsewhere.
  std::vector<Vec3> actual(5, Vec3(0, 1, 0)), predicted = actual;
  predicted[4] += Vec3(0.001, -0.002, 0.002);
  const PredictionErrors e = ErrorsOf(predicted, actual);
  EXPECT_NEAR(e.rmse_mm, std::sqrt(9.0 / 15.0), 1e-9);   // Eq. 4.1
  EXPECT_NEAR(e.mae_mm, 5.0 / 15.0, 1e-9);               // Eq. 4.2
  EXPECT_NEAR(e.final_rmse_mm, std::sqrt(9.0 / 3.0), 1e-9);  // Eq. 4.3
  EXPECT_NEAR(e.final_mae_mm, 5.0 / 3.0, 1e-9);          // Eq. 4.4
  // Pooled over two throws, one perfect.
  const TestSetErrors pooled = Aggregate({predicted, actual}, {actual, actual});
  EXPECT_NEAR(pooled.pooled.final_rmse_mm, std::sqrt(9.0 / 6.0), 1e-9);
  EXPECT_NEAR(pooled.pooled.final_mae_mm, 5.0 / 6.0, 1e-9);
  EXPECT_NEAR(pooled.final_rmse_max_mm, std::sqrt(3.0), 1e-9);
}

}  // namespace
}  // namespace throwcam
