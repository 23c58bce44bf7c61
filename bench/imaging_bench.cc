// Imaging hot paths: one frame through render + detect + refine, the analytic model per frame,
// the plant as one camera sees it (752 x 480, ray cast), the objective of one camera with and
// without the plant study's world, and observe over 50 throws x 4 cameras with the image
// pipeline on two threads; and the planner's search for three freely aimed cameras.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>

#include "dynamics/cvode_integrator.h"
#include "imaging/detector.h"
#include "imaging/error_model.h"
#include "imaging/image_pipeline.h"
#include "imaging/part_pose.h"
#include "imaging/plant_view.h"
#include "imaging/renderer.h"
#include "imaging/sphere_model.h"
#include "planner/objective.h"
#include "studies/study_loader.h"
#include "tests/imaging/cluttered_plant.h"
#include "workflows/calibrate_rig.h"
#include "workflows/dataset.h"
#include "workflows/parts.h"
#include "workflows/observe.h"
#include "workflows/plan.h"
#include "workflows/planning.h"
#include "workflows/track.h"

namespace throwcam {
namespace {

const std::array<int, 3> kYellow = {206, 222, 60};

const Vec3 kBall(0.0, 1.6, 0.1);  // about 2.1 m from the camera: radius ~15 px

struct Frame {
  Camera camera;
  PlantView view;
  cv::Mat background;
  Frame() {
    camera.intrinsics = Intrinsics::Ideal(SensorOptions{});
    camera.pose = CameraPose::LookAt(Vec3(-0.2, -0.5, 0.1), Vec3::Zero());
    view = ClutteredView(camera, kBall, kYellow);
    background = view.image;
  }
};

void BM_Render(benchmark::State& state) {
  const Frame f;
  const Renderer renderer(f.camera, f.view, RenderOptions{}, 2.0, 1);
  Rng rng(1, 1);
  for (auto _ : state) benchmark::DoNotOptimize(renderer.Render({kBall}, 0.0322, kYellow, rng));
}
BENCHMARK(BM_Render)->Unit(benchmark::kMicrosecond);

// One rendered frame of the ball and a detector on its empty scene, refined (0) or paper (1).
struct DetectCase {
  Frame f;
  cv::Mat frame;
  DetectorOptions options;
  explicit DetectCase(int method) {
    const Renderer renderer(f.camera, f.view, RenderOptions{}, 2.0, 1);
    Rng rng(1, 1);
    frame = renderer.Render({kBall}, 0.0322, kYellow, rng);
    options.method = method == 0 ? DetectorMethod::kRefined : DetectorMethod::kPaper;
  }
  BallDetector Detector() const { return BallDetector(f.background, options, f.camera.intrinsics); }
};

void BM_Detect(benchmark::State& state) {
  const DetectCase c(static_cast<int>(state.range(0)));
  const BallDetector detector = c.Detector();
  for (auto _ : state) benchmark::DoNotOptimize(detector.Detect(c.frame));
  state.SetLabel(std::string(ToString(c.options.method)));
}
BENCHMARK(BM_Detect)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// The tracker's window around the ball (its outline 1.2 x, a pixel of uncertainty, the default
// 12 px margin), refined (0) and paper (1).
void BM_DetectInWindow(benchmark::State& state) {
  const DetectCase c(static_cast<int>(state.range(0)));
  const BallDetector detector = c.Detector();
  const auto truth = PredictSphere(c.f.camera, kBall, 0.0322);
  const int half = static_cast<int>(1.2 * truth->radius_px + 3.0 + 12.0);
  const cv::Rect window(static_cast<int>(truth->center_px.x()) - half,
                        static_cast<int>(truth->center_px.y()) - half, 2 * half + 1, 2 * half + 1);
  for (auto _ : state) benchmark::DoNotOptimize(detector.Detect(c.frame, window));
  state.SetLabel(std::string(ToString(c.options.method)) + ", " + std::to_string(2 * half + 1) +
                 " px window");
}
BENCHMARK(BM_DetectInWindow)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// track --online's work per frame set (images in memory, as a camera driver hands them over):
// the paper scene's C1, C3 and C4 over the lab, frame 8 of a throw; each camera's window from
// the estimator, detection in it, the measurement, the estimator's update and the catch point
// with its covariance.
void BM_OnlineFrameSet(benchmark::State& state) {
  const LoadedStudy loaded =
      LoadStudy(std::string(THROWCAM_SOURCE_DIR) + "/studies/paper/scene.yaml");
  const Study& study = loaded.study;
  std::vector<ObservedCamera> cameras =
      SelectCameras(study, {"C1", "C3", "C4"}, [](size_t) { return SourceLocation{}; });
  AttachViews(study, cameras);
  const std::vector<Camera> plain = CamerasOf(cameras);
  CvodeIntegrator cvode;
  const Trajectory t =
      cvode.Fly(DrawThrow(study.launch, study.object, 1, 0), study.environment, study.capture);
  constexpr int kFrame = 8;
  std::vector<BallDetector> detectors;
  std::vector<std::vector<cv::Mat>> images(plain.size());
  Rng rng(3, 1);
  for (const ObservedCamera& c : cameras) {
    detectors.emplace_back(c.view.image, study.imaging.detector, c.camera.intrinsics);
    const Renderer renderer(c.camera, c.view, study.imaging.render, c.noise_sigma_dn, 1);
    for (int k = 0; k <= kFrame; ++k) {
      images[detectors.size() - 1].push_back(renderer.Render({t.position_m[static_cast<size_t>(k)]},
                                                             study.object.radius_m,
                                                             study.object.color_rgb, rng));
    }
  }
  auto measure = [&](const CatchFilter& filter, int k, int* hits) {
    std::vector<Measurement> ms;
    const std::optional<ExpectedBall> ball = ExpectBall(filter, t.t_s[static_cast<size_t>(k)]);
    for (size_t c = 0; c < plain.size(); ++c) {
      const cv::Mat& image = images[c][static_cast<size_t>(k)];
      const auto window =
          ball ? TrackingWindow(plain[c], *ball, study.object.radius_m, 12.0) : std::nullopt;
      Detection d = window ? detectors[c].Detect(image, *window) : Detection{};
      if (d.status == DetectionStatus::kNotFound) {
        d = detectors[c].Detect(image);
      } else {
        ++*hits;
      }
      ms.push_back(MeasurementFromDetection(static_cast<int>(c), d, study.imaging.noise_model,
                                            plain[c].intrinsics));
    }
    return ms;
  };
  CatchFilter before(plain, FlightPriorOf(study));
  int hits = 0;
  for (int k = 0; k < kFrame; ++k)
    before.Update(t.t_s[static_cast<size_t>(k)], measure(before, k, &hits));
  hits = 0;
  for (auto _ : state) {
    CatchFilter filter = before;
    filter.Update(t.t_s[kFrame], measure(filter, kFrame, &hits));
    benchmark::DoNotOptimize(filter.Estimate());
  }
  state.SetLabel(std::to_string(hits / std::max<long>(1, state.iterations())) +
                 " of 3 cameras in their window");
}
BENCHMARK(BM_OnlineFrameSet)->Unit(benchmark::kMicrosecond);

// Two sets of `cameras` whose cameras from `first` on differ by the least step there is:
// alternated, they make the trajectory objective compute those cameras afresh every time (its
// kept contributions do not apply), as a search moving them does.
std::array<std::vector<Camera>, 2> Alternating(const std::vector<Camera>& cameras,
                                               size_t first = 0) {
  std::array<std::vector<Camera>, 2> sets = {cameras, cameras};
  for (size_t c = first; c < cameras.size(); ++c) {
    double& x = sets[1][c].pose.translation.x();
    x = std::nextafter(x, 1e9);
  }
  return sets;
}

// The planner's objectives of the paper's C1, C3, C4 (10 throws, the lab): trajectory with
// every camera moved between evaluations (0), trajectory with C1 and C3 held and C4 moved, as
// greedy's last camera sees it (2), and catch after frame 8 (1). A camera is moved by the
// least step there is, so the trajectory objective's kept contributions do not apply.
void BM_ObjectiveThreeCameras(benchmark::State& state) {
  LoadedStudy loaded = LoadStudy(std::string(THROWCAM_SOURCE_DIR) + "/studies/paper/scene.yaml");
  loaded.study.planner.objective =
      state.range(0) == 1 ? PlanObjective::kCatch : PlanObjective::kTrajectory;
  const std::unique_ptr<Objective> objective = MakeObjective(loaded.study);
  const std::vector<Camera> cameras = CamerasOf(
      SelectCameras(loaded.study, {"C1", "C3", "C4"}, [](size_t) { return SourceLocation{}; }));
  const std::array<std::vector<Camera>, 2> sets =
      Alternating(cameras, state.range(0) == 2 ? 2 : 0);
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(objective->Evaluate(sets[i++ % 2]));
  state.SetLabel(state.range(0) == 0   ? "trajectory, every camera moved"
                 : state.range(0) == 2 ? "trajectory, one camera of three moved"
                                       : "catch");
}
BENCHMARK(BM_ObjectiveThreeCameras)->Arg(0)->Arg(2)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_RenderDetectRefine(benchmark::State& state) {
  const Frame f;
  const Renderer renderer(f.camera, f.view, RenderOptions{}, 2.0, 1);
  const BallDetector detector(f.background, DetectorOptions{}, f.camera.intrinsics);
  Rng rng(1, 1);
  for (auto _ : state) {
    benchmark::DoNotOptimize(detector.Detect(renderer.Render({kBall}, 0.0322, kYellow, rng)));
  }
}
BENCHMARK(BM_RenderDetectRefine)->Unit(benchmark::kMicrosecond);

void BM_AnalyticModelPerFrame(benchmark::State& state) {
  std::vector<Camera> cameras;
  for (const Vec3& p :
       {Vec3(-0.2, -0.5, 0.1), Vec3(-0.4, -0.6, 0.2), Vec3(0.2, 2.9, 0.2), Vec3(0.1, 3.0, 0.4)}) {
    Camera c;
    c.intrinsics = Intrinsics::Ideal(SensorOptions{});
    c.pose = CameraPose::LookAt(p, Vec3::Zero());
    cameras.push_back(c);
  }
  cameras.resize(static_cast<size_t>(state.range(0)));
  const NoiseModel noise;
  for (auto _ : state) {
    const auto s = PredictCovariance(cameras, Vec3(0, 1.0, 0.09), 0.0322, noise);
    benchmark::DoNotOptimize(s ? ExpectedErrorNorm(*s) : 0.0);
  }
}
BENCHMARK(BM_AnalyticModelPerFrame)->Arg(1)->Arg(4);

void BM_ObjectiveOneCamera(benchmark::State& state) {
  CvodeIntegrator integrator;
  std::vector<Trajectory> throws;
  for (int i = 0; i < 10; ++i)
    throws.push_back(integrator.Fly(Throw{}, Environment{}, CaptureOptions{}));
  const TrajectoryObjective objective(throws, 0.0322, NoiseModel{}, 1000.0);
  Camera c;
  c.intrinsics = Intrinsics::Ideal(SensorOptions{});
  c.pose = CameraPose::LookAt(Vec3(-0.2, -0.5, 0.1), Vec3::Zero());
  const std::array<std::vector<Camera>, 2> sets = Alternating({c});
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(objective.Evaluate(sets[i++ % 2]));
}
BENCHMARK(BM_ObjectiveOneCamera)->Unit(benchmark::kMicrosecond);

const Study& PlantStudy() {
  static const Study study =
      LoadStudy(std::string(THROWCAM_SOURCE_DIR) + "/studies/plant/cell.yaml").study;
  return study;
}

Camera PlantCamera() {
  Camera c;
  c.intrinsics = Intrinsics::Ideal(PlantStudy().sensor);
  c.pose = CameraPose::LookAt(Vec3(1.2, 1.8, 0.9), Vec3(0.0, 1.8, 0.1));
  return c;
}

// The background of one camera: every pixel's ray cast into the plant study's world and lit.
void BM_PlantView(benchmark::State& state) {
  const Study& study = PlantStudy();
  const Camera c = PlantCamera();
  for (auto _ : state) {
    benchmark::DoNotOptimize(RenderPlantView(c, study.world, study.imaging.render.light_direction,
                                             study.imaging.render.ambient));
  }
  state.SetLabel(std::to_string(c.intrinsics.width_px) + "x" +
                 std::to_string(c.intrinsics.height_px));
}
BENCHMARK(BM_PlantView)->Unit(benchmark::kMillisecond);

// The planner's objective of one camera in the plant study (its objective throws, occlusion
// and contrast by ray casting), moved between evaluations as a search moves it: over the
// objective's throws alone (0), and with the throws at the edges of the launch's spread (1),
// as plan evaluates it.
// The plant study's objective under its rig's budget (0), planned for the launch spread too (1),
// and with the ideal rig of pixel noise alone (2).
void BM_ObjectivePlant(benchmark::State& state) {
  Study study = PlantStudy();
  study.planner.plan_for_spread = state.range(0) == 1;
  if (state.range(0) == 2) study.rig = RigOptions::Ideal();
  const TrajectoryObjective objective = MakeTrajectoryObjective(study);
  const std::array<std::vector<Camera>, 2> sets = Alternating({PlantCamera()});
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(objective.Evaluate(sets[i++ % 2]));
  state.SetLabel(std::to_string(objective.throws().size()) + " throws + " +
                 std::to_string(objective.spread().size()) + " at the spread's edges");
}
BENCHMARK(BM_ObjectivePlant)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

// The planner's search for three freely aimed cameras on the paper scene (the default budgets,
// validation excluded): joint (0) and greedy (1).
void BM_PlanThreeFreeCameras(benchmark::State& state) {
  const LoadedStudy loaded =
      LoadStudy(std::string(THROWCAM_SOURCE_DIR) + "/studies/paper/scene.yaml");
  PlanOptions options;
  options.cameras = 3;
  options.aim = Aim::kFree;
  options.strategy = state.range(0) == 0 ? Strategy::kJoint : Strategy::kGreedy;
  options.validate_throws = 0;
  double error_mm = 0;
  int evaluations = 0;
  for (auto _ : state) {
    const PlanResult plan = PlanCameras(loaded.study, options);
    error_mm = plan.search.total_error_mm;
    evaluations = plan.search.evaluations;
  }
  state.SetLabel(std::string(state.range(0) == 0 ? "joint" : "greedy") + ", " +
                 std::to_string(evaluations) + " evaluations, " + std::to_string(error_mm) + " mm");
}
BENCHMARK(BM_PlanThreeFreeCameras)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ObserveImagePipeline50x4(benchmark::State& state) {
  const LoadedStudy loaded =
      LoadStudy(std::string(THROWCAM_SOURCE_DIR) + "/studies/paper/scene.yaml");
  ObserveOptions options;
  options.threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    benchmark::DoNotOptimize(ObserveThrows(loaded.study, StudyCameras(loaded.study), options, {}));
  }
}
BENCHMARK(BM_ObserveImagePipeline50x4)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);


