// throwcam export: a plan's cameras (or the study's) in the formats a robot loads: ROS 2 static
// transforms (a launch file and a YAML of geometry_msgs/TransformStamped), a URDF fragment,
// ROS camera_info YAML per camera, a JSON of poses and intrinsics, OpenCV FileStorage per
// camera. Frames follow REP 103/105: world -> <camera>_link (x forward, y left, z up) ->
// <camera>_optical_frame (x right, y down, z forward: throwcam's and OpenCV's camera frame).
#include <Eigen/Geometry>
#include <cstdio>
#include <iostream>
#include <set>

#include "app/commands.h"
#include "studies/plan_file.h"

namespace throwcam {
namespace {

const std::vector<std::string> kFormats = {"ros2", "urdf", "camera_info", "json", "opencv"};

struct ExportArgs {
  StudyArgs study;
  std::string plan;
  std::string formats = "all";
  std::string frame = "world";
};

// Doubles as text that reads back to the same double.
std::string Num(double v) {
  char buffer[40];
  std::snprintf(buffer, sizeof(buffer), "%.17g", v == 0.0 ? 0.0 : v);  // no "-0"
  return buffer;
}

// The rotation of the _link frame in the optical frame's coordinates (columns: the link's x, y,
// z): x_link = z_optical, y_link = -x_optical, z_link = -y_optical.
Mat3 OpticalFromLink() {
  Mat3 m;
  m << 0, -1, 0, 0, 0, -1, 1, 0, 0;
  return m;
}

struct Pose {
  std::string name;  // the camera's, as a ROS frame name
  Vec3 position_m;
  Mat3 world_from_optical;
  Mat3 world_from_link;
  Intrinsics intrinsics;
};

// x, y, z, w with w >= 0.
Eigen::Vector4d Quaternion(const Mat3& r) {
  Eigen::Quaterniond q(r);
  q.normalize();
  if (q.w() < 0) q.coeffs() *= -1.0;
  return {q.x(), q.y(), q.z(), q.w()};
}

// URDF's fixed-axis roll, pitch, yaw: r = Rz(yaw) Ry(pitch) Rx(roll).
Vec3 Rpy(const Mat3& r) {
  return {std::atan2(r(2, 1), r(2, 2)), std::atan2(-r(2, 0), std::hypot(r(2, 1), r(2, 2))),
          std::atan2(r(1, 0), r(0, 0))};
}

// A ROS name: letters, digits and underscores, starting with a letter.
std::string FrameName(const std::string& name) {
  std::string out;
  for (char c : name) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '_') ? c : '_';
  if (out.empty() || !std::isalpha(static_cast<unsigned char>(out[0]))) out = "camera_" + out;
  return out;
}

struct Transform {
  std::string parent, child;
  Vec3 translation;
  Mat3 rotation;  // of the child in the parent
};

std::vector<Transform> Transforms(const std::vector<Pose>& poses, const std::string& world) {
  std::vector<Transform> out;
  for (const Pose& p : poses) {
    out.push_back({world, p.name + "_link", p.position_m, p.world_from_link});
    out.push_back({p.name + "_link", p.name + "_optical_frame", Vec3::Zero(),
                   OpticalFromLink().transpose()});
  }
  return out;
}

std::string TransformsYaml(const std::vector<Transform>& transforms) {
  std::string s =
      "# geometry_msgs/TransformStamped, one per static transform (throwcam export; REP 103/105)\n"
      "transforms:\n";
  for (const Transform& t : transforms) {
    const Eigen::Vector4d q = Quaternion(t.rotation);
    s += "  - header: {frame_id: " + t.parent + "}\n    child_frame_id: " + t.child +
         "\n    transform:\n      translation: {x: " + Num(t.translation.x()) + ", y: " +
         Num(t.translation.y()) + ", z: " + Num(t.translation.z()) + "}\n      rotation: {x: " +
         Num(q[0]) + ", y: " + Num(q[1]) + ", z: " + Num(q[2]) + ", w: " + Num(q[3]) + "}\n";
  }
  return s;
}

std::string LaunchFile(const std::vector<Transform>& transforms) {
  std::string s =
      "# ROS 2 launch file written by throwcam export: the planned cameras as static transforms\n"
      "# (REP 103/105). ros2 launch ./cameras.launch.py\n"
      "from launch import LaunchDescription\nfrom launch_ros.actions import Node\n\n\n"
      "def generate_launch_description():\n    return LaunchDescription([\n";
  for (const Transform& t : transforms) {
    const Eigen::Vector4d q = Quaternion(t.rotation);
    s += "        Node(package='tf2_ros', executable='static_transform_publisher',\n"
         "             name='" + t.child + "_tf',\n             arguments=['--x', '" +
         Num(t.translation.x()) + "', '--y', '" + Num(t.translation.y()) + "', '--z', '" +
         Num(t.translation.z()) + "',\n                        '--qx', '" + Num(q[0]) +
         "', '--qy', '" + Num(q[1]) + "', '--qz', '" + Num(q[2]) + "', '--qw', '" + Num(q[3]) +
         "',\n                        '--frame-id', '" + t.parent + "', '--child-frame-id', '" +
         t.child + "']),\n";
  }
  return s + "    ])\n";
}

std::string Urdf(const std::vector<Transform>& transforms, const std::string& world) {
  std::string s =
      "<?xml version=\"1.0\"?>\n<!-- throwcam export: one fixed joint per camera frame (REP "
      "103/105); include it in your robot's URDF, or use it as it is. -->\n"
      "<robot name=\"throwcam_cameras\">\n  <link name=\"" + world + "\"/>\n";
  for (const Transform& t : transforms) {
    const Vec3 rpy = Rpy(t.rotation);
    s += "  <link name=\"" + t.child + "\"/>\n  <joint name=\"" + t.child +
         "_joint\" type=\"fixed\">\n    <parent link=\"" + t.parent + "\"/>\n    <child link=\"" +
         t.child + "\"/>\n    <origin xyz=\"" + Num(t.translation.x()) + " " +
         Num(t.translation.y()) + " " + Num(t.translation.z()) + "\" rpy=\"" + Num(rpy.x()) +
         " " + Num(rpy.y()) + " " + Num(rpy.z()) + "\"/>\n  </joint>\n";
  }
  return s + "</robot>\n";
}

std::string List(const std::vector<double>& v) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + Num(v[i]);
  return s;
}

