// throwcam report: regenerates results/ from the committed paper studies (studies/paper/):
// each section runs throwcam's own commands into results/<section>/, then writes its tables
// (Markdown with the paper's published values beside ours, and CSV) and its figures (gnuplot,
// from CSV data files written beside them). results/README.md indexes every section present.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

#include "imaging/camera.h"
#include "studies/command_support.h"
#include "studies/csv.h"
#include "studies/csv_reader.h"
#include "studies/study.h"

namespace throwcam {
namespace fs = std::filesystem;
namespace {

// The paper's published figures (Qadeer et al.; DESIGN.md lists them).
struct PaperCamera {
  const char* name;
  std::array<int, 3> position_mm;
};
constexpr PaperCamera kTable3[] = {{"C1", {-200, -500, 100}},
                                   {"C2", {-400, -600, 200}},
                                   {"C3", {200, 2900, 200}},
                                   {"C4", {100, 3000, 400}}};
const std::vector<std::pair<std::string, double>> kTable4 = {
    {"C1,C3", 65},    {"C1,C4", 79},    {"C2,C3", 72},    {"C1,C2,C3", 43},
    {"C1,C2,C4", 47}, {"C1,C3,C4", 31}, {"C2,C3,C4", 38}, {"C1,C2,C3,C4", 34}};

const std::vector<std::string> kSections = {"table3", "table4", "plan", "drag", "prediction"};
const std::set<std::string> kFastSections = {"table3", "table4", "plan", "drag"};

struct Context {
  fs::path studies;  // studies/paper
  int threads = 2;
  bool quiet = false;
};

nlohmann::json ReadJson(const fs::path& path) {
  std::ifstream in(path);
  THROWCAM_CHECK(in.good(), "cannot read", path.string());
  return nlohmann::json::parse(in);
}

std::string Fixed(double v, int decimals) {
  char b[64];
  std::snprintf(b, sizeof(b), "%.*f", decimals, v);
  return b;
}

std::string Mm(const std::array<long, 3>& p) {
  return "(" + std::to_string(p[0]) + ", " + std::to_string(p[1]) + ", " + std::to_string(p[2]) +
         ")";
}

std::string SetName(const std::string& cameras) {
  std::string s = cameras;
  std::replace(s.begin(), s.end(), ',', '+');
  size_t at = 0;
  while ((at = s.find('+', at)) != std::string::npos) {
    s.replace(at, 1, " + ");
    at += 3;
  }
  return s;
}

std::string Cameras(const nlohmann::json& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : " + ") + n.get<std::string>();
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

// Runs gnuplot on `script` inside `dir` (data paths in the script are relative to it).
void Plot(const OutputDir& out, const std::string& name, const std::string& script) {
  const std::string preamble =
      "set terminal pngcairo size 960,600 enhanced font 'DejaVu Sans,12'\n"
      "set output '" + name + ".png'\nset encoding utf8\nset key box opaque\nset grid\n";
  out.WriteText(name + ".gp", preamble + script);
  const std::string command = "cd '" + out.File("").string() + "' && gnuplot '" + name + ".gp'";
  if (std::system(command.c_str()) != 0) {
    throw Error("gnuplot failed on " + out.File(name + ".gp").string() +
                " (is gnuplot installed? scripts/setup.sh installs gnuplot-nox)");
  }
}

CommonArgs Quiet(const Context& c, const std::string& study, const fs::path& out) {
  CommonArgs a;
  a.study_path = (c.studies / study).string();
  a.out_dir = out.string();
  a.quiet = true;
  return a;
}

void Say(const Context& c, const std::string& s) {
  if (!c.quiet) std::cerr << "report: " << s << "\n";
}

void CopyResolved(const OutputDir& out, const fs::path& run) {
  fs::copy_file(run / "study.resolved.yaml", out.File("study.resolved.yaml"),
                fs::copy_options::overwrite_existing);
}

// Best error so far of a grid, in the order it evaluated its points.
std::string GridConvergence(const fs::path& grid_csv) {
  const CsvTable t = CsvTable::Read(grid_csv);
  const size_t c_total = t.Column("total_error_mm");
  std::string s;
  double best = INFINITY;
  for (size_t r = 0; r < t.rows(); ++r) {
    if (!t.Empty(r, c_total)) best = std::min(best, t.Number(r, c_total));
    if (std::isfinite(best)) s += std::to_string(r + 1) + " " + Fixed(best, 4) + "\n";
  }
  return s;
}

// ---------------------------------------------------------------------------------------------
// Table 3: the paper's coarse-to-fine single-camera search, a dense grid, and NLopt.
std::string Table3(const Context& c, const OutputDir& out) {
  Say(c, "table3: grids and the single-camera plan on scene.yaml");
  GridArgs paper;
  paper.threads = c.threads;
  RunGrid(Quiet(c, "scene.yaml", out.File("grid-paper")), paper);
  GridArgs dense = paper;
  dense.spacing_mm = 100;
  RunGrid(Quiet(c, "scene.yaml", out.File("grid-100mm")), dense);
  PlanArgs plan;
  plan.cameras = 1;
  plan.aim = "launch";
  plan.threads = c.threads;
  RunPlan(Quiet(c, "scene.yaml", out.File("plan-1-camera")), plan);
  CopyResolved(out, out.File("grid-paper"));

  // The paper's positions scored by our model: they lie on the 100 mm grid.
  const CsvTable grid = CsvTable::Read(out.File("grid-100mm") / "grid.csv");
  auto sub_error_at = [&](const std::array<int, 3>& p, int sub) -> std::string {
    const size_t cx = grid.Column("x_mm"), cy = grid.Column("y_mm"), cz = grid.Column("z_mm");
    const size_t ce = grid.Column("sub" + std::to_string(sub) + "_error_mm");
    for (size_t r = 0; r < grid.rows(); ++r) {
      if (grid.Integer(r, cx) != p[0] || grid.Integer(r, cy) != p[1] || grid.Integer(r, cz) != p[2])
        continue;
      if (grid.Empty(r, ce)) {
        std::string why = grid.Text(r, grid.Column("feasibility"));
        std::replace(why.begin(), why.end(), '_', ' ');
        return why;
      }
      const double e = grid.Number(r, ce);
      // Sub-trajectory errors above the penalty hold lost frames (1000 mm each).
      return e >= 1000.0 ? "frames lost" : Fixed(e, 2);
    }
    return "outside the search box";
  };
  const CsvTable best_paper = CsvTable::Read(out.File("grid-paper") / "best.csv");
  const CsvTable best_dense = CsvTable::Read(out.File("grid-100mm") / "best.csv");
  auto pos = [](const CsvTable& t, size_t r) {
    return std::array<long, 3>{static_cast<long>(t.Integer(r, t.Column("x_mm"))),
                               static_cast<long>(t.Integer(r, t.Column("y_mm"))),
                               static_cast<long>(t.Integer(r, t.Column("z_mm")))};
  };
  Table t({"Sub-trajectory (frames)", "Paper's camera", "Paper's position (mm)",
           "its error, our model (mm)", "Ours: paper's grid (mm)", "its error (mm)",
           "Ours: dense 100 mm grid (mm)", "its error (mm)"},
          {"sub_trajectory", "frames", "paper_camera", "paper_x_mm", "paper_y_mm", "paper_z_mm",
           "paper_sub_error_mm", "grid_x_mm", "grid_y_mm", "grid_z_mm", "grid_sub_error_mm",
           "dense_x_mm", "dense_y_mm", "dense_z_mm", "dense_sub_error_mm"});
  for (size_t s = 0; s < 4; ++s) {
    const PaperCamera& p = kTable3[s];
    const auto g = pos(best_paper, s), d = pos(best_dense, s);
    const std::string frames = best_paper.Text(s, best_paper.Column("frames"));
    const std::string ge = Fixed(best_paper.Number(s, best_paper.Column("sub_error_mm")), 2);
    const std::string de = Fixed(best_dense.Number(s, best_dense.Column("sub_error_mm")), 2);
    const std::string pe = sub_error_at(p.position_mm, static_cast<int>(s + 1));
    t.Row({std::to_string(s + 1) + " (" + frames + ")", p.name,
           Mm({p.position_mm[0], p.position_mm[1], p.position_mm[2]}), pe, Mm(g), ge, Mm(d), de},
          {std::to_string(s + 1), frames, p.name, std::to_string(p.position_mm[0]),
           std::to_string(p.position_mm[1]), std::to_string(p.position_mm[2]), pe,
           std::to_string(g[0]), std::to_string(g[1]), std::to_string(g[2]), ge,
           std::to_string(d[0]), std::to_string(d[1]), std::to_string(d[2]), de});
  }
  out.WriteText("table3.csv", t.Csv());

  // Heat maps of the objective over a horizontal slice, per sub-trajectory (the paper's
  // Figs. 13-17 in spirit). A frame the camera cannot see whole costs the lost-frame penalty.
  {
    const int z = 100;
    std::string data = "# x_mm y_mm sub1_error_mm sub2_error_mm sub3_error_mm sub4_error_mm\n";
    const size_t cx = grid.Column("x_mm"), cy = grid.Column("y_mm"), cz = grid.Column("z_mm");
    const size_t c1 = grid.Column("sub1_error_mm");
    for (size_t r = 0; r < grid.rows(); ++r) {
      if (grid.Integer(r, cz) != z || grid.Empty(r, c1)) continue;
      data += grid.Text(r, cx) + " " + grid.Text(r, cy);
      for (size_t k = 0; k < 4; ++k) data += " " + grid.Text(r, c1 + k);
      data += "\n";
    }
    out.WriteText("heatmap-z100.dat", data);
    for (int sub : {1, 4}) {
      const std::string name = "heatmap-sub" + std::to_string(sub) + "-z100";
      Plot(out, name,
           "set title 'One camera at z = 100 mm aimed at the launch point: error of "
           "sub-trajectory " + std::to_string(sub) + " (frames " +
               best_paper.Text(static_cast<size_t>(sub - 1), best_paper.Column("frames")) +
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
  // Convergence: the grids in their evaluation order against NLopt.
  out.WriteText("convergence-grid-paper.dat", GridConvergence(out.File("grid-paper") / "grid.csv"));
  out.WriteText("convergence-grid-100mm.dat", GridConvergence(out.File("grid-100mm") / "grid.csv"));
  {
    const CsvTable conv = CsvTable::Read(out.File("plan-1-camera") / "convergence.csv");
    std::string data;
    for (size_t r = 0; r < conv.rows(); ++r) data += conv.Text(r, 0) + " " + conv.Text(r, 1) + "\n";
    out.WriteText("convergence-nlopt.dat", data);
  }
  Plot(out, "convergence",
       "set title 'Searching one camera position: best total error against evaluations'\n"
       "set xlabel 'objective evaluations'\nset ylabel 'best total error so far (mm)'\n"
       "set logscale xy\nset key top right\n"
       "plot 'convergence-grid-100mm.dat' using 1:2 with steps lw 2 title 'dense 100 mm grid', "
       "'convergence-grid-paper.dat' using 1:2 with steps lw 2 title \"paper's grid (500, 250, "
       "100 mm)\", 'convergence-nlopt.dat' using 1:2 with steps lw 2 title 'NLopt ISRES + "
       "SBPLX (throwcam plan)'\n");

  const nlohmann::json sp = ReadJson(out.File("grid-paper") / "summary.json");
  const nlohmann::json sd = ReadJson(out.File("grid-100mm") / "summary.json");
  const nlohmann::json pl = ReadJson(out.File("plan-1-camera") / "summary.json");
  std::string md = "## Table 3: the best single-camera positions\n\n";
  md += "One camera aimed at the launch point, scored by the analytic error model over " +
        std::to_string(sp["objective_throws"].get<int>()) +
        " throws of `studies/paper/scene.yaml`; the best position for each sub-trajectory "
        "(Algorithm 2).\n\n";
  md += t.Markdown();
  md += "\nBest total error over the whole flight: paper's grid " +
        Fixed(sp["total_error_mm"].get<double>(), 2) + " mm in " +
        std::to_string(sp["evaluations"].get<long>()) + " evaluations; dense 100 mm grid " +
        Fixed(sd["total_error_mm"].get<double>(), 2) + " mm in " +
        std::to_string(sd["evaluations"].get<long>()) + "; NLopt (ISRES + SBPLX) " +
        Fixed(pl["total_error_mm"].get<double>(), 2) + " mm in " +
        std::to_string(pl["evaluations"].get<long>()) + ".\n\n";
  md += "![heat map, sub-trajectory 1](table3/heatmap-sub1-z100.png)\n\n"
        "![heat map, sub-trajectory 4](table3/heatmap-sub4-z100.png)\n\n"
        "![convergence](table3/convergence.png)\n";
  return md;
}

// ---------------------------------------------------------------------------------------------
// Table 4: the paper's camera sets through the image pipeline, the analytic model, and the
// paper's own detector and reconstruction.
std::string Table4(const Context& c, const OutputDir& out) {
  Say(c, "table4: 8 camera sets x (image, analytic, paper's method), 50 throws each");
  Table t({"Cameras", "Paper (mm)", "Ours: image pipeline (mm)", "lost frames",
           "Ours: analytic model (mm)", "Ours: paper's detector + on-axis (mm)"},
          {"cameras", "paper_total_error_mm", "image_total_error_mm", "image_lost_frames",
           "analytic_total_error_mm", "paper_method_total_error_mm", "paper_method_lost_frames"});
  std::string per_frame = "# frame";
  std::vector<std::vector<double>> frames;
  bool first = true;
  for (const auto& [cameras, paper] : kTable4) {
    std::string id = cameras;
    std::replace(id.begin(), id.end(), ',', '-');
    ObserveArgs o;
    o.cameras = cameras;
    o.threads = c.threads;
    o.pipeline = "image";
    RunObserve(Quiet(c, "scene.yaml", out.File("observe") / (id + "-image")), o);
    RunObserve(Quiet(c, "paper-method.yaml", out.File("observe") / (id + "-paper-method")), o);
    o.pipeline = "analytic";
    RunObserve(Quiet(c, "scene.yaml", out.File("observe") / (id + "-analytic")), o);
    if (first) CopyResolved(out, out.File("observe") / (id + "-image"));
    first = false;
    const nlohmann::json im = ReadJson(out.File("observe") / (id + "-image") / "summary.json");
    const nlohmann::json an = ReadJson(out.File("observe") / (id + "-analytic") / "summary.json");
    const nlohmann::json pm =
        ReadJson(out.File("observe") / (id + "-paper-method") / "summary.json");
    const int lost = im["lost_frames"].get<int>(), pm_lost = pm["lost_frames"].get<int>();
    t.Row({SetName(cameras), Fixed(paper, 0), Fixed(im["total_error_mm"].get<double>(), 1),
           std::to_string(lost), Fixed(an["predicted_total_error_mm"].get<double>(), 1),
           Fixed(pm["total_error_mm"].get<double>(), 1) +
               (pm_lost ? " (" + std::to_string(pm_lost) + " lost)" : "")},
          {SetName(cameras), Fixed(paper, 0), Fixed(im["total_error_mm"].get<double>(), 3),
           std::to_string(lost), Fixed(an["predicted_total_error_mm"].get<double>(), 3),
           Fixed(pm["total_error_mm"].get<double>(), 3), std::to_string(pm_lost)});
    per_frame += " " + id;
    std::vector<double> f;
    for (const auto& v : im["mean_error_mm_per_frame"]) f.push_back(v.is_null() ? NAN : v.get<double>());
    frames.push_back(f);
    // The per-throw files are large and regenerated by `throwcam observe`: keep the summaries.
    for (const char* kind : {"-image", "-analytic", "-paper-method"}) {
      fs::remove(out.File("observe") / (id + kind) / "measurements.csv");
      fs::remove(out.File("observe") / (id + kind) / "errors.csv");
    }
  }
  out.WriteText("table4.csv", t.Csv());
  per_frame += "\n";
  for (size_t k = 0; k < frames.front().size(); ++k) {
    per_frame += std::to_string(k + 1);
    for (const auto& f : frames) per_frame += " " + (std::isnan(f[k]) ? "NaN" : Fixed(f[k], 4));
    per_frame += "\n";
  }
  out.WriteText("error-per-frame.dat", per_frame);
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
  std::string md = "## Table 4: camera sets\n\n";
  md += "Mean total trajectory error (Eq. 3.2, the sum over the 17 frames) of 50 throws of "
        "`studies/paper/scene.yaml` with the paper's camera positions (Table 3). Lost frames "
        "(none of the set's cameras could reconstruct the ball) are not in the sum and are "
        "counted over all 50 throws. The last column is `studies/paper/paper-method.yaml`: the "
        "paper's Hough detector and on-axis size formula.\n\n";
  md += t.Markdown() + "\n![error per frame](table4/error-per-frame.png)\n";
  return md;
}

// ---------------------------------------------------------------------------------------------
// The planner's own answer for the paper's scene, and the scene as a picture.
struct SceneCamera {
  std::string name;
  Camera camera;
  bool planned = false;
};

std::string Plan(const Context& c, const OutputDir& out) {
  Say(c, "plan: three free-aim cameras (greedy), validated through the image pipeline");
  PlanArgs plan;
  plan.cameras = 3;
  plan.aim = "free";
  plan.strategy = "greedy";
  plan.global_evaluations = 1500;
  plan.local_evaluations = 600;
  plan.threads = c.threads;
  RunPlan(Quiet(c, "scene.yaml", out.File("plan-3-cameras")), plan);
  CopyResolved(out, out.File("plan-3-cameras"));
  const nlohmann::json s = ReadJson(out.File("plan-3-cameras") / "summary.json");
  const nlohmann::json& v = s["validation"];

  // The scene: the nominal flight, the paper's cameras and the planned ones with their frusta.
  const LoadedStudy loaded = LoadStudy((c.studies / "scene.yaml").string());
  const Study& study = loaded.study;
  std::vector<SceneCamera> cams;
  for (const Camera& cam : study.MakeCameras()) cams.push_back({cam.name, cam, false});
  const CsvTable planned = CsvTable::Read(out.File("plan-3-cameras") / "plan.csv");
  Table t({"Camera", "position (mm)", "yaw (deg)", "pitch (deg)"},
          {"camera", "x_mm", "y_mm", "z_mm", "yaw_deg", "pitch_deg"});
  for (size_t r = 0; r < planned.rows(); ++r) {
    const Vec3 p(planned.Number(r, 1), planned.Number(r, 2), planned.Number(r, 3));
    const double yaw = planned.Number(r, 4), pitch = planned.Number(r, 5);
    Camera cam = study.MakeCameras().front();
    cam.name = planned.Text(r, 0);
    cam.pose = CameraPose::FromYawPitch(p, DegToRad(yaw), DegToRad(pitch));
    cams.push_back({cam.name, cam, true});
    const std::array<long, 3> mm = {std::lround(p.x() * 1000), std::lround(p.y() * 1000),
                                    std::lround(p.z() * 1000)};
    t.Row({cam.name, Mm(mm), Fixed(yaw, 1), Fixed(pitch, 1)},
          {cam.name, std::to_string(mm[0]), std::to_string(mm[1]), std::to_string(mm[2]),
           Fixed(yaw, 3), Fixed(pitch, 3)});
  }
  out.WriteText("plan.csv", t.Csv());
  const Trajectory flight = NominalFlight(study, 10);
  std::string path = "# x_m y_m z_m\n";
  for (const Vec3& p : flight.position_m)
    path += Fixed(p.x(), 4) + " " + Fixed(p.y(), 4) + " " + Fixed(p.z(), 4) + "\n";
  if (flight.catch_event) {
    const Vec3& p = flight.catch_event->position_m;
    path += Fixed(p.x(), 4) + " " + Fixed(p.y(), 4) + " " + Fixed(p.z(), 4) + "\n";
  }
  out.WriteText("scene-flight.dat", path);
  std::string paper_cams = "# x_m y_m z_m name\n", plan_cams = paper_cams,
              paper_frusta = "# frustum edges to 1 m\n", plan_frusta = paper_frusta;
  for (const SceneCamera& sc : cams) {
    const Vec3 o = sc.camera.pose.Center();
    std::string& list = sc.planned ? plan_cams : paper_cams;
    std::string& fr = sc.planned ? plan_frusta : paper_frusta;
    list += Fixed(o.x(), 4) + " " + Fixed(o.y(), 4) + " " + Fixed(o.z(), 4) + " " + sc.name + "\n";
    const Intrinsics& in = sc.camera.intrinsics;
    const double w = in.width_px - 0.5, h = in.height_px - 0.5;  // pixel centres are integers
    const std::array<Vec2, 4> corners = {Vec2(-0.5, -0.5), Vec2(w, -0.5), Vec2(w, h), Vec2(-0.5, h)};
    std::array<Vec3, 4> far{};
    for (size_t i = 0; i < 4; ++i) {
      const Vec3 ray((corners[i].x() - in.cx_px) / in.fx_px, (corners[i].y() - in.cy_px) / in.fy_px,
                     1.0);
      far[i] = sc.camera.pose.WorldFromCam(ray);  // 1 m in front of the camera
    }
    auto point = [&](const Vec3& p) {
      return Fixed(p.x(), 4) + " " + Fixed(p.y(), 4) + " " + Fixed(p.z(), 4) + "\n";
    };
    for (size_t i = 0; i < 4; ++i) fr += point(o) + point(far[i]) + "\n";
    for (size_t i = 0; i <= 4; ++i) fr += point(far[i % 4]);
    fr += "\n";
  }
  out.WriteText("scene-paper-cameras.dat", paper_cams);
  out.WriteText("scene-planned-cameras.dat", plan_cams);
  out.WriteText("scene-paper-frusta.dat", paper_frusta);
  out.WriteText("scene-planned-frusta.dat", plan_frusta);
  std::string boxes = "# keep-out box edges\n";
  for (const KeepOutBox& k : study.planner.keep_out) {
    const Vec3 a = k.min_m, b = k.max_m;
    boxes += Fixed(a.x(), 4) + " " + Fixed(a.y(), 4) + " " + Fixed(a.z(), 4) + "\n" +
             Fixed(b.x(), 4) + " " + Fixed(a.y(), 4) + " " + Fixed(a.z(), 4) + "\n" +
             Fixed(b.x(), 4) + " " + Fixed(b.y(), 4) + " " + Fixed(a.z(), 4) + "\n" +
             Fixed(a.x(), 4) + " " + Fixed(b.y(), 4) + " " + Fixed(a.z(), 4) + "\n" +
             Fixed(a.x(), 4) + " " + Fixed(a.y(), 4) + " " + Fixed(a.z(), 4) + "\n\n";
  }
  out.WriteText("scene-keep-out.dat", boxes);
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

  std::string md = "## The planner's answer for the paper's scene\n\n";
  md += "`throwcam plan studies/paper/scene.yaml --cameras 3 --aim free --strategy greedy "
        "--global-evaluations 1500 --local-evaluations 600` (the quick-start command): " +
        std::to_string(s["evaluations"].get<long>()) + " evaluations, analytic total error " +
        Fixed(s["total_error_mm"].get<double>(), 2) + " mm. Checked through the image pipeline "
        "on " + std::to_string(v["throws"].get<int>()) + " fresh throws: " +
        Fixed(v["measured_total_error_mm"].get<double>(), 2) + " mm measured against " +
        Fixed(v["predicted_total_error_mm"].get<double>(), 2) + " mm predicted, " +
        std::to_string(v["measured_lost_frames"].get<long>()) +
        " lost frames. The paper's best set, C1 + C3 + C4, is in Table 4.\n\n";
  md += t.Markdown() + "\n![scene from above](plan/scene-top.png)\n\n"
        "![scene from the side](plan/scene-side.png)\n";
  return md;
}

// ---------------------------------------------------------------------------------------------
// Drag sensitivity: the paper's C_d = 0.35 against 0.5-0.55 measured for tennis balls.
std::string Drag(const Context& c, const OutputDir& out) {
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
    const fs::path sim = out.File("simulate-" + cd), grid = out.File("grid-" + cd);
    RunSimulate(Quiet(c, file, sim));
    GridArgs g;
    g.threads = c.threads;
    RunGrid(Quiet(c, file, grid), g);
    if (cd == "0.35") CopyResolved(out, sim);
    const CsvTable catches = CsvTable::Read(sim / "catch.csv");
    const CsvTable traj = CsvTable::Read(sim / "trajectory.csv");
    double t_ms = 0;
    Vec3 p = Vec3::Zero();
    for (size_t r = 0; r < catches.rows(); ++r) {
      t_ms += 1000.0 * catches.Number(r, catches.Column("t_s"));
      p += Vec3(catches.Number(r, catches.Column("x_m")), catches.Number(r, catches.Column("y_m")),
                catches.Number(r, catches.Column("z_m")));
    }
    const double n = static_cast<double>(catches.rows());
    t_ms /= n;
    p *= 1000.0 / n;
    if (cd == "0.35") z_paper = p.z();
    long frames0 = 0;
    for (size_t r = 0; r < traj.rows(); ++r)
      if (traj.Integer(r, traj.Column("throw")) == 0) ++frames0;
    const CsvTable best = CsvTable::Read(grid / "best.csv");
    std::vector<std::string> subs, subs_csv;
    std::string joined;
    for (size_t s = 0; s < 4; ++s) {
      const std::array<long, 3> q = {static_cast<long>(best.Integer(s, best.Column("x_mm"))),
                                     static_cast<long>(best.Integer(s, best.Column("y_mm"))),
                                     static_cast<long>(best.Integer(s, best.Column("z_mm")))};
      joined += (s ? " " : "") + Mm(q);
      subs_csv.push_back(std::to_string(q[0]) + " " + std::to_string(q[1]) + " " +
                         std::to_string(q[2]));
    }
    const nlohmann::json gs = ReadJson(grid / "summary.json");
    const std::array<long, 3> pm = {std::lround(p.x()), std::lround(p.y()), std::lround(p.z())};
    t.Row({cd, Fixed(t_ms, 1), Mm(pm), Fixed(z_paper - p.z(), 1), std::to_string(frames0), joined,
           Fixed(gs["total_error_mm"].get<double>(), 2)},
          {cd, Fixed(t_ms, 3), Fixed(p.x(), 2), Fixed(p.y(), 2), Fixed(p.z(), 2),
           Fixed(z_paper - p.z(), 2), std::to_string(frames0), subs_csv[0], subs_csv[1],
           subs_csv[2], subs_csv[3], Fixed(gs["total_error_mm"].get<double>(), 3)});
    fs::remove(sim / "trajectory.csv");  // large, regenerated by `throwcam simulate`
  }
  out.WriteText("drag.csv", t.Csv());
  std::string md = "## Drag sensitivity\n\n";
  md += "The paper flies its ball with C_d = 0.35; free-flight measurements of tennis balls give "
        "0.5-0.55. Same launch (`studies/paper/scene.yaml`, 50 throws), three drag "
        "coefficients: where the ball crosses the catch plane, and the paper's grid search "
        "(Table 3) rerun.\n\n";
  return md + t.Markdown();
}

// ---------------------------------------------------------------------------------------------
// Catch-point prediction: the paper's Table 5 and Fig. 24, in the paper's regime and a
// realistic one.
std::string Prediction(const Context& c, const OutputDir& out) {
  Table t({"Regime", "Model", "final-point RMSE (mm)", "final-point MAE (mm)",
           "5-frame RMSE (mm)", "5-frame MAE (mm)", "95th pct. final RMSE (mm)",
           "latency (ms)"},
          {"regime", "model", "test_throws", "final_rmse_mm", "final_mae_mm", "rmse_mm", "mae_mm",
           "final_rmse_p95_mm"});
  std::string fig24 = "# regime model test_throws final_rmse_mm final_mae_mm rmse_mm mae_mm\n";
  std::string notes;
  std::map<std::string, std::map<std::string, double>> final_rmse;  // regime -> model -> mm
  bool first = true;
  for (const std::string regime : {"paper", "realistic"}) {
    const std::string file = "prediction-" + regime + ".yaml";
    Say(c, "prediction (" + regime + "): dataset, training, evaluation");
    DatasetArgs d;
    d.threads = c.threads;
    const fs::path ds = out.File("dataset-" + regime), tr = out.File("train-" + regime),
                   ev = out.File("evaluate-" + regime);
    RunDataset(Quiet(c, file, ds), d);
    TrainArgs ta;
    ta.dataset = ds.string();
    RunTrain(Quiet(c, file, tr), ta);
    EvaluateArgs ea;
    ea.dataset = ds.string();
    ea.model = tr.string();
    RunEvaluate(Quiet(c, file, ev), ea);
    if (first) CopyResolved(out, ds);
    first = false;
    const nlohmann::json es = ReadJson(ev / "summary.json");
    const nlohmann::json ts = ReadJson(tr / "summary.json");
    const nlohmann::json dj = ReadJson(ds / "summary.json");
    const CsvTable m = CsvTable::Read(ev / "metrics.csv");
    int largest = 0;
    for (size_t r = 0; r < m.rows(); ++r)
      largest = std::max(largest, static_cast<int>(m.Integer(r, m.Column("test_throws"))));
    for (size_t r = 0; r < m.rows(); ++r) {
      const std::string model = m.Text(r, 0);
      const long n = static_cast<long>(m.Integer(r, 1));
      fig24 += regime + " " + model + " " + std::to_string(n) + " " +
               m.Text(r, m.Column("final_rmse_mm")) + " " + m.Text(r, m.Column("final_mae_mm")) +
               " " + m.Text(r, m.Column("rmse_mm")) + " " + m.Text(r, m.Column("mae_mm")) + "\n";
      if (n != largest) continue;
      const double latency = es["models"][model]["latency_ms"].get<double>();
      final_rmse[regime][model] = m.Number(r, m.Column("final_rmse_mm"));
      t.Row({regime, model, Fixed(m.Number(r, m.Column("final_rmse_mm")), 2),
             Fixed(m.Number(r, m.Column("final_mae_mm")), 2),
             Fixed(m.Number(r, m.Column("rmse_mm")), 2), Fixed(m.Number(r, m.Column("mae_mm")), 2),
             Fixed(m.Number(r, m.Column("final_rmse_p95_mm")), 2), Fixed(latency, 3)},
            {regime, model, std::to_string(n), m.Text(r, m.Column("final_rmse_mm")),
             m.Text(r, m.Column("final_mae_mm")), m.Text(r, m.Column("rmse_mm")),
             m.Text(r, m.Column("mae_mm")), m.Text(r, m.Column("final_rmse_p95_mm"))});
    }
    notes += "- " + regime + ": " + std::to_string(dj["train_throws"].get<long>()) +
             " training + " + std::to_string(dj["validation_throws"].get<long>()) +
             " validation throws, " + std::to_string(dj["test_throws"].get<long>()) +
             " test throws observed by " + Cameras(dj["cameras"]) + " through the " +
             dj["sensor"].get<std::string>() + " pipeline (mean error of the observed frames " +
             Fixed(dj["observed_mean_error_mm"].get<double>(), 2) + " mm; " +
             std::to_string(dj["excluded_lost_frames"].get<int>()) +
             " throws excluded for lost frames). Bi-LSTM: " +
             std::to_string(ts["epochs"].get<long>()) + " epochs, best validation RMSE " +
             Fixed(ts["best_validation_rmse_mm"].get<double>(), 2) + " mm at epoch " +
             std::to_string(ts["best_epoch"].get<int>()) + ".\n";
    fs::remove(ds / "dataset.csv");  // large, regenerated by `throwcam dataset`
  }
  out.WriteText("table5.csv", t.Csv());
  out.WriteText("fig24.dat", fig24);
  std::string plot =
      "set title 'Final catch-point RMSE (Eq. 4.3) by test set (the paper''s Fig. 24)'\n"
      "set xlabel 'test throws'\nset ylabel 'final-point RMSE (mm, log scale)'\n"
      "set logscale xy\nset xrange [80:1250]\nset xtics (100, 200, 500, 1000)\n"
      "set key outside right top\nplot ";
  const std::vector<std::string> models = {"bilstm", "physics", "parabola", "knn", "mean"};
  const std::map<std::string, std::string> colour = {{"bilstm", "#7b2cbf"},
                                                      {"physics", "#2a9d8f"},
                                                      {"parabola", "#e76f51"},
                                                      {"knn", "#264653"},
                                                      {"mean", "#8d99ae"}};
  bool any = false;
  for (const std::string regime : {"paper", "realistic"}) {
    for (const std::string& model : models) {
      plot += std::string(any ? ", " : "") + "'fig24.dat' using ($1 eq '" + regime + "' && $2 eq '" +
              model + "' ? $3 : NaN):4 with linespoints lw 2 lc rgb '" + colour.at(model) + "' " +
              (regime == std::string("paper") ? "dt 1 pt 7" : "dt 2 pt 6") + " title '" + model + ", " +
              regime + "'";
      any = true;
    }
  }
  // gnuplot compares strings with eq on string columns: use strcol.
  for (size_t at; (at = plot.find("$1 eq")) != std::string::npos;) plot.replace(at, 5, "strcol(1) eq");
  for (size_t at; (at = plot.find("$2 eq")) != std::string::npos;) plot.replace(at, 5, "strcol(2) eq");
  Plot(out, "fig24", plot + "\n");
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
  md += "\n![Fig. 24](prediction/fig24.png)\n";
  return md;
}

std::string SourceCommit() {
  FILE* p = popen("git log -1 --format=%H -- . ':(exclude)results' 2>/dev/null", "r");
  if (!p) return "unknown";
  char buffer[128] = {};
  std::string s = std::fgets(buffer, sizeof(buffer), p) ? buffer : "";
  pclose(p);
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  return s.empty() ? "unknown" : s;
}

}  // namespace

int RunReport(const ReportArgs& report) {
  Context c;
  c.studies = report.studies;
  c.threads = report.threads;
  c.quiet = report.quiet;
  if (!fs::is_regular_file(c.studies / "scene.yaml")) {
    throw InputError(SourceLocation{"--studies", 0, 0},
                     "no scene.yaml in '" + c.studies.string() +
                         "': run from the repository root or give the paper's studies folder");
  }
  std::vector<std::string> wanted;
  if (report.only.empty()) {
    wanted = report.fast ? std::vector<std::string>(kFastSections.begin(), kFastSections.end())
                         : kSections;
  } else {
    std::stringstream list(report.only);
    for (std::string s; std::getline(list, s, ',');) {
      if (std::find(kSections.begin(), kSections.end(), s) == kSections.end()) {
        throw InputError(SourceLocation{"--only", 0, 0},
                         "unknown section '" + s +
                             "' (table3, table4, plan, drag, prediction)");
      }
      wanted.push_back(s);
    }
  }
  const fs::path results = report.out.empty() ? fs::path("results") : fs::path(report.out);
  fs::create_directories(results);
  for (const std::string& section : kSections) {
    if (std::find(wanted.begin(), wanted.end(), section) == wanted.end()) continue;
    OutputDir out(results / section);
    std::string md;
    if (section == "table3") md = Table3(c, out);
    if (section == "table4") md = Table4(c, out);
    if (section == "plan") md = Plan(c, out);
    if (section == "drag") md = Drag(c, out);
    if (section == "prediction") md = Prediction(c, out);
    out.WriteText(section + ".md", md);
    out.Commit();
    Say(c, "wrote " + (results / section).string());
  }
  // The index: every section present, in order.
  std::string index =
      "# Results\n\nGenerated by `throwcam report` from the study files in `studies/paper/` "
      "(never edited by hand). Source commit: `" + SourceCommit() +
      "` (the last commit outside results/). Each section's folder holds its tables as CSV, "
      "the resolved study, the runs behind it (summary.json, study.resolved.yaml) and its "
      "figures with their gnuplot scripts and data.\n\n";
  for (const std::string& section : kSections) {
    std::ifstream in(results / section / (section + ".md"));
    if (!in) continue;
    std::stringstream text;
    text << in.rdbuf();
    index += text.str() + "\n";
  }
  const fs::path tmp = results / ".README.md.tmp";
  {
    std::ofstream o(tmp);
    o << index;
  }
  fs::rename(tmp, results / "README.md");
  if (!report.quiet) std::cout << "wrote " << (results / "README.md").string() << "\n";
  return 0;
}

}  // namespace throwcam
