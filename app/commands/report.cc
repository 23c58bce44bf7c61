// throwcam report: regenerates results/ from the committed paper studies (studies/paper/):
// each section runs the workflows, writes their runs into results/<section>/ with the same
// writers the commands use, and formats its tables (Markdown with the paper's published values
// beside ours, and CSV) and figures (gnuplot, from data files written beside them) from the
// workflows' structs. results/README.md indexes every section present.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

#include "app/commands.h"
#include "app/prediction_commands.h"
#include "app/spawn.h"
#include "studies/plan_file.h"
#include "workflows/planning.h"
#include "studies/text_file.h"
#include "workflows/calibrate_rig.h"
#include "workflows/cross_validate.h"
#include "workflows/evaluate.h"
#include "studies/recorded_flights.h"
#include "workflows/identify.h"
#include "workflows/train.h"

namespace throwcam {
namespace fs = std::filesystem;
namespace {

using Clock = std::chrono::steady_clock;

// The paper's published figures (Qadeer et al.; docs/architecture.md cites the paper).
struct PaperCamera {
  const char* name;
  std::array<long, 3> position_mm;
};
constexpr PaperCamera kTable3[] = {{"C1", {-200, -500, 100}},
                                   {"C2", {-400, -600, 200}},
                                   {"C3", {200, 2900, 200}},
                                   {"C4", {100, 3000, 400}}};
const std::vector<std::pair<std::string, double>> kTable4 = {
    {"C1,C3", 65},    {"C1,C4", 79},    {"C2,C3", 72},    {"C1,C2,C3", 43},
    {"C1,C2,C4", 47}, {"C1,C3,C4", 31}, {"C2,C3,C4", 38}, {"C1,C2,C3,C4", 34}};

const std::vector<std::string> kSections = {"table3", "table4",  "plan",        "view",
                                            "drag",   "flights", "calibration", "network",
                                            "parts",  "prediction"};
const std::set<std::string> kFastSections = {"table3", "table4",  "plan",       "view",
                                             "drag",   "flights", "calibration"};

struct Context {
  fs::path studies;  // studies/paper
  fs::path results;  // where the report writes
  int threads = 2;
  bool quiet = false;
  const LoadedStudy& Load(const std::string& file) {
    auto it = loaded.find(file);
    if (it == loaded.end()) it = loaded.emplace(file, LoadStudy((studies / file).string())).first;
    return it->second;
  }
  std::map<std::string, LoadedStudy> loaded;
};

std::string Fixed(double v, int decimals) { return Format("%.*f", decimals, v); }

std::string MmText(const std::array<long, 3>& p) {
  return "(" + std::to_string(p[0]) + ", " + std::to_string(p[1]) + ", " + std::to_string(p[2]) +
         ")";
}

std::string Point(const Vec3& p) {
  return Fixed(p.x(), 4) + " " + Fixed(p.y(), 4) + " " + Fixed(p.z(), 4);
}

std::string SetName(const std::string& cameras) {
  std::string s;
  for (const std::string& c : SplitList(cameras)) s += (s.empty() ? "" : " + ") + c;
  return s;
}

std::string Joined(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : " + ") + n;
  return s;
}

// A Markdown table and the same rows as CSV.
class Table {
 public:
  Table(std::vector<std::string> header, std::vector<std::string> csv_header)
      : header_(std::move(header)), csv_(Join(csv_header, ",")) {}
  void Row(const std::vector<std::string>& markdown, const std::vector<std::string>& csv) {
    rows_.push_back(markdown);
    csv_ += Join(csv, ",");  // Join ends a CSV line
  }
  std::string Markdown() const {
    std::string s = "| " + Join(header_, " | ") + " |\n|";
    for (size_t i = 0; i < header_.size(); ++i) s += i == 0 ? "---|" : "---:|";
    s += "\n";
    for (const auto& r : rows_) s += "| " + Join(r, " | ") + " |\n";
    return s;
  }
  const std::string& Csv() const { return csv_; }

