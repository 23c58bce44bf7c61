// throwcam network: which cameras to buy, how many and where, for every lane of the plant: the
// cheapest network that meets a target, or the most accurate within a budget, the front of
// cost against error, a bill of materials and the mounting positions, validated lane by lane.
#include <cmath>
#include <iostream>
#include <limits>
#include <map>

#include "app/commands.h"
#include "studies/csv_writer.h"
#include "studies/plan_file.h"
#include "studies/yaml_archive.h"
#include "workflows/network.h"

namespace throwcam {
namespace {

// A network written but not validated on every lane, or no network meeting the target (the
// front written all the same): neither success (0) nor bad input (2).
constexpr int kExitNotValidated = 3;

struct NetworkArgs {
  StudyArgs study;
  NetworkPlanOptions options;
  bool no_view = false;
};

}  // namespace

void WriteNetworkView(OutputDir& out, const Study& study, const NetworkPlan& plan, bool images,
                      const ProgressFn& progress) {
  if (plan.placed.empty()) return;
  SceneViewOptions options;
  const Study with = NetworkViewStudy(study, plan, &options.networks);
  options.progress = progress;
  options.images = images;
  options.image_networks = 1;  // the chosen's (or the first placed)
  const SceneView view = BuildSceneView(with, options);
  OutputDir folder(out.Path("view/"));
  WriteView(folder, with, view, nlohmann::json(), "", nlohmann::json());
  folder.Commit();
}

namespace {

// One placed network's bill of materials: per body+lens the count, then the hosts.
struct BomLine {
  std::string item, kind, model, source;
  int count = 0;
  double unit = 0.0;
};

std::vector<BomLine> Bom(const NetworkPlan& plan, const PlacedNetwork& n) {
  const HardwareCatalogue& c = plan.catalogue;
  std::vector<BomLine> lines;
  auto add = [&](const std::string& item, const std::string& kind, const std::string& model,
                 const std::string& source, double unit) {
    for (BomLine& l : lines) {
      if (l.item == item) {
        ++l.count;
        return;
      }
    }
    lines.push_back({item, kind, model, source, 1, unit});
  };
  std::vector<HardwareOption> bought;
  for (int o : n.point.options) {
    const HardwareOption& option = plan.search.options[static_cast<size_t>(o)];
    bought.push_back(option);
    const CameraBody& body = c.bodies[static_cast<size_t>(option.body)];
    const Lens& lens = c.lenses[static_cast<size_t>(option.lens)];
    add(body.name, "body", body.model, body.source, body.price);
    add(lens.name, "lens", lens.model, lens.source, lens.price);
    if (c.per_camera_cost > 0) add("mount-and-cabling", "mount", "mount, bracket, cabling", "", c.per_camera_cost);
  }
  for (const HostCount& h : HostsFor(c, bought)) {
    const HostInterface* i = c.Interface(h.interface);
    for (int k = 0; k < h.hosts; ++k) add("host-" + i->name, "host", i->host, i->source, i->price);
  }
  return lines;
}

std::string BomCsv(const NetworkPlan& plan, const PlacedNetwork& n) {
  CsvWriter csv("item,kind,model,count,unit_price,total_price,currency,source");
  for (const BomLine& l : Bom(plan, n)) {
    csv.Text(l.item).Text(l.kind).Text(l.model).Int(l.count).Fixed(l.unit, 2);
    csv.Fixed(l.unit * l.count, 2).Text(plan.catalogue.currency).Text(l.source).EndRow();
  }
  return csv.str();
}

std::string Joined(const std::vector<std::string>& items, const char* sep) {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : sep) + s;
  return out;
}

std::string MountsCsv(const NetworkPlan& plan, const PlacedNetwork& n) {
  CsvWriter csv("camera,body,lens,x_m,y_m,z_m,yaw_deg,pitch_deg,serves");
  for (size_t i = 0; i < n.cameras.size(); ++i) {
    const HardwareOption& o = plan.search.options[static_cast<size_t>(n.point.options[i])];
    const CameraSpec& s = n.cameras[i];
    csv.Text(s.name).Text(plan.catalogue.bodies[static_cast<size_t>(o.body)].name);
    csv.Text(plan.catalogue.lenses[static_cast<size_t>(o.lens)].name);
    for (int k = 0; k < 3; ++k) csv.Fixed(s.position_m[k], 4);
    csv.Fixed(*s.yaw_deg, 3).Fixed(*s.pitch_deg, 3).Text(Joined(n.serves[i], ";")).EndRow();
  }
  return csv.str();
}

// network.yaml: the chosen cameras and their hardware's tolerances.
struct NetworkFragment {
  std::vector<CameraSpec> cameras;
  std::vector<CameraToleranceOverride> overrides;
  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("cameras", cameras, Spec(), "the network's cameras");
    a.Field("rig_cameras", overrides, Spec(), "their hardware's tolerances (rig.cameras)");
  }
};