std::vector<double> Coefficients(const Intrinsics& in) {
  if (in.model == LensModel::kEquidistant) {
    return {in.distortion[0], in.distortion[1], in.distortion[2], in.distortion[3]};
  }
  const bool rational = in.distortion[5] != 0 || in.distortion[6] != 0 || in.distortion[7] != 0;
  std::vector<double> d(in.distortion.begin(), in.distortion.begin() + (rational ? 8 : 5));
  return d;
}

std::string DistortionModel(const Intrinsics& in) {
  if (in.model == LensModel::kEquidistant) return "equidistant";
  return Coefficients(in).size() == 8 ? "rational_polynomial" : "plumb_bob";
}

// camera_calibration_parsers' YAML, as ROS's camera_calibration writes it.
std::string CameraInfo(const Pose& p) {
  const Intrinsics& k = p.intrinsics;
  const std::vector<double> d = Coefficients(k);
  return "image_width: " + std::to_string(k.width_px) + "\nimage_height: " +
         std::to_string(k.height_px) + "\ncamera_name: " + p.name +
         "\ncamera_matrix:\n  rows: 3\n  cols: 3\n  data: [" +
         List({k.fx_px, 0, k.cx_px, 0, k.fy_px, k.cy_px, 0, 0, 1}) +
         "]\ndistortion_model: " + DistortionModel(k) + "\ndistortion_coefficients:\n  rows: 1\n"
         "  cols: " + std::to_string(d.size()) + "\n  data: [" + List(d) +
         "]\nrectification_matrix:\n  rows: 3\n  cols: 3\n  data: [" +
         List({1, 0, 0, 0, 1, 0, 0, 0, 1}) + "]\nprojection_matrix:\n  rows: 3\n  cols: 4\n"
         "  data: [" + List({k.fx_px, 0, k.cx_px, 0, 0, k.fy_px, k.cy_px, 0, 0, 0, 1, 0}) + "]\n";
}

std::string OpenCvMatrix(const std::string& name, int rows, int cols, const std::vector<double>& v) {
  return name + ": !!opencv-matrix\n   rows: " + std::to_string(rows) + "\n   cols: " +
         std::to_string(cols) + "\n   dt: d\n   data: [ " + List(v) + " ]\n";
}

// cv::FileStorage YAML: the intrinsics as OpenCV's calibration writes them, and the pose as the
// camera-from-world rotation and translation (x_cam = R x_world + t).
std::string OpenCvFile(const Pose& p) {
  const Intrinsics& k = p.intrinsics;
  const Mat3 r = p.world_from_optical.transpose();
  const Vec3 t = -r * p.position_m;
  std::string s = "%YAML:1.0\n---\nimage_width: " + std::to_string(k.width_px) +
                  "\nimage_height: " + std::to_string(k.height_px) + "\n";
  s += OpenCvMatrix("camera_matrix", 3, 3, {k.fx_px, 0, k.cx_px, 0, k.fy_px, k.cy_px, 0, 0, 1});
  const std::vector<double> d = Coefficients(k);
  if (k.model == LensModel::kEquidistant) {
    s += "distortion_model: equidistant\n";  // cv::fisheye's D
  }
  s += OpenCvMatrix("distortion_coefficients", 1, static_cast<int>(d.size()), d);
  s += OpenCvMatrix("R_camera_from_world", 3, 3,
                    {r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1), r(2, 2)});
  s += OpenCvMatrix("t_camera_from_world", 3, 1, {t.x(), t.y(), t.z()});
  return s;
}

