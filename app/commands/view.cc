// throwcam view: the study's scene as one 3-D page (view.html) that opens from file:// with no
// network: the plant, the flight and its spread, the catch plane, the study's and a plan's
// cameras with their frusta, per frame who sees the ball, and each camera's rendered image.
// The page's script and three.js are built into the executable (app/view/, view_assets.cc).
#include <fstream>
#include <iostream>

#include "app/commands.h"
#include "app/view/view_assets.h"
#include "studies/image_codecs.h"
#include "studies/plan_file.h"
#include "studies/text_file.h"

namespace throwcam {
namespace {

struct ViewArgs {
  StudyArgs study;
  std::string plan;
  std::string observe;
  std::string calibration;
  int frame = -1;
  int cloud_throws = 100;
};

nlohmann::json Optional(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

nlohmann::json SurfaceJson(const SceneSurface& s) {
  nlohmann::json xyz = nlohmann::json::array();
  // Millimetres are all the page needs: 0.1 mm keeps the file small.
  for (float v : s.xyz) xyz.push_back(std::round(static_cast<double>(v) * 1e4) / 1e4);
  return {{"name", s.name},
          {"kind", s.kind},
          {"rgb", s.rgb},
          {"xyz", xyz},
          {"triangles", s.triangles},
          {"center_m", JsonVec(s.center_m)},
          {"source_triangles", s.source_triangles},
          {"simplified", s.simplified}};
}

nlohmann::json CameraJson(const SceneCameraView& c, const std::string& image) {
  nlohmann::json frames = nlohmann::json::array();
  for (const CameraFrameView& f : c.frames) {
    frames.push_back({{"visibility", f.visibility},
                      {"seen", f.seen},
                      {"hidden", f.hidden},
                      {"hidden_by", f.hidden_by},
                      {"detect_probability", f.detect_probability},
                      {"error_mm", Optional(f.error_mm)},
                      {"pixel", f.pixel ? nlohmann::json({f.pixel->x(), f.pixel->y()})
                                        : nlohmann::json(nullptr)},
                      {"radius_px", f.radius_px}});
  }
  nlohmann::json rotation = nlohmann::json::array();
  for (int r = 0; r < 3; ++r) {
    rotation.push_back({c.world_from_camera(r, 0), c.world_from_camera(r, 1), c.world_from_camera(r, 2)});
  }
  nlohmann::json corners = nlohmann::json::array();
  for (const Vec3& ray : c.corner_rays) corners.push_back(JsonVec(ray));
  nlohmann::json out = {{"name", c.name},
          {"group", c.group},
          {"network", c.network.empty() ? nlohmann::json(nullptr) : nlohmann::json(c.network)},
          {"position_m", JsonVec(c.position_m)},
          {"world_from_camera", rotation},
          {"yaw_deg", c.yaw_deg},
          {"pitch_deg", c.pitch_deg},
          {"roll_deg", c.roll_deg},
          {"sensor",
           {{"width_px", c.width_px}, {"height_px", c.height_px}, {"fx_px", c.fx_px},
            {"fy_px", c.fy_px}, {"cx_px", c.cx_px}, {"cy_px", c.cy_px}}},
          {"corner_rays", corners},
          {"image", image.empty() ? nlohmann::json(nullptr) : nlohmann::json(image)},
          {"frames", frames}};
  if (c.budget) out["error_budget"] = BudgetJson(*c.budget, false);
  return out;
}

nlohmann::json SetJson(const SceneSet& s) {
  nlohmann::json frames = nlohmann::json::array();
  for (const SetFrameView& f : s.frames) {
    frames.push_back({{"seen_by", f.seen_by},
                      {"error_mm", Optional(f.error_mm)},
                      {"lost_probability", f.lost_probability}});
    if (f.orientation_deg) frames.back()["orientation_deg"] = *f.orientation_deg;
  }
  nlohmann::json out = {{"name", s.name},
                        {"cameras", s.cameras},
                        {"total_error_mm", s.total_error_mm},
                        {"lost_frames", s.lost_frames},
                        {"frames", frames}};
  if (s.budget) out["error_budget"] = BudgetJson(*s.budget, false);
  return out;
}

nlohmann::json Points(const std::vector<Vec3>& points) {
  nlohmann::json out = nlohmann::json::array();
  for (const Vec3& p : points) out.push_back(JsonVec(p));
  return out;
}

// A JSON document inside <script>: "</" would end the element.
std::string ScriptSafe(std::string text) {
  for (size_t at = 0; (at = text.find("</", at)) != std::string::npos; at += 3) {
    text.replace(at, 2, "<\\/");
  }
  return text;
}

std::string HtmlText(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      default: out += c;
    }
  }
  return out;
}

void Replace(std::string& text, const std::string& key, const std::string& value) {
  const size_t at = text.find(key);
  THROWCAM_CHECK(at != std::string::npos, "the page template has no", key);
  text.replace(at, key.size(), value);
}

// What an observe run measured, from its summary.json: shown beside the model's prediction.
nlohmann::json ReadObserved(const std::string& dir, const Study& study) {
  const std::filesystem::path path = std::filesystem::path(dir) / "summary.json";
  const std::string text = ReadTextFile(path, "observe summary", 16u << 20);
  nlohmann::json s;
  try {
    s = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError({path.string(), 0, 0}, std::string("not JSON: ") + e.what());
  }
  auto require = [&](const char* key) -> const nlohmann::json& {
    if (!s.is_object() || !s.contains(key)) {
      throw InputError({path.string(), 0, 0},
                       std::string("no '") + key + "': not the summary.json of throwcam observe");
    }
    return s.at(key);
  };
  if (require("command") != "observe") {
    throw InputError({path.string(), 0, 0}, "the summary of '" +
                                                require("command").get<std::string>() +
                                                "', not of observe");
  }
  if (require("study") != study.name) {
    throw InputError({path.string(), 0, 0}, "observed the study '" +
                                                require("study").get<std::string>() +
                                                "', not '" + study.name + "'");
  }
  const nlohmann::json& per_frame = require("mean_error_mm_per_frame");
  const nlohmann::json& cameras = require("cameras");
  if (!per_frame.is_array() || !cameras.is_array()) {
    throw InputError({path.string(), 0, 0}, "'mean_error_mm_per_frame' and 'cameras' must be lists");
  }
  return {{"folder", dir},
          {"cameras", cameras},
          {"sensor", require("sensor")},
          {"throws", require("throws")},
          {"total_error_mm", require("total_error_mm")},
          {"lost_frames", require("lost_frames")},
          {"mean_error_mm_per_frame", per_frame}};
}

// What calibrate-rig refined, from its summary.json: each camera's values with their sigma
// before (the declared tolerance, as the anchor sees it) and after, by camera name.
nlohmann::json ReadCalibration(const std::string& dir, const Study& study) {
  const std::filesystem::path path = std::filesystem::path(dir) / "summary.json";
  const std::string text = ReadTextFile(path, "calibrate-rig summary", 16u << 20);
  nlohmann::json s;
  try {
    s = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError({path.string(), 0, 0}, std::string("not JSON: ") + e.what());
  }
  const auto bad = [&](const std::string& what) {
    return InputError({path.string(), 0, 0}, what);
  };
  if (!s.is_object() || !s.contains("command") || s["command"] != "calibrate-rig") {
    throw bad("not the summary.json of throwcam calibrate-rig");
  }
  if (!s.contains("study") || s["study"] != study.name) {
    throw bad("calibrated the study '" + s.value("study", std::string("?")) + "', not '" +
              study.name + "'");
  }
  if (!s.contains("cameras") || !s["cameras"].is_array()) throw bad("no 'cameras' list");
  nlohmann::json by_name = nlohmann::json::object();
  for (const nlohmann::json& c : s["cameras"]) {
    if (!c.is_object() || !c.contains("camera") || !c["camera"].is_string() ||
        !c.contains("values") || !c["values"].is_object()) {
      throw bad("a camera without its 'camera' name and 'values'");
    }
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& [name, v] : c["values"].items()) {
      if (!v.is_object() || !v.contains("sigma") || !v["sigma"].is_number() ||
          !v.contains("prior_sigma") || !v["prior_sigma"].is_number() ||
          !v.contains("estimate") || !v["estimate"].is_number()) {
        throw bad("camera " + c["camera"].get<std::string>() + ": value '" + name +
                  "' without its estimate, sigma and prior_sigma");
      }
      rows.push_back({{"value", name},
                      {"estimate", v["estimate"]},
                      {"sigma", v["sigma"]},
                      {"prior_sigma", v["prior_sigma"]},
                      {"determined", v.value("determined", false)}});
    }
    by_name[c["camera"].get<std::string>()] = rows;
  }
  return by_name;
}

