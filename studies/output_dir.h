// An output folder that appears all at once: files are written into a temporary sibling
// folder, which Commit() renames to the final name. Until then (and if the run fails or is
// interrupted) nothing exists under the final name; the temporary folder is removed.
#pragma once

#include <filesystem>
#include <string>

namespace throwcam {

class OutputDir {
 public:
  explicit OutputDir(std::filesystem::path final_path);
  ~OutputDir();
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  // Path of a file inside the (temporary) folder.
  std::filesystem::path File(const std::string& name) const { return temp_ / name; }
  void WriteText(const std::string& name, const std::string& text) const;
  // Replaces any earlier output under the final name.
  void Commit();

  const std::filesystem::path& final_path() const { return final_; }

 private:
  std::filesystem::path final_;
  std::filesystem::path temp_;
  bool committed_ = false;
};

}  // namespace throwcam