std::string OptionsText(const NetworkPlan& plan, const NetworkPoint& p) {
  std::map<std::string, int> count;
  for (int o : p.options) ++count[plan.search.options[static_cast<size_t>(o)].key];
  std::string out;
  for (const auto& [key, k] : count) out += (out.empty() ? "" : " ") + std::to_string(k) + "x " + key;
  return out;
}

}  // namespace

std::string BomMarkdown(const NetworkPlan& plan, const PlacedNetwork& n) {
  const std::string& cur = plan.catalogue.currency;
  std::string md = "| Item | Model | Count | Unit (" + cur + ") | Total (" + cur + ") |\n|---|---|---:|---:|---:|\n";
  double total = 0.0;
  for (const BomLine& l : Bom(plan, n)) {
    md += Format("| `%s` | %s | %d | %.2f | %.2f |\n", l.item.c_str(), l.model.c_str(), l.count,
                 l.unit, l.unit * l.count);
    total += l.unit * l.count;
  }
  md += Format("| **total** | | | | **%.2f** |\n", total);
  return md;
}

void WriteNetwork(OutputDir& out, const Study& study, const NetworkPlan& plan) {
  const NetworkSearchResult& s = plan.search;
  // Every network the search visited, and which of them are the front.
  std::vector<char> on_front(s.visited.size(), 0);
  for (size_t i : s.front) on_front[i] = 1;
  std::string header = "network,how,cameras,price,error_mm,lost_frames,meets_target,on_front";
  for (const Lane& l : plan.lanes) header += ",lane_" + l.name + "_mm";
  header += ",hardware";
  CsvWriter visited(header);
  for (size_t i = 0; i < s.visited.size(); ++i) {
    const NetworkPoint& p = s.visited[i];
    visited.Int(static_cast<long long>(i)).Text(p.how).Int(static_cast<long long>(p.options.size()));
    visited.Fixed(p.price, 2).Fixed(p.error_mm, 4).Fixed(p.lost_frames, 4);
    visited.Int(p.meets_target ? 1 : 0).Int(on_front[i]);
    for (double e : p.lane_mm) visited.Fixed(e, 4);
    visited.Text(OptionsText(plan, p)).EndRow();
  }
  out.WriteText("visited.csv", visited.str());
  // The front, each validated point with its lanes' measured errors.
  std::string front_header = "point,role,cameras,price,error_mm,validated";
  for (const Lane& l : plan.lanes) {
    front_header += ",lane_" + l.name + "_predicted_mm,lane_" + l.name + "_measured_mm,lane_" +
                    l.name + "_lost_frames";
  }
  front_header += ",hardware";
  CsvWriter pareto(front_header);
  for (size_t i = 0; i < plan.placed.size(); ++i) {
    const PlacedNetwork& n = plan.placed[i];
    pareto.Int(static_cast<long long>(i)).Text(n.role).Int(static_cast<long long>(n.cameras.size()));
    pareto.Fixed(n.point.price, 2).Fixed(n.point.error_mm, 4).Int(n.validated ? 1 : 0);
    for (size_t l = 0; l < plan.lanes.size(); ++l) {
      if (l < n.lanes.size()) {
        const PlanValidation& v = n.lanes[l].validation;
        pareto.Fixed(v.predicted_error_mm, 4).Fixed(v.measured_error_mm, 4).Int(v.measured_lost_frames);
      } else {
        pareto.Fixed(n.point.lane_mm[l], 4).Text("").Text("");
      }
    }
    pareto.Text(OptionsText(plan, n.point)).EndRow();
  }
  out.WriteText("pareto.csv", pareto.str());
  CsvWriter refused("option,why");
  for (const auto& [key, why] : plan.refused) refused.Text(key).Text(why).EndRow();
  out.WriteText("refused.csv", refused.str());

  nlohmann::json summary;
  summary["command"] = "network";
  summary["study"] = study.name;
  summary["currency"] = plan.catalogue.currency;
  summary["price_date"] = plan.catalogue.price_date;
  summary["options"] = s.options.size();
  summary["refused_options"] = plan.refused.size();
  summary["searches"] = s.searches;
  summary["evaluations"] = s.evaluations;
  summary["search_wall_s"] = s.wall_s;
  summary["visited"] = s.visited.size();
  summary["front"] = s.front.size();
  summary["aim"] = ToString(plan.aim);
  summary["combine"] = ToString(study.network.combine);
  nlohmann::json lanes = nlohmann::json::array();
  for (size_t l = 0; l < plan.lanes.size(); ++l) {
    const Lane& lane = plan.lanes[l];
    lanes.push_back({{"name", lane.name},
                     {"origin_m", JsonVec(lane.frame.origin_m)},
                     {"heading_deg", lane.frame.heading_deg},
                     {"target_mm", std::isfinite(plan.lane_targets_mm[l])
                                       ? nlohmann::json(plan.lane_targets_mm[l])
                                       : nlohmann::json(nullptr)}});
  }
  summary["lanes"] = lanes;
  nlohmann::json placed = nlohmann::json::array();
  for (const PlacedNetwork& n : plan.placed) {
    nlohmann::json j = {{"role", n.role},
                        {"price", n.point.price},
                        {"error_mm", n.point.error_mm},
                        {"lane_error_mm", n.point.lane_mm},
                        {"validated", n.validated},
                        {"hardware", OptionsText(plan, n.point)}};
    nlohmann::json checks = nlohmann::json::array();
    for (const LaneCheck& c : n.lanes) {
      checks.push_back({{"lane", c.lane},
                        {"frames", c.frames},
                        {"throws", c.validation.throws},
                        {"first_throw", c.validation.first_throw},
                        {"predicted_error_mm", c.validation.predicted_error_mm},
                        {"measured_error_mm", c.validation.measured_error_mm},
                        {"ratio", c.validation.Ratio()},
                        {"measured_lost_frames", c.validation.measured_lost_frames},
                        {"validated", c.validated}});
    }
    j["lanes"] = checks;
    nlohmann::json cameras = nlohmann::json::array();
    for (size_t i = 0; i < n.cameras.size(); ++i) {
      cameras.push_back({{"name", n.cameras[i].name},
                         {"hardware", n.option_keys[i]},
                         {"position_m", JsonVec(n.cameras[i].position_m)},
                         {"yaw_deg", *n.cameras[i].yaw_deg},
                         {"pitch_deg", *n.cameras[i].pitch_deg},
                         {"serves", n.serves[i]}});
    }
    j["cameras"] = cameras;
    placed.push_back(j);
  }
  summary["networks"] = placed;
  if (plan.chosen) {
    const PlacedNetwork& n = plan.placed[*plan.chosen];
    summary["chosen"] = *plan.chosen;
    out.WriteText("bom.csv", BomCsv(plan, n));
    out.WriteText("mounts.csv", MountsCsv(plan, n));
    const Study network = NetworkStudy(study, plan, n);
    NetworkFragment fragment{network.cameras, {}};
    for (const CameraToleranceOverride& o : network.rig.cameras) {
      for (const CameraSpec& c : network.cameras) {
        if (c.name == o.name) fragment.overrides.push_back(o);
      }
    }
    out.WriteText("network.yaml",
                  "# The network chosen by throwcam network: paste 'cameras' into a study and\n"
                  "# 'rig_cameras' into its rig section as 'cameras'.\n" +
                      YamlWriter::Write(fragment));
    // And the whole study with it: for export (ROS 2), view, observe.
    Study with = network;
    with.network.catalogue = "catalogue.yaml";
    with.network.prices.clear();
    out.WriteText("network-study.yaml", ResolvedStudyYaml(with));
  }
  // The catalogue as it was priced, beside the resolved study that names it.
  HardwareCatalogue priced = plan.catalogue;
  out.WriteText("catalogue.yaml", "# The hardware catalogue as throwcam network priced it.\n" +
                                      YamlWriter::Write(priced));
  Study resolved = study;
  resolved.network.catalogue = "catalogue.yaml";
  resolved.network.prices.clear();  // in catalogue.yaml
  WriteStandardFiles(out, resolved, summary);
}