void WriteFile(OutputDir& out, const std::string& name, std::string_view bytes) {
  const std::filesystem::path path = out.Path(name);
  std::ofstream file(path, std::ios::binary);
  file.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!file) throw Error("cannot write " + path.string());
}

int Run(const ViewArgs& a) {
  CommandRun run(a.study, "view");
  const Study& study = run.study();
  SceneViewOptions options;
  if (!a.plan.empty()) options.plan = LoadPlanCameras(a.plan, study);
  options.image_frame = a.frame;
  options.cloud_throws = a.cloud_throws;
  options.progress = run.progress();
  nlohmann::json observed;
  if (!a.observe.empty()) observed = ReadObserved(a.observe, study);
  nlohmann::json calibration;
  if (!a.calibration.empty()) calibration = ReadCalibration(a.calibration, study);
  const SceneView view = BuildSceneView(study, options);
  const ViewSummary s = WriteView(run.out(), study, view, observed, a.plan, calibration);
  if (!run.quiet()) {
    for (const SceneSurface& surface : view.surfaces) {
      if (surface.simplified) {
        std::cout << Format("%s (%zu triangles) is drawn as its bounding box\n",
                            surface.name.c_str(), surface.source_triangles);
      }
    }
    std::cout << Format("the scene of %s: %d cameras, %d surfaces, %d frames, %d throws in the "
                        "spread; %.1f MB with its images. Open view.html in a browser.\n",
                        study.name.c_str(), s.cameras, s.surfaces, s.frames,
                        static_cast<int>(view.throws_m.size()), static_cast<double>(s.bytes) / 1e6);
  }
  run.Commit();
  run.SayWrote();
  return 0;
}

}  // namespace