// calibrate-rig's adjustment on 5 throws x 3 cameras (studies/calibration/self-calibration.yaml,
// C1, C2, C3, intrinsics too): the analytic sensor's measurements of a drawn true rig, then
// the flights, the bundle adjustment twice (the noise measured between), the covariance and
// the throws' curve; the measurements made once, outside the timing.
void BM_CalibrateRig(benchmark::State& state) {
  const LoadedStudy loaded =
      LoadStudy(std::string(THROWCAM_SOURCE_DIR) + "/studies/calibration/self-calibration.yaml");
  const Study& study = loaded.study;
  const std::vector<ObservedCamera> cameras =
      SelectCameras(study, {"C1", "C2", "C3"}, [](size_t) { return SourceLocation{}; });
  ObserveOptions oo;
  oo.sensor = SensorKind::kAnalytic;
  oo.throws = 5;
  oo.rigs = 1;
  const std::vector<CalibrationThrow> throws =
      CalibrationThrowsOf(ObserveAll(study, cameras, oo), cameras.size());
  CalibrateRigOptions options;
  options.intrinsics = true;
  int iterations = 0;
  for (auto _ : state) {
    const RigCalibration cal = CalibrateRig(study, cameras, throws, options);
    iterations = cal.iterations;
    benchmark::DoNotOptimize(cal.radius_m);
  }
  state.SetLabel(std::to_string(iterations) + " Ceres iterations in the last solve");
}
BENCHMARK(BM_CalibrateRig)->Unit(benchmark::kMillisecond);