 private:
  static std::string Join(const std::vector<std::string>& v, const std::string& sep) {
    std::string s;
    for (size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + v[i];
    return s + (sep == "," ? "\n" : "");
  }
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
  std::string csv_;
};

// Runs gnuplot on `script` inside the section's folder (data paths are relative to it).
void Plot(OutputDir& out, const std::string& name, const std::string& script) {
  const std::string preamble =
      "set terminal pngcairo size 960,600 enhanced font 'DejaVu Sans,12'\n"
      "set output '" + name + ".png'\nset encoding utf8\nset key box opaque\nset grid\n";
  out.WriteText(name + ".gp", preamble + script);
  out.Path(name + ".png");
  const ProgramRun gnuplot = RunProgram({"gnuplot", name + ".gp"}, out.temp_path(), false);
  if (!gnuplot.started) {
    throw Error("cannot run gnuplot for " + (out.temp_path() / (name + ".gp")).string() +
                " (is gnuplot installed? scripts/setup.sh installs gnuplot-nox)");
  }
  if (gnuplot.exit_code != 0) {
    throw Error("gnuplot failed on " + (out.temp_path() / (name + ".gp")).string());
  }
}

void Say(const Context& c, const std::string& s) {
  if (!c.quiet) std::cerr << "report: " << s << "\n";
}

// A run's folder inside the section, written by `write` and committed.
template <class Write>
void RunFolder(OutputDir& section, const std::string& name, Write&& write) {
  OutputDir run(section.Path(name));
  write(run);
  run.Commit();
}

// The best total so far of a grid, in the order it evaluated its points.
std::string GridConvergence(const GridRun& grid) {
  std::string s;
  double best = INFINITY;
  for (size_t r = 0; r < grid.result.records.size(); ++r) {
    const GridRecord& g = grid.result.records[r];
    if (g.feasibility == Feasibility::kOk) best = std::min(best, g.value.total_mm);
    if (std::isfinite(best)) s += std::to_string(r + 1) + " " + Fixed(best, 4) + "\n";
  }
  return s;
}

GridRun Grid(const Context& c, const Study& study, int spacing_mm, OutputDir& out,
             const std::string& folder) {
  const auto start = Clock::now();
  GridRunOptions options;
  options.spacing_mm = spacing_mm;
  options.threads = c.threads;
  const GridRun grid = RunGrid(study, options);
  RunFolder(out, folder, [&](OutputDir& run) { WriteGrid(run, study, grid, SecondsSince(start)); });
  return grid;
}

// ---------------------------------------------------------------------------------------------
// Table 3: the paper's coarse-to-fine single-camera search, a dense grid, and NLopt.

// The sub-trajectory error the dense grid gives one of the paper's positions (they lie on it),
// or why it has none.
std::string PaperPositionError(const GridRun& dense, const std::array<long, 3>& p, size_t s) {
  for (const GridRecord& r : dense.result.records) {
    if (Millimetres(r.position_m) != p) continue;
    if (r.feasibility != Feasibility::kOk) {
      std::string why = ToString(r.feasibility);
      std::replace(why.begin(), why.end(), '_', ' ');
      return why;
    }
    return r.value.sub_lost_frames[s] > 0 ? "frames lost" : Fixed(r.value.sub_mm[s], 2);
  }
  return "outside the search box";
}

void HeatMaps(OutputDir& out, const Study& study, const GridRun& dense) {
  // The objective over a horizontal slice, per sub-trajectory (the paper's Figs. 13-17 in
  // spirit). A frame the camera cannot see whole costs the lost-frame penalty.
  const long z = 100;
  std::string data = "# x_mm y_mm sub1_error_mm sub2_error_mm sub3_error_mm sub4_error_mm\n";
  for (const GridRecord& r : dense.result.records) {
    const std::array<long, 3> p = Millimetres(r.position_m);
    if (p[2] != z || r.feasibility != Feasibility::kOk) continue;
    data += std::to_string(p[0]) + " " + std::to_string(p[1]);
    for (double e : r.value.sub_mm) data += " " + Fixed(e, 3);
    data += "\n";
  }
  out.WriteText("heatmap-z100.dat", data);
  const auto ranges = SubTrajectoryRanges(study.capture.frames);
  for (int sub : {1, 4}) {
    const auto& range = ranges[static_cast<size_t>(sub - 1)];
    const std::string name = "heatmap-sub" + std::to_string(sub) + "-z100";
    Plot(out, name,
         "set title 'One camera at z = 100 mm aimed at the launch point: error of "
         "sub-trajectory " + std::to_string(sub) + " (frames " + std::to_string(range.first + 1) +
             "-" + std::to_string(range.second) +
             ")'\nset xlabel 'camera x (mm)'\nset ylabel 'camera y (mm)'\n"
             "set cblabel 'sum of the frames'' errors (mm, log scale; 1000 per lost frame)'\n"
             "set logscale cb\nset cbrange [0.1:10000]\nset size ratio -1\n"
             "set palette defined (0 '#0b3d91', 1 '#2a9d8f', 2 '#e9c46a', 3 '#e76f51', 4 "
             "'#9b2226')\nset xrange [-1600:1600]\nset yrange [-600:3600]\nset key off\n"
             "set label 1 'launch' at 0,0 point pt 7 ps 1.5 lc rgb 'black' offset 1,0.5 front\n"
             "set label 2 'catch plane' at 600,2900 offset 0,0.8 front\n"
             "set arrow 1 from -1500,2900 to 1500,2900 nohead dt 2 lw 2 lc rgb 'black' front\n"
             "plot 'heatmap-z100.dat' using 1:2:" + std::to_string(sub + 2) +
             " with points pt 5 ps 1.3 lc palette\n");
  }
}

void ConvergencePlot(OutputDir& out, const GridRun& paper, const GridRun& dense,
                     const PlanResult& plan) {
  out.WriteText("convergence-grid-paper.dat", GridConvergence(paper));
  out.WriteText("convergence-grid-100mm.dat", GridConvergence(dense));
  std::string nlopt;
  for (const auto& [e, v] : plan.search.convergence) nlopt += std::to_string(e) + " " + Fixed(v, 4) + "\n";
  out.WriteText("convergence-nlopt.dat", nlopt);
  Plot(out, "convergence",
       "set title 'Searching one camera position: best total error against evaluations'\n"
       "set xlabel 'objective evaluations'\nset ylabel 'best total error so far (mm)'\n"
       "set logscale xy\nset key top right\n"
       "plot 'convergence-grid-100mm.dat' using 1:2 with steps lw 2 title 'dense 100 mm grid', "
       "'convergence-grid-paper.dat' using 1:2 with steps lw 2 title \"paper's grid (500, 250, "
       "100 mm)\", 'convergence-nlopt.dat' using 1:2 with steps lw 2 title 'NLopt ISRES + "
       "SBPLX (throwcam plan)'\n");
}

std::string Table3(Context& c, OutputDir& out) {
  Say(c, "table3: grids and the single-camera plan on scene.yaml");
  const Study& study = c.Load("scene.yaml").study;
  const GridRun paper = Grid(c, study, 0, out, "grid-paper");
  const GridRun dense = Grid(c, study, 100, out, "grid-100mm");
  PlanOptions options;
  options.cameras = 1;
  options.aim = Aim::kLaunch;
  options.threads = c.threads;
  const PlanResult plan = PlanCameras(study, options);
  RunFolder(out, "plan-1-camera", [&](OutputDir& run) { WritePlan(run, study, plan); });
  out.WriteText("study.resolved.yaml", ResolvedStudyYaml(study));

  Table t({"Sub-trajectory (frames)", "Paper's camera", "Paper's position (mm)",
           "its error, our model (mm)", "Ours: paper's grid (mm)", "its error (mm)",
           "Ours: dense 100 mm grid (mm)", "its error (mm)"},
          {"sub_trajectory", "frames", "paper_camera", "paper_x_mm", "paper_y_mm", "paper_z_mm",
           "paper_sub_error_mm", "grid_x_mm", "grid_y_mm", "grid_z_mm", "grid_sub_error_mm",
           "dense_x_mm", "dense_y_mm", "dense_z_mm", "dense_sub_error_mm"});
  const auto ranges = SubTrajectoryRanges(study.capture.frames);
  for (size_t s = 0; s < 4; ++s) {
    const PaperCamera& p = kTable3[s];
    const GridRecord& gr = paper.result.records[static_cast<size_t>(paper.result.best[s])];
    const GridRecord& dr = dense.result.records[static_cast<size_t>(dense.result.best[s])];
    const auto g = Millimetres(gr.position_m), d = Millimetres(dr.position_m);
    const std::string frames =
        std::to_string(ranges[s].first + 1) + "-" + std::to_string(ranges[s].second);
    const std::string ge = Fixed(gr.value.sub_mm[s], 2), de = Fixed(dr.value.sub_mm[s], 2);
    const std::string pe = PaperPositionError(dense, p.position_mm, s);
    t.Row({std::to_string(s + 1) + " (" + frames + ")", p.name, MmText(p.position_mm), pe,
           MmText(g), ge, MmText(d), de},
          {std::to_string(s + 1), frames, p.name, std::to_string(p.position_mm[0]),
           std::to_string(p.position_mm[1]), std::to_string(p.position_mm[2]), pe,
           std::to_string(g[0]), std::to_string(g[1]), std::to_string(g[2]), ge,
           std::to_string(d[0]), std::to_string(d[1]), std::to_string(d[2]), de});
  }
  out.WriteText("table3.csv", t.Csv());
  HeatMaps(out, study, dense);
  ConvergencePlot(out, paper, dense, plan);

  auto best_total = [](const GridRun& g) {
    return g.result.records[static_cast<size_t>(g.best_total)].value.total_mm;
  };
  std::string md = "## Table 3: the best single-camera positions\n\n";
  md += "One camera aimed at the launch point, scored by the analytic error model over " +
        std::to_string(paper.objective_throws) +
        " throws of `studies/paper/scene.yaml`; the best position for each sub-trajectory "
        "(Algorithm 2).\n\n";
  md += t.Markdown();
  md += "\nBest total error over the whole flight: paper's grid " + Fixed(best_total(paper), 2) +
        " mm in " + std::to_string(paper.result.evaluations) + " evaluations; dense 100 mm grid " +
        Fixed(best_total(dense), 2) + " mm in " + std::to_string(dense.result.evaluations) +
        "; NLopt (ISRES + SBPLX) " + Fixed(plan.search.total_error_mm, 2) + " mm in " +
        std::to_string(plan.search.evaluations) + ".\n\n";
  md += "![heat map, sub-trajectory 1](heatmap-sub1-z100.png)\n\n"
        "![heat map, sub-trajectory 4](heatmap-sub4-z100.png)\n\n"
        "![convergence](convergence.png)\n";
  return md;
}

// ---------------------------------------------------------------------------------------------
// Table 4: the paper's camera sets through the image pipeline, the analytic model, and the
// paper's own detector and reconstruction.
// `ideal`: with the exact rig (rig: ideal) in place of the study's.
ObserveSummary Observe(Context& c, const std::string& file, const std::string& cameras,
                       SensorKind sensor, OutputDir& out, const std::string& folder,
                       bool ideal = false) {
  Study study = c.Load(file).study;
  if (ideal) study.rig = RigOptions::Ideal();
  ObserveOptions options;
  options.sensor = sensor;
  options.threads = c.threads;
  ObserveSummary s;
  // The per-throw tables are large and regenerated by `throwcam observe`: the summaries stay.
  RunFolder(out, folder, [&](OutputDir& run) {
    s = WriteObserve(run, study, SplitList(cameras), options, /*rows=*/false);
  });
  return s;
}

void ErrorPerFramePlot(OutputDir& out, const std::vector<ObserveSummary>& image) {
  std::string data = "# frame";
  for (const auto& [cameras, paper] : kTable4) {
    std::string id = cameras;
    std::replace(id.begin(), id.end(), ',', '-');
    data += " " + id;
  }
  data += "\n";
  for (size_t k = 0; k < image.front().mean_error_mm_per_frame.size(); ++k) {
    data += std::to_string(k + 1);
    for (const ObserveSummary& s : image) {
      const std::optional<double>& e = s.mean_error_mm_per_frame[k];
      data += " " + (e ? Fixed(*e, 4) : std::string("NaN"));
    }
    data += "\n";
  }
  out.WriteText("error-per-frame.dat", data);
  std::string plot =
      "set title 'Reconstruction error per frame, image pipeline, 50 throws'\n"
      "set xlabel 'frame (60 fps; 1 = launch)'\nset ylabel 'mean error (mm, log scale)'\n"
      "set logscale y\nset xrange [0.5:17.5]\nset xtics 1\nset key outside right top\n"
      "set datafile missing 'NaN'\nplot ";
  for (size_t i = 0; i < kTable4.size(); ++i) {
    plot += std::string(i ? ", " : "") + "'error-per-frame.dat' using 1:" + std::to_string(i + 2) +
            " with linespoints lw 2 title '" + SetName(kTable4[i].first) + "'";
  }
  Plot(out, "error-per-frame", plot + "\n");
}

std::string Table4(Context& c, OutputDir& out) {
  Say(c, "table4: 8 camera sets x (image and analytic, the paper's rig and the ideal rig; the "
         "paper's method), 50 throws each");
  Table t({"Cameras", "Paper (mm)", "Ours, paper's rig: image pipeline (mm)", "lost frames",
           "model (mm)", "Ours, ideal rig: image pipeline (mm)", "model (mm)",
           "Ours: paper's detector + on-axis (mm)"},
          {"cameras", "paper_total_error_mm", "image_total_error_mm", "image_lost_frames",
           "budget_total_error_mm", "ideal_image_total_error_mm", "analytic_total_error_mm",
           "paper_method_total_error_mm", "paper_method_lost_frames"});
  OutputDir observe(out.Path("observe"));  // the runs' folder, committed into the section's
  std::vector<ObserveSummary> image_runs;
  for (const auto& [cameras, paper] : kTable4) {
    std::string id = cameras;
    std::replace(id.begin(), id.end(), ',', '-');
    const ObserveSummary im =
        Observe(c, "scene.yaml", cameras, SensorKind::kImage, observe, id + "-image");
    const ObserveSummary ideal =
        Observe(c, "scene.yaml", cameras, SensorKind::kImage, observe, id + "-ideal-rig", true);
    const ObserveSummary pm = Observe(c, "paper-method.yaml", cameras, SensorKind::kImage,
                                      observe, id + "-paper-method");
    const ObserveSummary an = Observe(c, "scene.yaml", cameras, SensorKind::kAnalytic, observe,
                                      id + "-analytic", true);
    const int lost = im.mean.lost_frames, pm_lost = pm.mean.lost_frames;
    const double budget = im.predicted_total_error_mm.value_or(*an.predicted_total_error_mm);
    t.Row({SetName(cameras), Fixed(paper, 0), Fixed(im.mean.total_mm, 1), std::to_string(lost),
           Fixed(budget, 1), Fixed(ideal.mean.total_mm, 1) +
               (ideal.mean.lost_frames ? " (" + std::to_string(ideal.mean.lost_frames) + " lost)"
                                       : ""),
           Fixed(*an.predicted_total_error_mm, 1),
           Fixed(pm.mean.total_mm, 1) +
               (pm_lost ? " (" + std::to_string(pm_lost) + " lost)" : "")},
          {SetName(cameras), Fixed(paper, 0), Fixed(im.mean.total_mm, 3), std::to_string(lost),
           Fixed(budget, 3), Fixed(ideal.mean.total_mm, 3), Fixed(*an.predicted_total_error_mm, 3),
           Fixed(pm.mean.total_mm, 3), std::to_string(pm_lost)});
    image_runs.push_back(im);
  }
  observe.Commit();
  out.WriteText("study.resolved.yaml", ResolvedStudyYaml(c.Load("scene.yaml").study));
  out.WriteText("table4.csv", t.Csv());
  ErrorPerFramePlot(out, image_runs);
  std::string md = "## Table 4: camera sets\n\n";
  md += "Mean total trajectory error (Eq. 3.2, the sum over the 17 frames) of 50 throws of "
        "`studies/paper/scene.yaml` with the paper's camera positions (Table 3). The paper's "
        "rig is the study's `rig:` section: the IDS UI-1220RE-M-GL's global shutter and "
        "hardware trigger, a good board calibration (1 mm, 0.05 deg, 0.3 % focal, 1 px) and "
        "the ITF's ball (radius +/-0.46 mm); each run's throws are split among 20 true rigs "
        "drawn within it, rendered with the true rig and reconstructed with the believed one. "
        "Its model column is the analytic model under that error budget. The ideal rig "
        "(`rig: ideal`) is the exact rig of pixel noise alone, as before the budget. Lost "
        "frames (none of the set's cameras could reconstruct the ball) are not in the sum and "
        "are counted over all 50 throws. The last column is `studies/paper/paper-method.yaml`: "
        "the paper's Hough detector and on-axis size formula, on the paper's rig.\n\n";
  md += t.Markdown() + "\n![error per frame](error-per-frame.png)\n";
  return md;
}

// ---------------------------------------------------------------------------------------------
// The planner's own answer for the paper's scene, and the scene as a picture.
struct SceneCamera {
  Camera camera;
  bool planned = false;
};

void SceneFigures(OutputDir& out, const Study& study);

// The scene from above and from the side: the nominal flight, the paper's cameras and the
// planned ones with their frusta to 1 m, the keep-outs.
void ScenePlots(OutputDir& out, const Study& study, const std::vector<SceneCamera>& cams) {
  const Trajectory flight = NominalFlight(study, 10);
  std::string path = "# x_m y_m z_m\n";
  for (const Vec3& p : flight.position_m) path += Point(p) + "\n";
  if (flight.catch_event) path += Point(flight.catch_event->position_m) + "\n";
  out.WriteText("scene-flight.dat", path);
  std::string paper_cams = "# x_m y_m z_m name\n", plan_cams = paper_cams,
              paper_frusta = "# frustum edges to 1 m\n", plan_frusta = paper_frusta;
  for (const SceneCamera& sc : cams) {
    const Vec3 o = sc.camera.pose.Center();
    (sc.planned ? plan_cams : paper_cams) += Point(o) + " " + sc.camera.name + "\n";
    std::string& fr = sc.planned ? plan_frusta : paper_frusta;
    const Intrinsics& in = sc.camera.intrinsics;
    const double w = in.width_px - 0.5, h = in.height_px - 0.5;  // pixel centres are integers
    const std::array<Vec2, 4> corners = {Vec2(-0.5, -0.5), Vec2(w, -0.5), Vec2(w, h), Vec2(-0.5, h)};
    std::array<Vec3, 4> far{};
    for (size_t i = 0; i < 4; ++i) {
      const Vec3 ray((corners[i].x() - in.cx_px) / in.fx_px, (corners[i].y() - in.cy_px) / in.fy_px,
                     1.0);
      far[i] = sc.camera.pose.WorldFromCam(ray);  // 1 m in front of the camera
    }
    for (size_t i = 0; i < 4; ++i) fr += Point(o) + "\n" + Point(far[i]) + "\n\n";
    for (size_t i = 0; i <= 4; ++i) fr += Point(far[i % 4]) + "\n";
    fr += "\n";
  }
  out.WriteText("scene-paper-cameras.dat", paper_cams);
  out.WriteText("scene-planned-cameras.dat", plan_cams);
  out.WriteText("scene-paper-frusta.dat", paper_frusta);
  out.WriteText("scene-planned-frusta.dat", plan_frusta);
  std::string boxes = "# keep-out box edges\n";
  for (const KeepOutBox& k : study.planner.keep_out) {
    const Vec3 a = k.min_m, b = k.max_m;
    for (const Vec3& p : {a, Vec3(b.x(), a.y(), a.z()), Vec3(b.x(), b.y(), a.z()),
                          Vec3(a.x(), b.y(), a.z()), a}) {
      boxes += Point(p) + "\n";
    }
    boxes += "\n";
  }
  out.WriteText("scene-keep-out.dat", boxes);
  SceneFigures(out, study);
}

// The two figures over the data files ScenePlots wrote.
void SceneFigures(OutputDir& out, const Study& study) {
  const std::string catch_y = Fixed(study.capture.catch_plane_y_m, 2);
  const std::string layers =
      "'scene-paper-frusta.dat' using {A}:{B} with lines lc rgb '#7f7f7f' dt 2 title \"paper's "
      "cameras' view (1 m)\", 'scene-planned-frusta.dat' using {A}:{B} with lines lc rgb "
      "'#e76f51' title 'planned cameras'' view (1 m)', 'scene-flight.dat' using {A}:{B} with "
      "lines lw 3 lc rgb '#2a9d8f' title 'nominal flight', 'scene-paper-cameras.dat' using "
      "{A}:{B} with points pt 7 ps 1.6 lc rgb '#264653' title \"paper's cameras (Table 3)\", "
      "'scene-paper-cameras.dat' using {A}:{B}:4 with labels offset 1.2,0.8 notitle, "
      "'scene-planned-cameras.dat' using {A}:{B} with points pt 9 ps 1.8 lc rgb '#e76f51' "
      "title 'throwcam plan (3 free-aim cameras)', 'scene-planned-cameras.dat' using {A}:{B}:4 "
      "with labels offset 1.2,-0.8 notitle";
  auto with_axes = [&](const std::string& a, const std::string& b) {
    std::string text = layers;
    for (size_t at; (at = text.find("{A}")) != std::string::npos;) text.replace(at, 3, a);
    for (size_t at; (at = text.find("{B}")) != std::string::npos;) text.replace(at, 3, b);
    return text;
  };
  const std::string keep_out =
      study.planner.keep_out.empty() ? "" : ", 'scene-keep-out.dat' using 1:2 with lines lw 2 "
                                            "lc rgb '#9b2226' title 'keep-out'";
  Plot(out, "scene-top",
       "set title 'The paper''s scene from above'\nset xlabel 'x (m)'\nset ylabel 'y (m, "
       "throw direction)'\nset size ratio -1\nset xrange [-1.6:1.6]\nset yrange [-0.8:3.6]\n"
       "set key outside right top\nset arrow 1 from -1.5," + catch_y + " to 1.5," + catch_y +
       " nohead dt 3 lc rgb 'black'\nset label 1 'catch plane' at 0.5," + catch_y +
       " offset 0,0.7\nplot " + with_axes("1", "2") + keep_out + "\n");
  Plot(out, "scene-side",
       "set title 'The paper''s scene from the side'\nset xlabel 'y (m, throw direction)'\n"
       "set ylabel 'z (m)'\nset size ratio -1\nset xrange [-0.8:3.6]\nset yrange [-0.6:1.6]\n"
       "set key inside left top\nset arrow 1 from " + catch_y + ",-0.5 to " + catch_y +
       ",1.1 nohead dt 3 lc rgb 'black'\nplot " + with_axes("2", "3") + "\n");
}

std::string PlanSection(Context& c, OutputDir& out) {
  Say(c, "plan: three free-aim cameras (greedy), validated through the image pipeline");
  const Study& study = c.Load("scene.yaml").study;
  PlanOptions options;
  options.cameras = 3;
  options.aim = Aim::kFree;
  options.strategy = Strategy::kGreedy;
  options.global_evaluations = 1500;
  options.local_evaluations = 600;
  options.threads = c.threads;
  const PlanResult plan = PlanCameras(study, options);
  RunFolder(out, "plan-3-cameras", [&](OutputDir& run) { WritePlan(run, study, plan); });
  out.WriteText("study.resolved.yaml", ResolvedStudyYaml(study));
  // The same search for the ideal rig (pixel noise alone), and both plans scored by the
  // objective under the paper's rig's budget.
  Study ideal_study = study;
  ideal_study.rig = RigOptions::Ideal();
  const PlanResult ideal = PlanCameras(ideal_study, options);
  RunFolder(out, "plan-3-cameras-ideal-rig",
            [&](OutputDir& run) { WritePlan(run, ideal_study, ideal); });
  const TrajectoryObjective under_budget = MakeTrajectoryObjective(study);
  const auto budget_total = [&](const PlanResult& p) {
    std::vector<Camera> set;
    for (const CameraSpec& spec : p.cameras) set.push_back(MakeCamera(spec, study.sensor));
    return under_budget.Evaluate(set).total_mm;
  };
  Table rigs({"Plan for", "analytic, its own rig (mm)", "under the paper's rig's budget (mm)",
              "validated: measured / predicted (mm)", "lost frames"},
             {"plan_for", "own_total_error_mm", "budget_total_error_mm", "measured_error_mm",
              "predicted_error_mm", "lost_frames"});
  for (const auto& [name, p] : {std::pair<std::string, const PlanResult*>{"the paper's rig", &plan},
                               {"the ideal rig", &ideal}}) {
    const PlanValidation& pv = *p->validation;
    rigs.Row({name, Fixed(p->search.total_error_mm, 2), Fixed(budget_total(*p), 2),
              Fixed(pv.measured_error_mm, 2) + " / " + Fixed(pv.predicted_error_mm, 2),
              std::to_string(pv.measured_lost_frames)},
             {name, Fixed(p->search.total_error_mm, 3), Fixed(budget_total(*p), 3),
              Fixed(pv.measured_error_mm, 3), Fixed(pv.predicted_error_mm, 3),
              std::to_string(pv.measured_lost_frames)});
  }
  out.WriteText("plan-rigs.csv", rigs.Csv());

  std::vector<SceneCamera> cams;
  for (const Camera& cam : study.MakeCameras()) cams.push_back({cam, false});
  Table t({"Camera", "position (mm)", "yaw (deg)", "pitch (deg)"},
          {"camera", "x_mm", "y_mm", "z_mm", "yaw_deg", "pitch_deg"});
  for (const CameraSpec& spec : plan.cameras) {
    cams.push_back({MakeCamera(spec, study.sensor), true});
    const std::array<long, 3> mm = Millimetres(spec.position_m);
    t.Row({spec.name, MmText(mm), Fixed(*spec.yaw_deg, 1), Fixed(*spec.pitch_deg, 1)},
          {spec.name, std::to_string(mm[0]), std::to_string(mm[1]), std::to_string(mm[2]),
           Fixed(*spec.yaw_deg, 3), Fixed(*spec.pitch_deg, 3)});
  }
  out.WriteText("plan.csv", t.Csv());
  ScenePlots(out, study, cams);
  const PlanValidation& v = *plan.validation;
  std::string md = "## The planner's answer for the paper's scene\n\n";
  md += "`throwcam plan studies/paper/scene.yaml --cameras 3 --aim free --strategy greedy "
        "--global-evaluations 1500 --local-evaluations 600` (the quick-start command): " +
        std::to_string(plan.search.evaluations) + " evaluations, analytic total error " +
        Fixed(plan.search.total_error_mm, 2) + " mm. Checked through the image pipeline on " +
        std::to_string(v.throws) + " fresh throws: " + Fixed(v.measured_error_mm, 2) +
        " mm measured against " + Fixed(v.predicted_error_mm, 2) + " mm predicted, " +
        std::to_string(v.measured_lost_frames) +
        " lost frames. The paper's best set, C1 + C3 + C4, is in Table 4. Its error budget: " +
        BudgetText(plan.budget, false, 2) + ".\n\n";
  md += t.Markdown() + "\n";
  md += "The same search for the ideal rig (`rig: ideal`, pixel noise alone), and both plans "
        "under the paper's rig's budget (validation: 20 fresh throws through the image "
        "pipeline, each plan on its own rig, the paper's over 20 drawn true rigs):\n\n" +
        rigs.Markdown() + "\n![scene from above](scene-top.png)\n\n"
        "![scene from the side](scene-side.png)\n";
  return md;
}

// ---------------------------------------------------------------------------------------------
// Drag sensitivity: the paper's C_d = 0.35 against 0.5-0.55 measured for tennis balls.
// The 3-D pages (throwcam view): the paper's scene with the plan section's three cameras beside
// C1-C4, and the plant cell of studies/plant with its cameras.
std::string ViewSection(Context& c, OutputDir& out) {
  Say(c, "view: the 3-D pages of the paper's scene with its plan, and of the plant cell");
  const Study& paper = c.Load("scene.yaml").study;
  const fs::path plan = c.results / "plan" / "plan-3-cameras";
  if (!fs::is_regular_file(plan / "plan.yaml")) {
    throw InputError({"--only", 0, 0}, "the view section shows the plan section's plan, and " +
                                           (plan / "plan.yaml").string() +
                                           " is missing: run the plan section first");
  }
  SceneViewOptions options;
  options.plan = LoadPlanCameras(plan.string(), paper);
  RunFolder(out, "paper-scene", [&](OutputDir& run) {
    WriteView(run, paper, BuildSceneView(paper, options), nullptr, "plan/plan-3-cameras");
  });
  const Study& plant = c.Load("../plant/cell.yaml").study;
  RunFolder(out, "plant-cell", [&](OutputDir& run) {
    WriteView(run, plant, BuildSceneView(plant, SceneViewOptions{}), nullptr, "");
  });
  return "## The scene in 3-D\n\n"
         "`throwcam view` pages (open them in a browser; they load nothing from the network): "
         "[the paper's scene](paper-scene/view.html) with the plan above (P1-P3, orange) "
         "beside the paper's C1-C4 (blue), and [the plant cell](plant-cell/view.html) of "
         "`studies/plant/cell.yaml`. Click a camera for its pose, its predicted error per frame "
         "and its image; click a frame for who reconstructs it.\n\n"
         "![the paper's scene from above](../../docs/images/view-top.png)\n";
}

std::string Drag(Context& c, OutputDir& out) {
  Say(c, "drag: C_d 0.35, 0.50, 0.55");
  const std::vector<std::pair<std::string, std::string>> studies = {
      {"0.35", "scene.yaml"}, {"0.50", "drag-0.50.yaml"}, {"0.55", "drag-0.55.yaml"}};
  Table t({"C_d", "catch time (ms)", "catch point (x, y, z) (mm)", "drop vs 0.35 (mm)",
           "frames before the plane", "best single-camera positions, sub-trajectories 1-4 (mm)",
           "best total error (mm)"},
          {"drag_coefficient", "catch_time_ms", "catch_x_mm", "catch_y_mm", "catch_z_mm",
           "drop_vs_paper_mm", "frames", "best_sub1", "best_sub2", "best_sub3", "best_sub4",
           "best_total_error_mm"});
  double z_paper = 0.0;
  for (const auto& [cd, file] : studies) {
    const Study& study = c.Load(file).study;
    SimulateSummary sim;
    int frames0 = 0;  // of the first throw
    // trajectory.csv is large and regenerated by `throwcam simulate`: catch.csv stays.
    RunFolder(out, "simulate-" + cd, [&](OutputDir& run) {
      sim = WriteSimulate(run, study, {}, /*rows=*/false);
    });
    frames0 = CvodeIntegrator()
                  .Fly(DrawThrow(study.launch, study.object,
                                 static_cast<std::uint64_t>(study.seed), 0),
                       study.environment, study.capture)
                  .frames();
    const GridRun grid = Grid(c, study, 0, out, "grid-" + cd);
    if (cd == "0.35") out.WriteText("study.resolved.yaml", ResolvedStudyYaml(study));
    const double t_ms = 1000.0 * sim.catch_t_mean_s;
    const Vec3 p = 1000.0 * sim.catch_mean_m;
    if (cd == "0.35") z_paper = p.z();
    std::vector<std::string> subs_csv;
    std::string joined;
    for (size_t s = 0; s < 4; ++s) {
      const GridRecord& r = grid.result.records[static_cast<size_t>(grid.result.best[s])];
      const std::array<long, 3> q = Millimetres(r.position_m);
      joined += (s ? " " : "") + MmText(q);
      subs_csv.push_back(std::to_string(q[0]) + " " + std::to_string(q[1]) + " " +
                         std::to_string(q[2]));
    }
    const double total = grid.result.records[static_cast<size_t>(grid.best_total)].value.total_mm;
    const std::array<long, 3> pm = {std::lround(p.x()), std::lround(p.y()), std::lround(p.z())};
    t.Row({cd, Fixed(t_ms, 1), MmText(pm), Fixed(z_paper - p.z(), 1), std::to_string(frames0),
           joined, Fixed(total, 2)},
          {cd, Fixed(t_ms, 3), Fixed(p.x(), 2), Fixed(p.y(), 2), Fixed(p.z(), 2),
           Fixed(z_paper - p.z(), 2), std::to_string(frames0), subs_csv[0], subs_csv[1],
           subs_csv[2], subs_csv[3], Fixed(total, 3)});
  }
  out.WriteText("drag.csv", t.Csv());
  std::string md = "## Drag sensitivity\n\n";
  md += "The paper flies its ball with C_d = 0.35; free-flight measurements of tennis balls give "
        "0.5-0.55. Same launch (`studies/paper/scene.yaml`, 50 throws), three drag "
        "coefficients: where the ball crosses the catch plane, and the paper's grid search "
        "(Table 3) rerun.\n\n";
  return md + t.Markdown();
}

// The whole network of the plant cell's three lanes from the shipped catalogue
// (studies/plant/three-lanes.yaml): the cheapest for 1 mm per frame on every lane, the front,
// each lane's own cheapest network beside the shared one.
std::string Network(Context& c, OutputDir& out) {
  Say(c, "network: three lanes, the cheapest network for 1 mm per frame, the front, each lane alone");
  const std::string study_file = "studies/plant/three-lanes.yaml";
  const Study& study = c.Load("../plant/three-lanes.yaml").study;
  NetworkPlanOptions o;
  o.threads = c.threads;
  const auto start = Clock::now();
  const NetworkPlan plan = PlanNetwork(study, o);
  const double wall_s = SecondsSince(start);
  // The 3-D page of the placed networks beside it, without the cameras' images (megabytes of
  // rendered noise in the repository).
  RunFolder(out, "three-lanes", [&](OutputDir& run) {
    WriteNetwork(run, study, plan);
    WriteNetworkView(run, study, plan, false, nullptr);
  });
  // Each lane's own cheapest network (searched and validated as the shared one is).
  struct Alone {
    std::string lane;
    double price = NAN;
    std::string hardware;
    bool validated = false;
  };
  std::vector<Alone> alone;
  for (const Lane& lane : plan.lanes) {
    NetworkPlanOptions one = o;
    one.lanes = {lane.name};
    one.validate_points = 0;
    const NetworkPlan p = PlanNetwork(study, one);
    Alone a;
    a.lane = lane.name;
    if (p.chosen) {
      const PlacedNetwork& n = p.placed[*p.chosen];
      a.price = n.point.price;
      a.validated = n.validated;
      std::map<std::string, int> count;
      for (const std::string& k : n.option_keys) ++count[k];
      for (const auto& [k, m] : count) a.hardware += (a.hardware.empty() ? "" : ", ") + Format("%d× `%s`", m, k.c_str());
    }
    alone.push_back(a);
  }
  // The front as a figure: every network visited, the front, the validated points.
  std::string visited, front, placed;
  for (const NetworkPoint& p : plan.search.visited) {
    if (p.lost_frames < 0.01) visited += Fixed(p.price, 2) + " " + Fixed(p.error_mm, 4) + "\n";
  }
  for (size_t i : plan.search.front) {
    const NetworkPoint& p = plan.search.visited[i];
    if (p.lost_frames < 0.01) front += Fixed(p.price, 2) + " " + Fixed(p.error_mm, 4) + "\n";
  }
  for (const PlacedNetwork& n : plan.placed) {
    double measured = 0.0;
    for (const LaneCheck& l : n.lanes) {
      measured = std::max(measured, l.validation.measured_error_mm / std::max(1, l.frames));
    }
    placed += Fixed(n.point.price, 2) + " " + Fixed(n.point.error_mm, 4) + " " + Fixed(measured, 4) + "\n";
  }
  out.WriteText("front-visited.dat", visited);
  out.WriteText("front-front.dat", front);
  out.WriteText("front-placed.dat", placed);
  Plot(out, "front",
       "set xlabel 'network price (" + plan.catalogue.currency + ", list prices of " +
           plan.catalogue.price_date + ")'\nset ylabel 'worst lane: error per frame (mm)'\n"
           "set logscale y\nset title 'three lanes of the plant cell: networks visited and the front'\n"
           "plot 'front-visited.dat' using 1:2 with points pt 7 ps 0.4 lc rgb '#bbbbbb' title 'visited', "
           "'front-front.dat' using 1:2 with steps lw 2 lc rgb '#1f77b4' title 'front (analytic)', "
           "'front-placed.dat' using 1:2 with points pt 5 ps 1.2 lc rgb '#1f77b4' title 'placed', "
           "'front-placed.dat' using 1:3 with points pt 9 ps 1.4 lc rgb '#d62728' title "
           "'measured (image pipeline, worst lane)', 1.0 with lines dt 2 lc rgb '#444444' title 'target'\n");

  std::string md = "## A whole network: three lanes, one catalogue\n\n";
  md += Format("`throwcam network %s`: the plant cell with three lanes (two parallel, one crossing "
               "them 0.5 m higher), cameras bought from the shipped catalogue "
               "([data/hardware/catalogue.yaml](../../data/hardware/catalogue.yaml): %zu compatible "
               "body + lens options, %zu pairs refused), the cheapest network for 1 mm per frame on "
               "every lane (the worst lane's total trajectory error over its 24 frames, under the "
               "study's rig: a calibrated and self-refined one), validated lane by lane on %d fresh "
               "throws each, drawn on true rigs. %d pose searches, %d evaluations, %.0f s in all "
               "(validation included) on this machine.\n\n",
               study_file.c_str(), plan.search.options.size(), plan.refused.size(),
               o.validate_throws, plan.search.searches, plan.search.evaluations, wall_s);
  if (!plan.unmet.empty()) md += "**No network met the target:** " + plan.unmet + ".\n\n";
  Table t({"Network", "price", "error per frame, analytic (mm)", "measured / predicted per lane",
           "lost frames", "validated", "hardware"},
          {"role", "price", "error_mm", "ratios", "lost_frames", "validated", "hardware"});
  for (const PlacedNetwork& n : plan.placed) {
    std::string ratios, ratios_csv;
    long lost = 0;
    for (const LaneCheck& l : n.lanes) {
      ratios += (ratios.empty() ? "" : ", ") + l.lane + " " + Fixed(l.validation.Ratio(), 2);
      ratios_csv += (ratios_csv.empty() ? "" : ";") + Fixed(l.validation.Ratio(), 4);
      lost += l.validation.measured_lost_frames;
    }
    std::map<std::string, int> count;
    for (const std::string& k : n.option_keys) ++count[k];
    std::string hw;
    for (const auto& [k, m] : count) hw += (hw.empty() ? "" : ", ") + Format("%d× `%s`", m, k.c_str());
    t.Row({n.role, Fixed(n.point.price, 0), Fixed(n.point.error_mm, 3), ratios, std::to_string(lost),
           n.validated ? "yes" : "no", hw},
          {n.role, Fixed(n.point.price, 2), Fixed(n.point.error_mm, 5), ratios_csv, std::to_string(lost),
           n.validated ? "1" : "0", hw});
  }
  out.WriteText("network.csv", t.Csv());
  md += t.Markdown();
  md += "\n![the front](front.png)\n\n";
  if (plan.chosen) {
    const PlacedNetwork& n = plan.placed[*plan.chosen];
    md += "The cheapest network for the target, its bill of materials "
          "([bom.csv](three-lanes/bom.csv); mounting positions and the lanes each camera "
          "serves: [mounts.csv](three-lanes/mounts.csv)):\n\n";
    md += BomMarkdown(plan, n);
    double separate = 0.0;
    bool all = true;
    Table a({"Lane alone", "its cheapest network", "price", "validated"},
            {"lane", "hardware", "price", "validated"});
    for (const Alone& l : alone) {
      a.Row({l.lane, l.hardware.empty() ? "none meets the target" : l.hardware,
             std::isfinite(l.price) ? Fixed(l.price, 0) : "", l.validated ? "yes" : "no"},
            {l.lane, l.hardware, std::isfinite(l.price) ? Fixed(l.price, 2) : "", l.validated ? "1" : "0"});
      if (std::isfinite(l.price)) {
        separate += l.price;
      } else {
        all = false;
      }
    }
    out.WriteText("lanes-alone.csv", a.Csv());
    md += "\nEach lane's own cheapest network for the same target, searched alone:\n\n" + a.Markdown();
    if (all) {
      md += Format("\nThe three lanes' own networks cost %.0f %s together; the shared one %.0f %s "
                   "(%.0f %% of it).\n\n",
                   separate, plan.catalogue.currency.c_str(), n.point.price,
                   plan.catalogue.currency.c_str(), 100.0 * n.point.price / separate);
    }
  }
  return md;
}

// Parts that are not spheres (studies/parts): each shape's pose model against the image
// pipeline, its online estimator's catch over 300 throws, a plan for its catch pose beside the
// plan made as for a ball, and a figure of their tumbling flights.
std::string Parts(Context& c, OutputDir& out) {
  Say(c, "parts: a cylinder, a box and a mesh bracket tracked, estimated over 300 throws, "
         "planned for");
  Table pose({"Part", "poses", "position: measured / model", "orientation: measured / model",
              "NEES position (3)", "NEES orientation"},
             {"part", "poses", "position_ratio_median", "position_ratio_min", "position_ratio_max",
              "orientation_ratio_median", "orientation_ratio_min", "orientation_ratio_max",
              "position_nees", "orientation_nees", "orientation_dof"});
  Table estimator({"Part", "throws", "catch position (mm)", "catch orientation (deg)",
                   "NEES within χ² 95 %", "mean NEES"},
                  {"part", "throws", "measured_position_mm", "predicted_position_mm",
                   "measured_orientation_deg", "predicted_orientation_deg", "nees_within",
                   "nees_mean", "nees_dof"});
  Table plans({"Part", "plan", "catch pose (model, mm)", "catch pose (measured, mm)",
               "measured / model (position, orientation)", "frames lost"},
              {"part", "plan", "predicted_catch_pose_mm", "measured_catch_pose_mm",
               "position_ratio_median", "orientation_ratio_median", "lost_frames"});
  std::string flights;
  for (const std::string name : {"cylinder", "box", "bracket"}) {
    const Study& study = c.Load("../parts/" + name + ".yaml").study;
    RunFolder(out, name + "-simulate", [&](OutputDir& run) { WritePartSimulate(run, study, true); });
    PartCheckOptions check;
    check.throws = 4;
    check.draws = 8;
    check.threads = c.threads;
    const PartCheck poses = CheckPartModel(study, check);
    RunFolder(out, name + "-check", [&](OutputDir& run) { WritePartCheck(run, poses); });
    const int dof = poses.roll_unobservable ? 2 : 3;
    pose.Row({"`" + name + "`", std::to_string(poses.poses.size()),
              Fixed(poses.position_ratio_median, 2) + " (" + Fixed(poses.position_ratio_min, 2) +
                  "–" + Fixed(poses.position_ratio_max, 2) + ")",
              Fixed(poses.orientation_ratio_median, 2) + " (" +
                  Fixed(poses.orientation_ratio_min, 2) + "–" +
                  Fixed(poses.orientation_ratio_max, 2) + ")",
              Fixed(poses.position_nees, 2), Fixed(poses.orientation_nees, 2) + " (" + std::to_string(dof) + ")"},
             {name, std::to_string(poses.poses.size()), Fixed(poses.position_ratio_median, 4),
              Fixed(poses.position_ratio_min, 4), Fixed(poses.position_ratio_max, 4),
              Fixed(poses.orientation_ratio_median, 4), Fixed(poses.orientation_ratio_min, 4),
              Fixed(poses.orientation_ratio_max, 4), Fixed(poses.position_nees, 4),
              Fixed(poses.orientation_nees, 4), std::to_string(dof)});
    // The estimator over 300 throws the pose check did not use, one track each.
    Study many = study;
    many.launch.throws = 400;
    PartCheckOptions e;
    e.first_throw = 100;
    e.throws = 300;
    e.draws = 1;
    e.threads = c.threads;
    const PartCheck catches = CheckPartModel(many, e);
    RunFolder(out, name + "-estimator", [&](OutputDir& run) { WritePartCheck(run, catches); });
    estimator.Row({"`" + name + "`", std::to_string(catches.catch_estimates),
                   Fixed(catches.measured_catch_position_mm, 4) + " (predicted " +
                       Fixed(catches.predicted_catch_position_mm, 4) + ")",
                   Fixed(catches.measured_catch_orientation_deg, 3) + " (predicted " +
                       Fixed(catches.predicted_catch_orientation_deg, 3) + ")",
                   Format("%d (%.1f %%)", catches.catch_nees_within,
                          100.0 * catches.catch_nees_within / std::max(1, catches.catch_estimates)),
                   Fixed(catches.catch_nees_mean, 2) + " (" + std::to_string(catches.catch_dof) + ")"},
                  {name, std::to_string(catches.catch_estimates),
                   Fixed(catches.measured_catch_position_mm, 5),
                   Fixed(catches.predicted_catch_position_mm, 5),
                   Fixed(catches.measured_catch_orientation_deg, 5),
                   Fixed(catches.predicted_catch_orientation_deg, 5),
                   std::to_string(catches.catch_nees_within), Fixed(catches.catch_nees_mean, 4),
                   std::to_string(catches.catch_dof)});
    PartPlanOptions p;
    p.threads = c.threads;
    const PartPlanResult plan = PlanPart(study, p);
    RunFolder(out, name + "-plan", [&](OutputDir& run) { WritePartPlan(run, study, plan); });
    const auto plan_row = [&](const std::string& label, const PartPlanFigures& f) {
      plans.Row({"`" + name + "`", label, Fixed(f.predicted_weighted_mm, 3),
                 Fixed(f.validation.measured_catch_weighted_mm, 3),
                 Fixed(f.validation.position_ratio_median, 2) + ", " +
                     Fixed(f.validation.orientation_ratio_median, 2),
                 std::to_string(f.validation_lost_frames)},
                {name, label, Fixed(f.predicted_weighted_mm, 4),
                 Fixed(f.validation.measured_catch_weighted_mm, 4),
                 Fixed(f.validation.position_ratio_median, 4),
                 Fixed(f.validation.orientation_ratio_median, 4),
                 std::to_string(f.validation_lost_frames)});
    };
    plan_row("for the part", plan.plan);
    if (plan.sphere_plan) plan_row("as for a ball", *plan.sphere_plan);
    // The figure's data: throw 0's centre and its body z axis (6 cm) at every frame.
    const StudyPart part = PartOfStudy(study);
    const RigidTrajectory f = FlyPart(study, part.model, part.attitude, 0);
    std::string data;
    for (const RigidBodyState& x : f.states) {
      const Vec3 a = x.orientation * Vec3(0, 0, 0.03);
      const Vec3 b = x.orientation * Vec3(0.02, 0, 0);
      const Vec3 axis = name == "cylinder" ? a : b;
      data += Point(x.position_m - axis) + " " + Point(2.0 * axis) + "\n";
    }
    out.WriteText(name + "-axis.dat", data);
    flights += (flights.empty() ? "" : ", ") + std::string("'") + name +
               "-axis.dat' using 2:1:3:5:4:6 with vectors nohead lw 3 title '" + name +
               (name == "cylinder" ? " (its axis)"
                : name == "box"    ? " (its long edge)"
                                   : " (its axis of least inertia)") +
               "'";
  }
  out.WriteText("pose.csv", pose.Csv());
  out.WriteText("estimator.csv", estimator.Csv());
  out.WriteText("plans.csv", plans.Csv());
  Plot(out, "tumbling",
       "set xlabel 'y (m, along the throw)'\nset ylabel 'x (m)'\nset zlabel 'z (m)'\n"
       "set view 65, 20\nset xyplane 0\nset title 'Throw 0 of each part, every frame at 60 fps'\n"
       "splot " + flights + "\n");
  std::string md = "## Parts that are not spheres\n\n";
  md += "The paper's future work: a 20 × 60 mm aluminium cylinder (`studies/parts/cylinder.yaml`), "
        "a 40 × 30 × 15 mm box (`studies/parts/box.yaml`) and an L-shaped steel bracket from a "
        "mesh file (`studies/parts/bracket.yaml`, not convex: its legs hide each other), thrown "
        "as the ball is and watched by the paper's C1, C2 and C3 in the lab, on an exact rig. "
        "Each frame is rendered exactly (the faces' pixel coverage over the plant, hidden "
        "surfaces removed, the sensor's noise), the part tracked (its first frame from the "
        "silhouettes alone, each next from the last two poses) and its pose fitted to the "
        "pixels; the model is the images' Fisher information at the true pose. A cylinder's "
        "roll about its axis is not in its images: it is reported unobservable, neither fitted "
        "nor scored.\n\n";
  md += "`throwcam check-model studies/parts/<part>.yaml --throws 4 --draws 8`: every frame two "
        "cameras see the part whole, RMS error over 8 noise draws against the model, median "
        "(range) over the poses; the NEES, mean over every fit.\n\n" + pose.Markdown();
  md += "\nThe online estimator (the throw's state through the rigid body's flight) after frame "
        "8, on 300 throws the pose check did not use (`--throws 300 --draws 1`, throws "
        "100–399): its catch pose at the plane (RMS: where it crosses, and the orientation "
        "about the observable axes) against the truth, and how often its NEES lies within "
        "its χ² 95 % bounds.\n\n" + estimator.Markdown();
  md += "\n`throwcam plan studies/parts/<part>.yaml`: three cameras for the catch pose after "
        "frame 8, weighed by the study's gripper (3 mm; 3° about each axis it can be turned "
        "about), beside the plan throwcam makes for a ball of the part's volume; both judged by "
        "the part's model and through the image pipeline and the estimator on 4 fresh throws "
        "(4 draws each).\n\n" + plans.Markdown();
  md += "\n![tumbling parts](tumbling.png)\n";
  return md;
}

// Self-calibration from throws: calibrate-rig checked against drawn true rigs whose throws are
// rendered (studies/calibration/self-calibration.yaml).
std::string Calibration(Context& c, OutputDir& out) {
  Say(c, "calibration: calibrate-rig on 20 drawn true rigs, 5 rendered throws each");
  const std::string study_file = "studies/calibration/self-calibration.yaml";
  const Study& study = c.Load("../calibration/self-calibration.yaml").study;
  SelfCalibrationCheckOptions o;
  o.rigs = 20;
  o.throws = 5;
  o.calibrate.intrinsics = true;
  o.threads = c.threads;
  const std::vector<ObservedCamera> cameras =
      SelectCameras(study, {"C1", "C2", "C3"}, [](size_t) { return SourceLocation{}; });
  const std::vector<SelfCalibrationTrial> trials = CheckSelfCalibration(study, cameras, o);
  const SelfCalibrationSummary sum = SummariseSelfCalibration(trials);
  out.WriteText("check.csv", SelfCalibrationCheckCsv(trials));
  out.WriteText("check_values.csv", SelfCalibrationValuesCsv(trials));
  out.WriteText("study.resolved.yaml", ResolvedStudyYaml(study));

  std::string md = "## Self-calibration from throws\n\n";
  md += Format("`throwcam calibrate-rig %s --check-rigs 20 --throws 5 --cameras C1,C2,C3 "
               "--intrinsics`: 20 true rigs drawn within the study's tolerances (every default "
               "of a real rig: each camera's centre 1 mm and orientation 0.05 deg, focal length "
               "0.3 %%, principal point 1 px, distortion; software trigger, clocks 0.5 ms, the "
               "cameras' own stamps 20 us; the ITF's ball), five throws of each rendered and "
               "detected, the rig refined from them and compared with the truth as the anchor "
               "C1 sees it. Per rig: the largest error of the other cameras' clocks and centres, "
               "the radius's, and the per-frame 3-D error with the true rig, the study's "
               "(believed) rig and the refined one.\n\n",
               study_file.c_str());
  Table t({"Figure", "refined: median", "range", "believed rig: median"},
          {"figure", "median", "min", "max", "believed_median"});
  struct Figure {
    const char* label;
    const char* key;
    const CheckSpread& after;
    const CheckSpread* before;
    int digits;
  };
  for (const Figure& f :
       {Figure{"clock offset error (us)", "clock_error_us", sum.clock_us, &sum.clock_before_us, 1},
        Figure{"ball radius error (mm)", "radius_error_mm", sum.radius_mm, &sum.radius_before_mm, 4},
        Figure{"camera centre error (mm)", "centre_error_mm", sum.centre_mm, &sum.centre_before_mm, 2},
        Figure{"camera centre sigma, reported (mm)", "centre_sigma_mm", sum.centre_sigma_mm, nullptr, 2},
        Figure{"per-frame error (mm)", "frame_error_mm", sum.frame_after_mm, &sum.frame_before_mm, 2},
        Figure{"per-frame error with the true rig (mm)", "frame_error_ideal_mm", sum.frame_ideal_mm, nullptr, 2},
        Figure{"per-frame error / the true rig's", "over_ideal", sum.after_over_ideal, &sum.before_over_ideal, 2}}) {
    const std::string before = f.before ? Fixed(f.before->median, f.digits) : "";
    t.Row({f.label, Fixed(f.after.median, f.digits),
           Fixed(f.after.min, f.digits) + "-" + Fixed(f.after.max, f.digits), before},
          {f.key, Fixed(f.after.median, f.digits + 2), Fixed(f.after.min, f.digits + 2),
           Fixed(f.after.max, f.digits + 2), f.before ? Fixed(f.before->median, f.digits + 2) : ""});
  }
  out.WriteText("calibration.csv", t.Csv());
  md += t.Markdown();
  md += Format("\nThe reported covariance against the actual errors: the NEES of every refined "
               "value within the chi-square 95 %% band on %d of %d rigs. Each rig's figures are "
               "in [check.csv](check.csv), each value's estimate, truth and sigma in "
               "[check_values.csv](check_values.csv).\n\n",
               sum.nees_in_band, sum.rigs);
  return md;
}

// Real flights: the Ball Butler's recorded throws (data/real/jugglebot), identified, and the
// predictors cross-validated on them.
std::string Flights(Context& c, OutputDir& out) {
  Say(c, "flights: the Ball Butler's 80 recorded throws, identified and cross-validated");
  const std::string study_file = "studies/ballbutler/launcher.yaml";
  const fs::path root = fs::absolute(c.studies).lexically_normal().parent_path().parent_path();
  const Study& study = c.Load("../ballbutler/launcher.yaml").study;
  std::vector<std::string> files, shown;
  for (const char* session : {"session4.json", "session7.json", "session8.json",
                              "session3_timing.json"}) {
    shown.push_back(std::string("data/real/jugglebot/ballbutler/") + session);
    files.push_back((root / shown.back()).string());
  }
  IdentifyRecordingsOptions options;
  options.identify.align = true;
  options.cross_validate = true;
  const IdentifiedRecordings identified = IdentifyRecordings(study, files, options);
  const LoadedFlights& loaded = identified.loaded;
  const Identification& id = identified.id;
  const CrossValidation& cv = *identified.cross_validation;
  out.WriteText("flights.csv", FlightFitsCsv(id));
  out.WriteText("identified.yaml", IdentifiedStudyYaml(study, id, shown));
  if (!id.model_error.empty()) out.WriteText("model_error.csv", ModelErrorCsv(id.model_error));
  out.WriteText("cross_validation.csv", CrossValidationCsv(cv));
  out.WriteText("held_out.csv", HeldOutCsv(cv));
  out.WriteText("study.resolved.yaml", ResolvedStudyYaml(study));

  std::string md = "## Real flights: the Ball Butler's throws\n\n";
  md += Format("The Ball Butler launcher's recorded throws (`data/real/jugglebot/ballbutler/`: "
               "Qualisys at 300 Hz, recorded by the jugglebot project, MIT licence), fitted by "
               "`throwcam identify %s --align --cross-validate --flights "
               "data/real/jugglebot/ballbutler/session{4,7,8,3_timing}.json`: %zu flights of %d "
               "tracks, %d of them launches.\n\n",
               study_file.c_str(), id.flights.size(), loaded.tracks, id.launches);
  Table fit({"Fit", "median", "range"}, {"quantity", "median", "min", "max"});
  struct Quantity {
    const char* label;
    const char* key;
    const Spread& spread;
    int digits;  // in the table; one more in the CSV
  };
  for (const Quantity& q :
       {Quantity{"flight model residual, RMS (mm)", "rms_mm", id.rms_mm, 2},
        Quantity{"free parabola per axis, RMS (mm)", "parabola_rms_mm", id.parabola_rms_mm, 2},
        Quantity{"gravity the capture implies (m/s^2)", "gravity_m_s2", id.gravity_m_s2, 3},
        Quantity{"drag coefficient", "drag_coefficient", id.drag_coefficient, 3},
        Quantity{"lift coefficient", "lift_coefficient", id.lift_coefficient, 3},
        Quantity{"launch speed (m/s)", "speed_m_s", id.speed_m_s, 3}}) {
    const Spread& v = q.spread;
    fit.Row({q.label, Fixed(v.median, q.digits),
             Fixed(v.min, q.digits) + "-" + Fixed(v.max, q.digits)},
            {q.key, Fixed(v.median, q.digits + 1), Fixed(v.min, q.digits + 1),
             Fixed(v.max, q.digits + 1)});
  }
  out.WriteText("identification.csv", fit.Csv());
  md += fit.Markdown();
  md += "\nThe study fragment it writes is [identified.yaml](identified.yaml); each flight's fit "
        "is in [flights.csv](flights.csv).\n\n";
  md += Format("The fits' residuals are not noise: throws through the same place miss the model "
               "alike, by a field of a millimetre or two (mostly the capture's own distortion). "
               "identify keeps it as the flight model's error field, [model_error.csv]"
               "(model_error.csv) (%zu residuals, kernel-weighted within %.0f mm): each half of "
               "the flights corrected by the other half's field, the residual goes from %.2f to "
               "%.2f mm RMS.\n\n",
               id.model_error.at_m.size(), 1000.0 * id.model_error.bandwidth_m,
               id.residual_rms_mm, id.corrected_rms_mm);
  md += Format("### Predicting held-out throws\n\nIdentified on one half of the %d launches "
               "that last 0.5 s, each throw of the other half predicted from its first samples, "
               "then the halves swapped. The error is at a plane y = const (the catch plane's "
               "orientation) 0.2, 0.25 and 0.3 s after the last observed sample, through the "
               "recorded position there: the distance from it to the predicted crossing. "
               "physics and ekf take the identified half's prior (the fits' joint mean and "
               "covariance of drag and spin, the gravity the capture implies) and its model "
               "error field (physics-uncorrected: the same without the field); the baselines "
               "are fitted to the same points: a free quadratic per axis, the vacuum parabola "
               "(the study's gravity), the drag-and-spin flight unconstrained, and the same with "
               "a Gaussian prior on drag and spin from the other half's whole-flight fits "
               "(MAP, the study's gravity).\n\n",
               cv.launches);
  std::vector<std::string> header = {"Predictor"};
  for (double h : CrossValidationOptions{}.horizons_s) header.push_back(Format("%.2f s observed: RMSE / median / 90th (mm)", h));
  Table t(header, {"predictor", "horizon_s", "rmse_mm", "median_mm", "p90_mm"});
  for (const std::string& name : cv.predictors) {
    std::vector<std::string> cells = {name};
    for (const CrossValidationRow& r : cv.rows) {
      if (r.predictor != name) continue;
      cells.push_back(Fixed(r.rmse_mm, 1) + " / " + Fixed(r.median_mm, 1) + " / " +
                      Fixed(r.p90_mm, 1));
    }
    t.Row(cells, {});
  }
  md += t.Markdown();
  md += "\nEvery prediction is in [held_out.csv](held_out.csv) with its error vector; the rows "
        "in [cross_validation.csv](cross_validation.csv).\n\n![median and 90th percentile "
        "against the time observed](horizon.png)\n";
  std::string script =
      "set datafile separator ','\nset xlabel 'observed (s)'\nset ylabel 'error at the plane "
      "(mm)'\nset logscale y\nset yrange [1:200]\nset key outside right top\nplot ";
  const char* colours[] = {"#2a9d8f", "#f4a261", "#8d99ae", "#264653", "#e76f51", "#6a4c93",
                           "#b5838d"};
  for (size_t i = 0; i < cv.predictors.size(); ++i) {
    const std::string& n = cv.predictors[i];
    script += Format("%s'cross_validation.csv' using 2:(strcol(1) eq '%s' ? $5 : 1/0) with "
                     "linespoints lw 2 pt 7 lc rgb '%s' title '%s median', "
                     "'cross_validation.csv' using 2:(strcol(1) eq '%s' ? $6 : 1/0) with "
                     "linespoints lw 1 dt 2 pt 6 lc rgb '%s' title '%s 90th'",
                     i ? ", " : "", n.c_str(), colours[i % 7], n.c_str(), n.c_str(),
                     colours[i % 7], n.c_str());
  }
  Plot(out, "horizon", script + "\n");
  return md;
}

// ---------------------------------------------------------------------------------------------
// Catch-point prediction: the paper's Table 5 and Fig. 24, in the paper's regime and a
// realistic one.

// One regime's dataset, training and evaluation, their runs written beside the tables.
struct RegimeRun {
  DatasetSummary dataset;
  TrainingResult training;
  Evaluation evaluation;
};

RegimeRun RunRegime(Context& c, const std::string& regime, OutputDir& out) {
  const Study& study = c.Load("prediction-" + regime + ".yaml").study;
  RegimeRun r;
  auto start = Clock::now();
  const SensorKind sensor = study.prediction.sensor;
  DatasetBuild build = BuildDataset(study, sensor, 0, -1, c.threads);
  r.dataset = {sensor, build.cameras, build.counts, {}, 0};
  // dataset.csv is large and regenerated by `throwcam dataset`: the summary stays.
  RunFolder(out, "dataset-" + regime, [&](OutputDir& run) {
    WriteDatasetSummary(run, study, r.dataset, c.threads, SecondsSince(start));
  });
  start = Clock::now();
  Training training = TrainBiLstm(study, build.data, {});
  RunFolder(out, "train-" + regime, [&](OutputDir& run) {
    WriteTraining(run, study, build.data, training, SecondsSince(start));
  });
  r.training = training.result;
  start = Clock::now();
  const std::vector<ModelKind> kinds = {ModelKind::kBilstm, ModelKind::kPhysics,
                                        ModelKind::kEkf,    ModelKind::kParabola,
                                        ModelKind::kKnn,    ModelKind::kMean};
  const PredictorSet predictors = MakePredictors(kinds, study, &build.data, std::move(training.model));
  r.evaluation = EvaluatePredictors(study, build.data, predictors);
  RunFolder(out, "evaluate-" + regime, [&](OutputDir& run) {
    WriteEvaluation(run, study, r.evaluation, SecondsSince(start));
  });
  return r;
}

std::string RegimeNote(const std::string& regime, const RegimeRun& r) {
  const DatasetCounts& d = r.dataset.counts;
  return "- " + regime + ": " + std::to_string(d.train) + " training + " +
         std::to_string(d.validation) + " validation throws, " + std::to_string(d.test) +
         " test throws observed by " + Joined(r.dataset.cameras) + " through the " +
         std::string(ToString(r.dataset.sensor)) + " pipeline (mean error of the observed frames " +
         Fixed(d.ObservedMeanErrorMm(), 2) + " mm; " + std::to_string(d.excluded_lost) +
         " throws excluded for lost frames). Bi-LSTM: " +
         std::to_string(r.training.history.size() - 1) + " epochs, best validation RMSE " +
         Fixed(r.training.best_validation_rmse_mm, 2) + " mm at epoch " +
         std::to_string(r.training.best_epoch) + ".\n";
}

void Fig24(OutputDir& out, const std::string& data) {
  out.WriteText("fig24.dat", data);
  std::string plot =
      "set title 'Final catch-point RMSE (Eq. 4.3) by test set (the paper''s Fig. 24)'\n"
      "set xlabel 'test throws'\nset ylabel 'final-point RMSE (mm, log scale)'\n"
      "set logscale xy\nset xrange [80:1250]\nset xtics (100, 200, 500, 1000)\n"
      "set key outside right top\nplot ";
  const std::map<std::string, std::string> colour = {{"bilstm", "#7b2cbf"},
                                                      {"physics", "#2a9d8f"},
                                                      {"ekf", "#f4a261"},
                                                      {"parabola", "#e76f51"},
                                                      {"knn", "#264653"},
                                                      {"mean", "#8d99ae"}};
  bool any = false;
  for (const std::string regime : {"paper", "realistic"}) {
    for (const std::string& model : EnumNameList<ModelKind>()) {
      // gnuplot compares string columns with strcol.
      plot += std::string(any ? ", " : "") + "'fig24.dat' using (strcol(1) eq '" + regime +
              "' && strcol(2) eq '" + model + "' ? $3 : NaN):4 with linespoints lw 2 lc rgb '" +
              colour.at(model) + "' " + (regime == std::string("paper") ? "dt 1 pt 7" : "dt 2 pt 6") +
              " title '" + model + ", " + regime + "'";
      any = true;
    }
  }
  Plot(out, "fig24", plot + "\n");
}

std::string Prediction(Context& c, OutputDir& out) {
  Table t({"Regime", "Model", "final-point RMSE (mm)", "final-point MAE (mm)",
           "5-frame RMSE (mm)", "5-frame MAE (mm)", "95th pct. final RMSE (mm)",
           "latency (ms)"},
          {"regime", "model", "test_throws", "final_rmse_mm", "final_mae_mm", "rmse_mm", "mae_mm",
           "final_rmse_p95_mm"});
  std::string fig24 = "# regime model test_throws final_rmse_mm final_mae_mm rmse_mm mae_mm\n";
  std::string notes;
  std::map<std::string, std::map<std::string, double>> final_rmse;  // regime -> model -> mm
  Table decision({"Regime", "frames observed", "physics RMSE (mm)", "ekf RMSE (mm)",
                  "ekf predicted (mm)"},
                 {"regime", "observed_frames", "physics_final_rmse_mm", "ekf_final_rmse_mm",
                  "ekf_predicted_final_rmse_mm"});
  for (const std::string regime : {"paper", "realistic"}) {
    Say(c, "prediction (" + regime + "): dataset, training, evaluation");
    const RegimeRun r = RunRegime(c, regime, out);
    for (const int frames : DecisionFrames(c.Load("prediction-" + regime + ".yaml")
                                               .study.prediction.observed_frames)) {
      const DecisionFrameErrors* physics = nullptr;
      const DecisionFrameErrors* ekf = nullptr;
      for (const DecisionFrameErrors& d : r.evaluation.by_decision_frame) {
        if (d.frames != frames) continue;
        if (d.model == ModelKind::kPhysics) physics = &d;
        if (d.model == ModelKind::kEkf) ekf = &d;
      }
      if (!physics || !ekf || !ekf->predicted_final_rmse_mm) continue;
      decision.Row({regime, std::to_string(frames), Fixed(physics->final_rmse_mm, 2),
                    Fixed(ekf->final_rmse_mm, 2), Fixed(*ekf->predicted_final_rmse_mm, 2)},
                   {regime, std::to_string(frames), Fixed(physics->final_rmse_mm, 4),
                    Fixed(ekf->final_rmse_mm, 4), Fixed(*ekf->predicted_final_rmse_mm, 4)});
    }
    if (regime == "paper") {
      out.WriteText("study.resolved.yaml",
                    ResolvedStudyYaml(c.Load("prediction-paper.yaml").study));
    }
    for (const ModelEvaluation& m : r.evaluation.models) {
      const std::string model(ToString(m.model));
      int largest = 0;
      for (const auto& [n, e] : m.test_sets) largest = std::max(largest, n);
      for (const auto& [n, e] : m.test_sets) {
        const PredictionErrors& p = e.pooled;
        fig24 += regime + " " + model + " " + std::to_string(n) + " " + Fixed(p.final_rmse_mm, 4) +
                 " " + Fixed(p.final_mae_mm, 4) + " " + Fixed(p.rmse_mm, 4) + " " +
                 Fixed(p.mae_mm, 4) + "\n";
        if (n != largest) continue;
        final_rmse[regime][model] = p.final_rmse_mm;
        t.Row({regime, model, Fixed(p.final_rmse_mm, 2), Fixed(p.final_mae_mm, 2),
               Fixed(p.rmse_mm, 2), Fixed(p.mae_mm, 2), Fixed(e.final_rmse_p95_mm, 2),
               Fixed(m.latency_ms, 3)},
              {regime, model, std::to_string(n), Fixed(p.final_rmse_mm, 4),
               Fixed(p.final_mae_mm, 4), Fixed(p.rmse_mm, 4), Fixed(p.mae_mm, 4),
               Fixed(e.final_rmse_p95_mm, 4)});
      }
    }
    notes += RegimeNote(regime, r);
  }
  out.WriteText("table5.csv", t.Csv());
  Fig24(out, fig24);
  std::string md = "## Table 5: catch-point prediction\n\n";
  md += "From the first 12 frames observed by the cameras, the last 5 (Section 4.2); errors over "
        "the largest test set (Eq. 4.1-4.4, pooled over its throws). The paper reports 0.5-2.5 "
        "mm for its Bi-LSTM on simulated throws and a final-point MAE of 5 mm, RMSE of 7 mm on "
        "200 real throws.\n\n";
  md += t.Markdown() + "\n" + notes;
  for (const auto& [regime, by_model] : final_rmse) {
    std::string best;
    for (const auto& [model, e] : by_model)
      if (model != "mean" && (best.empty() || e < by_model.at(best))) best = model;
    if (best.empty() || !by_model.count("mean")) continue;
    md += "- " + regime + " regime: the best final-point RMSE is " + best + "'s, " +
          Fixed(by_model.at(best), 2) + " mm; always predicting the mean future of the " +
          "training throws gives " + Fixed(by_model.at("mean"), 2) + " mm" +
          (by_model.at("mean") < 5.0 * by_model.at(best)
               ? ": the throws hardly differ, so this regime hardly tests a predictor.\n"
               : ".\n");
  }
  md += "\n![Fig. 24](fig24.png)\n";
  out.WriteText("decision_frames.csv", decision.Csv());
  // The figure: the realistic regime's final-point error by the frame the robot decides at.
  Plot(out, "decision_frames",
       "set title 'Final-point RMSE by the frames observed before deciding (realistic regime)'\n"
       "set xlabel 'frames observed'\nset ylabel 'final-point RMSE (mm, log scale)'\n"
       "set logscale y\nset xrange [3.5:12.5]\nset xtics 2\nset datafile separator ','\n"
       "plot 'decision_frames.csv' using (strcol(1) eq 'realistic' ? $2 : NaN):3 with "
       "linespoints lw 2 pt 7 lc rgb '#2a9d8f' title 'physics (drag)', "
       "'' using (strcol(1) eq 'realistic' ? $2 : NaN):4 with linespoints lw 2 pt 7 "
       "lc rgb '#f4a261' title 'ekf (drag + lift)', "
       "'' using (strcol(1) eq 'realistic' ? $2 : NaN):5 with linespoints lw 2 dt 2 pt 6 "
       "lc rgb '#f4a261' title 'ekf, predicted by its covariance'\n");
  md += "\n### The final point after fewer frames\n\nThe robot may have to commit before 12 "
        "frames: the physics predictor and the online filter (ekf) given only the first frames, "
        "over every test throw, with the error the filter's own covariance predicts.\n\n" +
        decision.Markdown() + "\n![Final-point RMSE by frames observed](decision_frames.png)\n";
  return md;
}

// The last commit of the source tree that changed anything but results/ (git, without a shell).
// A section's page links relative to its own folder; the index, one folder up, links the same
// files through the section's folder.
std::string RebaseLinks(const std::string& markdown, const std::string& section) {
  std::string out;
  size_t from = 0;
  for (size_t at = markdown.find("](", from); at != std::string::npos;
       at = markdown.find("](", from)) {
    const size_t start = at + 2, end = markdown.find(')', start);
    if (end == std::string::npos) break;
    const std::string target = markdown.substr(start, end - start);
    // A URL (scheme:), an anchor or an absolute path stays as it is.
    const size_t colon = target.find(':');
    const bool absolute =
        target.empty() || target[0] == '#' || target[0] == '/' ||
        target.find_first_of(" \t") != std::string::npos ||
        (colon != std::string::npos && target.find('/') > colon);
    out.append(markdown, from, start - from);
    out += absolute ? target : (fs::path(section) / target).lexically_normal().generic_string();
    out += ')';
    from = end + 1;
  }
  out.append(markdown, from, std::string::npos);
  return out;
}

std::string SourceCommit() {
  const ProgramRun git =
      RunProgram({"git", "log", "-1", "--format=%H", "--", ".", ":(exclude)results"}, {}, true);
  std::string s = git.exit_code == 0 ? git.out : "";
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  return s.empty() ? "unknown" : s;
}

struct ReportArgs {
  std::string studies = "studies/paper";
  std::string out;   // empty: results
  std::string only;  // comma-separated sections; empty: all (or the fast ones with --fast)
  bool fast = false;
  int threads = 2;
  bool quiet = false;
};

std::vector<std::string> WantedSections(const ReportArgs& a) {
  if (a.only.empty()) {
    return a.fast ? std::vector<std::string>(kFastSections.begin(), kFastSections.end())
                  : kSections;
  }
  std::vector<std::string> wanted = SplitList(a.only);
  for (const std::string& s : wanted) {
    if (std::find(kSections.begin(), kSections.end(), s) == kSections.end()) {
      throw InputError({"--only", 0, 0},
                       "unknown section '" + s + "' (table3, table4, plan, view, drag, flights, calibration, network, prediction)");
    }
  }
  return wanted;
}

int RunReport(const ReportArgs& a) {
  Context c;
  c.studies = a.studies;
  c.threads = a.threads;
  c.quiet = a.quiet;
  if (!fs::is_regular_file(c.studies / "scene.yaml")) {
    throw InputError({"--studies", 0, 0},
                     "no scene.yaml in '" + c.studies.string() +
                         "': run from the repository root or give the paper's studies folder");
  }
  const std::vector<std::string> wanted = WantedSections(a);
  const fs::path results = a.out.empty() ? fs::path("results") : fs::path(a.out);
  fs::create_directories(results);
  c.results = results;
  using Section = std::string (*)(Context&, OutputDir&);
  const std::map<std::string, Section> sections = {{"table3", Table3},
                                                   {"table4", Table4},
                                                   {"plan", PlanSection},
                                                   {"view", ViewSection},
                                                   {"drag", Drag},
                                                   {"flights", Flights},
                                                   {"calibration", Calibration},
                                                   {"network", Network},
                                                   {"parts", Parts},
                                                   {"prediction", Prediction}};
  for (const std::string& section : kSections) {
    if (std::find(wanted.begin(), wanted.end(), section) == wanted.end()) continue;
    OutputDir out(results / section);
    out.WriteText(section + ".md", sections.at(section)(c, out));
    out.Commit();
    Say(c, "wrote " + (results / section).string());
  }
  // The index: every section present, in order.
  std::string index =
      "# Results\n\nGenerated by `throwcam report` from the committed study files "
      "(`studies/paper/`; the real flights' `studies/ballbutler/`, the self-calibration's "
      "`studies/calibration/`), never edited by hand. Source commit: `" + SourceCommit() +
      "` (the last commit outside results/). Each section's folder holds its tables as CSV, "
      "the resolved study, the runs behind it (summary.json, study.resolved.yaml) and its "
      "figures with their gnuplot scripts and data.\n\n";
  for (const std::string& section : kSections) {
    const fs::path md = results / section / (section + ".md");
    if (fs::exists(md)) index += RebaseLinks(ReadTextFile(md, "section"), section) + "\n";
  }
  const fs::path tmp = results / ".README.md.tmp";
  std::ofstream(tmp) << index;
  fs::rename(tmp, results / "README.md");
  if (!a.quiet) std::cout << "wrote " << (results / "README.md").string() << "\n";
  return 0;
}

}  // namespace

Command ReportCommand() {
  return {"report", std::string(PredictionHelp("report")),
          [](CLI::App& cmd) -> RunFn {
            auto a = std::make_shared<ReportArgs>();
            cmd.add_option("--studies", a->studies, "folder of the paper's study files")
                ->capture_default_str();
            AddOut(cmd, a->out);
            cmd.add_option("--only", a->only,
                           "sections, comma-separated: table3, table4, plan, view, drag, flights, calibration, network, "
                           "prediction");
            cmd.add_flag("--fast", a->fast, "the sections CI checks (all but network and prediction)");
            AddThreads(cmd, a->threads);
            AddQuiet(cmd, a->quiet);
            return [a] { return RunReport(*a); };
          }};
}

}  // namespace throwcam
