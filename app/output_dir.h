// An output folder that appears all at once: files are written into a temporary sibling
// folder, which Commit() renames to the final name. Until then (and if the run fails or is
// interrupted) nothing exists under the final name; the temporary folder is removed. It keeps
// the names of what was written, for the "wrote DIR/{...}" line.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace throwcam {

class OutputDir {
 public:
  explicit OutputDir(std::filesystem::path final_path);
  ~OutputDir();
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  // The path of a file (or, with a trailing '/', a folder) to write inside the temporary
  // folder; the name is recorded as written.
  std::filesystem::path Path(const std::string& name);
  // A folder inside it (created), recorded as written.
  std::filesystem::path Folder(const std::string& name);
  void WriteText(const std::string& name, const std::string& text);
  // Replaces any earlier output under the final name.
  void Commit();

  const std::filesystem::path& final_path() const { return final_; }
  const std::filesystem::path& temp_path() const { return temp_; }
  // "wrote DIR/{a.csv, b.csv, summary.json}": what was written, in the order it was.
  std::string WroteLine() const;

 private:
  void Record(const std::string& name);

  std::filesystem::path final_;
  std::filesystem::path temp_;
  std::vector<std::string> written_;
  bool committed_ = false;
};

}  // namespace throwcam
