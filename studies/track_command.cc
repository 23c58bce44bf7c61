// throwcam track: detector + reconstruction on image sequences recorded elsewhere, with the
// study's cameras. Layout: DIR/<camera name>/<frame index>.png from 0, taken at t = index /
// fps; the empty scene as DIR/<camera name>/background.png, or, where that is absent, the
// per-pixel median of the sequence.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <opencv2/imgproc.hpp>

#include "core/parallel.h"
#include "imaging/image_pipeline.h"
#include "imaging/reconstruction.h"
#include "studies/backgrounds.h"
#include "studies/command_support.h"
#include "studies/csv.h"

namespace throwcam {
namespace {

namespace fs = std::filesystem;

struct Sequence {
  int camera = 0;  // study index
  fs::path dir;
  int frames = 0;
  bool estimated_background = false;
  cv::Mat background;
};

// Frame files of one camera; InputError for gaps or files that are not frames.
int CountFrames(const fs::path& dir) {
  std::vector<int> indices;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    // "<digits>.png"; anything else (background.png, notes) is not a frame.
    if (name.size() <= 4 || name.compare(name.size() - 4, 4, ".png") != 0) continue;
    const std::string stem = name.substr(0, name.size() - 4);
    if (stem.find_first_not_of("0123456789") != std::string::npos) continue;
    if (stem.size() > 7) throw InputError({entry.path().string(), 0, 0}, "frame index too large");
    indices.push_back(std::stoi(stem));
  }
  std::sort(indices.begin(), indices.end());
  for (size_t i = 0; i < indices.size(); ++i) {
    if (indices[i] != static_cast<int>(i)) {
      throw InputError({(dir / (std::to_string(i) + ".png")).string(), 0, 0},
                       "frame " + std::to_string(i) +
                           " is missing (frames must be numbered 0, "
                           "1, 2, ... without gaps)");
    }
  }
  return static_cast<int>(indices.size());
}

cv::Mat MedianBackground(const fs::path& dir, int frames, int width, int height) {
  const int used = std::min(frames, 25);
  std::vector<cv::Mat> images;
  for (int i = 0; i < used; ++i) {
    const int k = used == 1 ? 0 : i * (frames - 1) / (used - 1);
    images.push_back(ReadImage((dir / (std::to_string(k) + ".png")).string(), width, height));
  }
  cv::Mat out(height, width, CV_8UC3);
  std::vector<uchar> values(images.size());
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      for (int c = 0; c < 3; ++c) {
        for (size_t i = 0; i < images.size(); ++i) values[i] = images[i].at<cv::Vec3b>(y, x)[c];
        std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
        out.at<cv::Vec3b>(y, x)[c] = values[values.size() / 2];
      }
    }
  }
  return out;
}

}  // namespace