namespace {

void PrintNetwork(const NetworkPlan& plan) {
  const NetworkSearchResult& s = plan.search;
  std::cout << Format("%zu camera options (%zu refused: refused.csv), %d pose searches, %d "
                      "evaluations in %.1f s; %zu networks visited, %zu on the front\n",
                      s.options.size(), plan.refused.size(), s.searches, s.evaluations, s.wall_s,
                      s.visited.size(), s.front.size());
  const std::string& cur = plan.catalogue.currency;
  for (size_t i = 0; i < plan.placed.size(); ++i) {
    const PlacedNetwork& n = plan.placed[i];
    std::string lanes;
    for (const LaneCheck& c : n.lanes) {
      const double frames = std::max(1, c.frames);
      lanes += Format("%s%s %.3f/%.3f mm%s", lanes.empty() ? "" : ", ", c.lane.c_str(),
                      c.validation.measured_error_mm / frames, c.validation.predicted_error_mm / frames,
                      c.validation.measured_lost_frames ? " LOST" : "");
    }
    std::cout << Format("%s %-6s %8.0f %s  %.3f mm  %s%s%s\n", plan.chosen && *plan.chosen == i ? "*" : " ",
                        n.role.c_str(), n.point.price, cur.c_str(), n.point.error_mm,
                        OptionsText(plan, n.point).c_str(),
                        lanes.empty() ? "" : ("  [per frame, measured/predicted: " + lanes + "]").c_str(),
                        n.lanes.empty() ? "" : (n.validated ? " validates" : " does not validate"));
  }
  if (!plan.chosen) return;
  const PlacedNetwork& n = plan.placed[*plan.chosen];
  std::cout << "bill of materials:\n";
  double total = 0.0;
  for (const BomLine& l : Bom(plan, n)) {
    std::cout << Format("  %2d x %-42s %8.2f %s  %9.2f %s\n", l.count, l.model.c_str(), l.unit,
                        cur.c_str(), l.unit * l.count, cur.c_str());
    total += l.unit * l.count;
  }
  std::cout << Format("  total %57.2f %s (list prices of %s)\n", total, cur.c_str(),
                      plan.catalogue.price_date.c_str());
  for (size_t i = 0; i < n.cameras.size(); ++i) {
    const CameraSpec& c = n.cameras[i];
    std::cout << Format("  %s %s at (%.3f, %.3f, %.3f) m, yaw %.1f deg, pitch %.1f deg, serves %s\n",
                        c.name.c_str(), n.option_keys[i].c_str(), c.position_m.x(), c.position_m.y(),
                        c.position_m.z(), *c.yaw_deg, *c.pitch_deg,
                        n.serves[i].empty() ? "no lane" : Joined(n.serves[i], ", ").c_str());
  }
}

int Run(const NetworkArgs& a) {
  CommandRun run(a.study, "network");
  NetworkPlanOptions options = a.options;
  options.progress = run.progress();
  const NetworkPlan plan = PlanNetwork(run.study(), options);
  WriteNetwork(run.out(), run.study(), plan);
  if (!a.no_view) WriteNetworkView(run.out(), run.study(), plan, true, options.progress);
  run.Commit();
  if (!run.quiet()) PrintNetwork(plan);
  run.SayWrote();
  if (!plan.unmet.empty()) {
    std::cerr << "network: " << plan.unmet << " (the front as it stands: pareto.csv, visited.csv)\n";
    return kExitNotValidated;
  }
  if (plan.chosen && !plan.placed[*plan.chosen].validated) {
    std::cerr << "network: the chosen network does not validate on every lane (measured/"
                 "predicted must be "
              << Format("%.2f-%.2f", kValidRatioLo, kValidRatioHi)
              << " with no lost frame): see pareto.csv\n";
    return kExitNotValidated;
  }
  return 0;
}

}  // namespace