nlohmann::json PosesJson(const std::vector<Pose>& poses, const std::string& world) {
  nlohmann::json cameras = nlohmann::json::array();
  for (const Pose& p : poses) {
    const Intrinsics& k = p.intrinsics;
    const Eigen::Vector4d q = Quaternion(p.world_from_optical);
    nlohmann::json rotation = nlohmann::json::array();
    for (int r = 0; r < 3; ++r) {
      rotation.push_back({p.world_from_optical(r, 0), p.world_from_optical(r, 1), p.world_from_optical(r, 2)});
    }
    cameras.push_back(
        {{"name", p.name},
         {"position_m", JsonVec(p.position_m)},
         {"world_from_optical", rotation},
         {"quaternion_xyzw", {q[0], q[1], q[2], q[3]}},
         {"intrinsics",
          {{"width_px", k.width_px}, {"height_px", k.height_px}, {"fx_px", k.fx_px},
           {"fy_px", k.fy_px}, {"cx_px", k.cx_px}, {"cy_px", k.cy_px},
           {"distortion_model", DistortionModel(k)}, {"distortion", Coefficients(k)}}}});
  }
  return {{"frame", world},
          {"conventions",
           "world +Z up, metres; world_from_optical maps the optical frame (x right, y down, z "
           "forward) to the world; ROS frames <name>_link (x forward, y left, z up) and "
           "<name>_optical_frame (REP 103/105)"},
          {"cameras", cameras}};
}

std::vector<std::string> Formats(const std::string& list) {
  if (list == "all") return kFormats;
  std::vector<std::string> out;
  for (const std::string& f : SplitList(list)) {
    if (std::find(kFormats.begin(), kFormats.end(), f) == kFormats.end()) {
      throw InputError({"--format", 0, 0}, "unknown format '" + f +
                                               "' (ros2, urdf, camera_info, json, opencv, all)");
    }
    out.push_back(f);
  }
  return out;
}

int Run(const ExportArgs& a) {
  const std::vector<std::string> formats = Formats(a.formats);
  if (FrameName(a.frame) != a.frame) {
    throw InputError({"--frame", 0, 0}, "'" + a.frame + "' is not a ROS frame name");
  }
  CommandRun run(a.study, "export");
  const Study& study = run.study();
  std::vector<CameraSpec> specs = a.plan.empty() ? study.cameras : LoadPlanCameras(a.plan, study);
  std::vector<Pose> poses;
  std::set<std::string> names;
  for (const CameraSpec& spec : specs) {
    const Camera camera = MakeCamera(spec, study.sensor);
    Pose p{FrameName(spec.name), spec.position_m, camera.pose.rotation.transpose(), Mat3(),
           camera.intrinsics};
    p.world_from_link = p.world_from_optical * OpticalFromLink();
    if (!names.insert(p.name).second) {
      throw InputError({a.plan.empty() ? study.source->file : a.plan, 0, 0},
                       "two cameras share the ROS frame name '" + p.name + "'");
    }
    poses.push_back(p);
  }
  OutputDir& out = run.out();
  const std::vector<Transform> transforms = Transforms(poses, a.frame);
  std::vector<std::string> wrote;
  for (const std::string& f : formats) {
    if (f == "ros2") {
      out.WriteText("cameras.launch.py", LaunchFile(transforms));
      out.WriteText("transforms.yaml", TransformsYaml(transforms));
    } else if (f == "urdf") {
      out.WriteText("cameras.urdf", Urdf(transforms, a.frame));
    } else if (f == "json") {
      out.WriteText("cameras.json", PosesJson(poses, a.frame).dump(2) + "\n");
    } else {
      out.Folder(f);
      for (const Pose& p : poses) {
        out.WriteText(f + "/" + p.name + ".yaml", f == "opencv" ? OpenCvFile(p) : CameraInfo(p));
      }
    }
  }
  nlohmann::json summary;
  summary["command"] = "export";
  summary["study"] = study.name;
  summary["plan"] = a.plan;
  summary["formats"] = formats;
  summary["frame"] = a.frame;
  nlohmann::json cameras = nlohmann::json::array();
  for (const Pose& p : poses) cameras.push_back(p.name);
  summary["cameras"] = cameras;
  if (!run.quiet()) {
    std::cout << Format("exported %zu cameras of %s as frames %s -> <camera>_link -> "
                        "<camera>_optical_frame\n",
                        poses.size(), a.plan.empty() ? "the study" : a.plan.c_str(), a.frame.c_str());
  }
  run.Finish(summary);
  return 0;
}

}  // namespace

Command ExportCommand() {
  return {"export",
          "write a plan's cameras (or the study's) for the robot: ROS 2 static transforms, "
          "URDF, camera_info, JSON, OpenCV",
          [](CLI::App& cmd) -> RunFn {
            auto a = std::make_shared<ExportArgs>();
            AddStudyArgs(cmd, a->study);
            cmd.add_option("--plan", a->plan,
                           "a plan folder (throwcam plan) or its plan.yaml; default: the study's "
                           "cameras");
            cmd.add_option("--format", a->formats,
                           "comma-separated: ros2 (launch file + TransformStamped YAML), urdf, "
                           "camera_info, json, opencv; or all")
                ->capture_default_str();
            cmd.add_option("--frame", a->frame, "the world frame's name")->capture_default_str();
            return [a] { return Run(*a); };
          }};
}

}  // namespace throwcam