int RunTrack(const CommonArgs& args, const TrackArgs& track) {
  const LoadedStudy loaded = LoadForCommand(args);
  const Study& study = loaded.study;
  const fs::path root(track.images);
  if (!fs::is_directory(root)) {
    throw InputError({track.images, 0, 0}, "not a folder of image sequences");
  }
  const std::vector<Camera> all = study.MakeCameras();
  std::vector<Sequence> sequences;
  for (size_t i = 0; i < all.size(); ++i) {
    const fs::path dir = root / all[i].name;
    if (!fs::is_directory(dir)) {
      if (!args.quiet) {
        std::cerr << dir.string() << ": warning: no recording of camera '" << all[i].name << "'\n";
      }
      continue;
    }
    Sequence s;
    s.camera = static_cast<int>(i);
    s.dir = dir;
    s.frames = CountFrames(dir);
    if (s.frames == 0) throw InputError({dir.string(), 0, 0}, "no frames (0.png, 1.png, ...)");
    sequences.push_back(s);
  }
  if (sequences.empty()) {
    std::string names;
    for (const Camera& c : all) names += (names.empty() ? "" : ", ") + c.name;
    throw InputError({track.images, 0, 0}, "no folder named after a study camera (" + names + ")");
  }
  for (Sequence& s : sequences) {
    const Intrinsics& in = all[static_cast<size_t>(s.camera)].intrinsics;
    const fs::path bg = s.dir / "background.png";
    if (fs::exists(bg)) {
      s.background = ReadImage(bg.string(), in.width_px, in.height_px);
    } else {
      s.background = MedianBackground(s.dir, s.frames, in.width_px, in.height_px);
      s.estimated_background = true;
    }
  }
  OutputDir out(OutputPathFor(args, study, "track"));

  std::vector<Camera> cameras;
  std::vector<BallDetector> detectors;
  for (const Sequence& s : sequences) {
    cameras.push_back(all[static_cast<size_t>(s.camera)]);
    detectors.emplace_back(s.background, study.imaging.detector, cameras.back().intrinsics);
  }
  int frames = 0;
  for (const Sequence& s : sequences) frames = std::max(frames, s.frames);
  std::vector<std::vector<Detection>> detections(static_cast<size_t>(frames));
  std::vector<Reconstruction> reconstructions(static_cast<size_t>(frames));
  ParallelFor(frames, track.threads, [&](int k, int) {
    std::vector<Measurement> ms;
    for (size_t c = 0; c < sequences.size(); ++c) {
      const Sequence& s = sequences[c];
      const Intrinsics& in = cameras[c].intrinsics;
      Detection d;
      if (k < s.frames) {
        const cv::Mat frame =
            ReadImage((s.dir / (std::to_string(k) + ".png")).string(), in.width_px, in.height_px);
        d = detectors[c].Detect(frame);
      }
      detections[static_cast<size_t>(k)].push_back(d);
      ms.push_back(MeasurementFromDetection(static_cast<int>(c), d, study.imaging.noise_model));
    }
    reconstructions[static_cast<size_t>(k)] =
        Reconstruct(study.imaging.reconstruction, cameras, ms, study.object.radius_m);
  });

  CsvWriter track_csv("frame,t_s,x_m,y_m,z_m,cameras");
  CsvWriter detections_csv("frame,camera,status,u_px,v_px,radius_px");
  int tracked = 0;
  for (int k = 0; k < frames; ++k) {
    const Reconstruction& r = reconstructions[static_cast<size_t>(k)];
    track_csv.Int(k).Fixed(study.capture.FrameTimeS(k), 6);
    if (r.ok()) {
      for (int c = 0; c < 3; ++c) track_csv.Fixed(r.position_m[c], 6);
      ++tracked;
    } else {
      track_csv.Text("").Text("").Text("");
    }
    track_csv.Int(r.cameras_used).EndRow();
    for (size_t c = 0; c < sequences.size(); ++c) {
      const Detection& d = detections[static_cast<size_t>(k)][c];
      detections_csv.Int(k).Text(cameras[c].name).Text(ToString(d.status));
      if (d.status != DetectionStatus::kNotFound) {
        detections_csv.Fixed(d.center_px.x(), 4).Fixed(d.center_px.y(), 4).Fixed(d.radius_px, 4);
      } else {
        detections_csv.Text("").Text("").Text("");
      }
      detections_csv.EndRow();
    }
  }
  out.WriteText("track.csv", track_csv.str());
  out.WriteText("detections.csv", detections_csv.str());
  nlohmann::json summary;
  summary["command"] = "track";
  summary["study"] = study.name;
  summary["images"] = track.images;
  summary["frames"] = frames;
  summary["tracked_frames"] = tracked;
  nlohmann::json used = nlohmann::json::array();
  for (const Sequence& s : sequences) {
    used.push_back(
        {{"camera", all[static_cast<size_t>(s.camera)].name},
         {"frames", s.frames},
         {"background", s.estimated_background ? "median of the sequence" : "background.png"}});
  }
  summary["cameras"] = used;
  WriteStandardFiles(out, study, summary);
  out.Commit();
  if (!args.quiet) {
    std::cout << "tracked " << tracked << " of " << frames << " frames with " << sequences.size()
              << " camera(s)\nwrote " << out.final_path().string()
              << "/{track.csv, detections.csv, summary.json, study.resolved.yaml}\n";
  }
  return 0;
}

}  // namespace throwcam
