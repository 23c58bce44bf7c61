// libFuzzer target: the recordings a user brings, on arbitrary bytes. The first byte picks the
// reader: a detections.csv of track (stamps, centre-only rows) fed through the online filter,
// or a recorded flight (.csv, Qualisys .json or .tsv) cut into flights and identified. Bad
// input must end in an InputError (or a FlightError for a "flight" no physics can follow),
// never in a check failure, a crash or a hang.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "dynamics/cvode_integrator.h"
#include "studies/detections_file.h"
#include "studies/recorded_flights.h"
#include "studies/study_loader.h"
#include "workflows/identify.h"
#include "workflows/track.h"

namespace {

// Two cameras on the paper's flight, 17 frames at 60 fps.
constexpr const char* kStudy = R"(name: fuzz
seed: 1
object: {radius_m: 0.0322, mass_kg: 0.056, drag_coefficient: 0.35}
launch: {speed_m_s: 11.0, inclination_deg: 8, throws: 1}
capture: {fps: 60, frames: 17, catch_plane_y_m: 2.9}
sensor: {resolution_px: [752, 480], pixel_pitch_m: 6.0e-6, focal_length_m: 6.0e-3}
cameras:
  - {name: C1, position_m: [-0.2, -0.5, 0.1], look_at_m: [0, 0, 0]}
  - {name: C2, position_m: [0.4, 3.2, 0.3], look_at_m: [0, 2.5, 0]}
rig: ideal
)";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace throwcam;
  static const Study study = LoadStudyFromString(kStudy, "fuzz.yaml").study;
  if (size < 1) return 0;
  const char* extensions[] = {".detections.csv", ".csv", ".json", ".tsv"};
  const int kind = data[0] % 4;
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     ("throwcam_recordings_fuzz_" + std::to_string(getpid()) +
                                      extensions[kind]);
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  try {
    if (kind == 0) {
      const DetectionsFile file = ReadDetections(path, study);
      const DetectionsEstimate e = EstimateFromDetections(study, file);
      if (e.online.size() != file.frames.size()) std::abort();
    } else {
      std::vector<RecordedFlight> flights;
      size_t samples = 0;
      for (const RecordedTrack& t : ReadRecording(path)) {
        for (RecordedFlight& f : SplitFlights(t)) {
          samples += f.t_s.size();
          flights.push_back(std::move(f));
        }
      }
      // The fit is the costly part: a few flights of a few hundred samples are enough to reach
      // every branch of it.
      if (!flights.empty() && flights.size() <= 4 && samples <= 2000) {
        IdentifyOptions options;
        options.align = true;
        options.max_iterations = 8;
        IdentifyFlights(study, flights, options, {path.string(), 0, 0});
      }
    }
  } catch (const InputError&) {
  } catch (const FlightError&) {
  }
  return 0;
}
