// The checkpoint folder of a long run (grid points, dataset chunks, training state), kept
// beside the output folder while the run is under way so that a killed run can resume. It is
// stamped with the resolved study: --resume reuses it only for the same study. It is removed
// when the run ends, done or failed; only a kill (the process gone) leaves it behind.
#pragma once

#include <filesystem>
#include <string>

namespace throwcam {

class CheckpointDir {
 public:
  // An empty `path` is no checkpoint. With `resume`, an existing checkpoint must carry the same
  // `stamp` (InputError otherwise) and is kept; without, any old one is emptied.
  CheckpointDir(std::filesystem::path path, const std::string& stamp, bool resume);
  ~CheckpointDir();
  CheckpointDir(const CheckpointDir&) = delete;
  CheckpointDir& operator=(const CheckpointDir&) = delete;

  bool enabled() const { return !path_.empty(); }
  const std::filesystem::path& path() const { return path_; }
  bool resumed() const { return resumed_; }

 private:
  std::filesystem::path path_;
  bool resumed_ = false;
};

}  // namespace throwcam