// A part's frame and its pose 1.5 m from three cameras over a plain background: drawing it
// exactly in one camera (first arg 0), the images' Fisher information in three (1), and a tracked
// frame's fit in three (2); of the 20 x 60 mm cylinder (second arg 0) or the L-shaped bracket of
// studies/parts/bracket.yaml, a mesh of 20 triangles that hide each other (1).
static void BM_PartPose(benchmark::State& state) {
  PartGeometry part = PartGeometry::Cylinder(0.01, 0.06);
  PartLook look;
  look.face_rgb = {{190, 192, 198}, {150, 152, 158}, {150, 152, 158}};
  if (state.range(1) == 1) {
    const StudyPart bracket = PartOfStudy(
        LoadStudy(std::string(THROWCAM_SOURCE_DIR) + "/studies/parts/bracket.yaml").study);
    part = bracket.geometry;
    look = bracket.look;
  }
  const Vec3 centre(0.0, 1.6, 0.3);
  const Vec3 places[3] = {Vec3(-1.3, 1.2, 0.5), Vec3(0.3, 0.1, 0.6), Vec3(0.8, 2.2, 1.5)};
  std::vector<Camera> cameras(3);
  const cv::Mat background(480, 752, CV_8UC3, cv::Scalar(120, 120, 125));
  std::vector<cv::Mat> frames;
  PartPose pose{centre, Quat(Eigen::AngleAxisd(0.8, Vec3(1, 2, 0.5).normalized()))};
  Rng rng(3, 0);
  for (int c = 0; c < 3; ++c) {
    cameras[static_cast<size_t>(c)].intrinsics = Intrinsics::Ideal(SensorOptions{});
    cameras[static_cast<size_t>(c)].pose = CameraPose::LookAt(places[c], centre);
    Renderer r(cameras[static_cast<size_t>(c)], ImageView(background), RenderOptions{}, 2.0, 5);
    frames.push_back(r.RenderPart(part, look, {pose}, rng));
  }
  std::vector<PartView> views;
  for (int c = 0; c < 3; ++c) {
    views.push_back({&cameras[static_cast<size_t>(c)], &background, &frames[static_cast<size_t>(c)], 2.0, {}});
  }
  PartPose start = pose;
  start.position_m += Vec3(0.002, -0.001, 0.001);
  for (auto _ : state) {
    if (state.range(0) == 0) {
      benchmark::DoNotOptimize(RasterPart(cameras[0], part, look, pose, background));
    } else if (state.range(0) == 1) {
      benchmark::DoNotOptimize(PartPoseInformation(views, part, look, pose));
    } else {
      benchmark::DoNotOptimize(FitPartPose(views, part, look, start));
    }
  }
}
BENCHMARK(BM_PartPose)
    ->ArgsProduct({{0, 1, 2}, {0, 1}})
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace throwcam

BENCHMARK_MAIN();
