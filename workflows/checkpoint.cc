#include "workflows/checkpoint.h"

#include <fstream>

#include "studies/study_error.h"
#include "studies/text_file.h"

namespace throwcam {

namespace fs = std::filesystem;

CheckpointDir::CheckpointDir(fs::path path, const std::string& stamp, bool resume)
    : path_(std::move(path)) {
  if (path_.empty()) return;
  const fs::path stamp_file = path_ / "study.resolved.yaml";
  if (resume && fs::exists(stamp_file)) {
    if (ReadTextFile(stamp_file, "checkpoint stamp") != stamp) {
      const std::string where = path_.string();
      path_.clear();  // not ours: leave it as it is
      throw InputError(SourceLocation{where, 0, 0},
                       "this checkpoint is of another study; remove it, or start afresh "
                       "without resuming");
    }
    resumed_ = true;
    return;
  }
  fs::remove_all(path_);
  fs::create_directories(path_);
  std::ofstream(stamp_file, std::ios::binary) << stamp;
}

CheckpointDir::~CheckpointDir() {
  if (path_.empty()) return;
  std::error_code ec;
  fs::remove_all(path_, ec);
}

}  // namespace throwcam