ViewSummary WriteView(OutputDir& out, const Study& study, const SceneView& view,
                      const nlohmann::json& observed, const std::string& plan,
                      const nlohmann::json& calibration) {
  ViewSummary summary;
  out.Folder("images");
  nlohmann::json cameras = nlohmann::json::array();
  for (const SceneCameraView& c : view.cameras) {
    std::string image;
    if (!c.image.empty()) {
      image = "images/" + c.name + ".png";
      const std::filesystem::path path = out.Path(image);
      if (!EncodeImageFile(path.string(), c.image)) throw Error("cannot write " + path.string());
      summary.bytes += static_cast<long>(std::filesystem::file_size(path));
    }
    cameras.push_back(CameraJson(c, image));
    if (calibration.is_object() && calibration.contains(c.name) && c.group == "study") {
      cameras.back()["calibration"] = calibration[c.name];
    }
  }
  nlohmann::json surfaces = nlohmann::json::array();
  for (const SceneSurface& s : view.surfaces) surfaces.push_back(SurfaceJson(s));
  nlohmann::json sets = nlohmann::json::array();
  for (const SceneSet& s : view.sets) sets.push_back(SetJson(s));
  nlohmann::json throws = nlohmann::json::array();
  for (const std::vector<Vec3>& t : view.throws_m) throws.push_back(Points(t));
  nlohmann::json lanes = nlohmann::json::array();
  for (const SceneLane& l : view.lanes) {
    lanes.push_back({{"name", l.name}, {"rgb", l.rgb}, {"curve_m", Points(l.curve_m)}});
  }
  nlohmann::json data = {
      {"study", view.study},
      {"ball", {{"radius_m", view.ball_radius_m}, {"rgb", view.ball_rgb}}},
      {"surfaces", surfaces},
      {"flight",
       {{"t_s", view.frame_t_s},
        {"frames_m", Points(view.frames_m)},
        {"curve_m", Points(view.curve_m)},
        {"throws_m", throws},
        {"catch_plane_y_m", view.catch_plane_y_m},
        {"catch_point_m",
         view.catch_point_m ? JsonVec(*view.catch_point_m) : nlohmann::json(nullptr)}}},
      {"cameras", cameras},
      {"sets", sets},
      {"lanes", lanes},
      {"image_frame", view.image_frame},
      {"observed", observed}};
  if (view.part) {
    const ScenePart& p = *view.part;
    nlohmann::json xyz = nlohmann::json::array();
    for (float v : p.xyz) xyz.push_back(std::round(static_cast<double>(v) * 1e6) / 1e6);
    nlohmann::json orientations = nlohmann::json::array();
    for (const Quat& q : p.orientations) orientations.push_back({q.w(), q.x(), q.y(), q.z()});
    data["part"] = {{"kind", p.kind},
                    {"xyz", xyz},
                    {"triangles", p.triangles},
                    {"triangle_rgb", p.triangle_rgb},
                    {"orientations_wxyz", orientations},
                    {"roll_unobservable", p.roll_unobservable}};
  }
  std::string page(ViewAsset::kHtml);
  Replace(page, "/*@CSS@*/", std::string(ViewAsset::kCss));
  Replace(page, "/*@SCRIPT@*/", std::string(ViewAsset::kScript));
  Replace(page, "@TITLE@", "throwcam view: " + HtmlText(study.name));
  Replace(page, "/*@DATA@*/", ScriptSafe(data.dump()));  // last: the data is the user's text
  out.WriteText("view.html", page);
  out.Folder("three");
  WriteFile(out, "three/three.min.js", ViewAsset::kThree);
  WriteFile(out, "three/OrbitControls.js", ViewAsset::kOrbitControls);
  WriteFile(out, "three/LICENSE", ViewAsset::kThreeLicense);
  summary.bytes += static_cast<long>(page.size() + ViewAsset::kThree.size() +
                                     ViewAsset::kOrbitControls.size() +
                                     ViewAsset::kThreeLicense.size());
  summary.cameras = static_cast<int>(view.cameras.size());
  summary.surfaces = static_cast<int>(view.surfaces.size());
  summary.frames = static_cast<int>(view.frames_m.size());
  nlohmann::json json;
  json["command"] = "view";
  json["study"] = study.name;
  json["plan"] = plan;
  json["cameras"] = summary.cameras;
  json["surfaces"] = summary.surfaces;
  json["frames"] = summary.frames;
  json["image_frame"] = view.image_frame;
  json["bytes"] = summary.bytes;
  WriteStandardFiles(out, study, json);
  return summary;
}

Command ViewCommand() {
  return {"view",
          "write the scene as one 3-D page (view.html): plant, flight, cameras and their "
          "frusta, who sees each frame; opens from file:// in any browser",
          [](CLI::App& cmd) -> RunFn {
            auto a = std::make_shared<ViewArgs>();
            AddStudyArgs(cmd, a->study);
            cmd.add_option("--plan", a->plan,
                           "a plan folder (throwcam plan) or its plan.yaml: its cameras beside "
                           "the study's");
            cmd.add_option("--observe", a->observe,
                           "an observe folder: its measured error per frame beside the "
                           "prediction");
            cmd.add_option("--calibration", a->calibration,
                           "a calibrate-rig folder: each camera's sigma before and after");
            cmd.add_option("--frame", a->frame,
                           "the frame each camera's image shows (default: the middle one)")
                ->check(CLI::NonNegativeNumber);
            cmd.add_option("--cloud-throws", a->cloud_throws,
                           "of the study's throws, how many draw the spread")
                ->check(CLI::Range(0, 1000))
                ->capture_default_str();
            return [a] { return Run(*a); };
          }};
}

}  // namespace throwcam