Command NetworkCommand() {
  return {"network",
          "choose, price and place a whole camera network from a hardware catalogue for every "
          "lane of the plant",
          [](CLI::App& cmd) -> RunFn {
            auto a = std::make_shared<NetworkArgs>();
            NetworkPlanOptions& o = a->options;
            AddStudyArgs(cmd, a->study);
            cmd.add_option_function<double>(
                   "--target-mm", [&o](double v) { o.target_mm = v; },
                   "the cheapest network whose every lane's total trajectory error is at most "
                   "this (default: the study's network.target_mm)")
                ->check(CLI::PositiveNumber);
            cmd.add_option_function<double>(
                   "--budget", [&o](double v) { o.budget = v; },
                   "the most accurate network that costs at most this (default: the study's "
                   "network.budget)")
                ->check(CLI::PositiveNumber);
            cmd.add_option("--max-cameras", o.max_cameras,
                           "cameras in a network at most (default: the study's network.max_cameras)")
                ->check(CLI::Range(1, 32));
            cmd.add_option("--validate-points", o.validate_points,
                           "front points validated through the image pipeline (default: the "
                           "study's network.validate_points)")
                ->check(CLI::Range(0, 100));
            cmd.add_option("--validate-throws", o.validate_throws,
                           "fresh throws per lane and network for the image-pipeline check (0: none)")
                ->check(CLI::Range(0, 100000))
                ->capture_default_str();
            cmd.add_option("--validate-rigs", o.validate_rigs,
                           "true rigs each validation's throws are split among")
                ->check(CLI::Range(1, 100000));
            cmd.add_option("--global-evaluations", o.global_evaluations,
                           "budget of each pose search's global stage")
                ->check(CLI::Range(10, 10000000))
                ->capture_default_str();
            cmd.add_option("--local-evaluations", o.local_evaluations,
                           "budget of each local polish")
                ->check(CLI::Range(0, 10000000))
                ->capture_default_str();
            cmd.add_option("--lane", o.lanes,
                           "plan for this lane of the study only (repeatable): a lane's own "
                           "cheapest network, to compare with the shared one");
            cmd.add_flag("--exhaustive", o.exhaustive,
                         "place every multiset of catalogue cameras up to --max-cameras instead "
                         "of the greedy search (a reference for small catalogues: it grows as "
                         "(options + cameras choose cameras))");
            cmd.add_option("--hardware", o.hardware,
                           "place and validate exactly these cameras (body+lens keys of the "
                           "catalogue, in order) instead of searching");
            cmd.add_flag("--no-view", a->no_view,
                         "skip view/, the 3-D page of the placed networks");
            AddThreads(cmd, o.threads);
            return [a] { return Run(*a); };
          }};
}

}  // namespace throwcam
