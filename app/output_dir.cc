#include "app/output_dir.h"

#include <unistd.h>

#include <algorithm>
#include <fstream>

#include "core/check.h"

namespace throwcam {

namespace fs = std::filesystem;

OutputDir::OutputDir(fs::path final_path) : final_(std::move(final_path)) {
  if (final_.has_filename() == false) final_ = final_.parent_path();
  const fs::path parent = final_.has_parent_path() ? final_.parent_path() : fs::path(".");
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) throw Error("cannot create the folder " + parent.string() + ": " + ec.message());
  temp_ = parent / ("." + final_.filename().string() + ".partial-" + std::to_string(getpid()));
  fs::remove_all(temp_, ec);
  fs::create_directory(temp_, ec);
  if (ec) throw Error("cannot create the folder " + temp_.string() + ": " + ec.message());
}

OutputDir::~OutputDir() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(temp_, ec);
  }
}

void OutputDir::Record(const std::string& name) {
  // Only the top level: "C1/0.png" is recorded as "C1/".
  const size_t slash = name.find('/');
  const std::string top = slash == std::string::npos ? name : name.substr(0, slash + 1);
  if (std::find(written_.begin(), written_.end(), top) == written_.end()) written_.push_back(top);
}

fs::path OutputDir::Path(const std::string& name) {
  Record(name);
  return temp_ / name;
}

fs::path OutputDir::Folder(const std::string& name) {
  Record(name + "/");
  const fs::path dir = temp_ / name;
  fs::create_directories(dir);
  return dir;
}

void OutputDir::WriteText(const std::string& name, const std::string& text) {
  const fs::path path = Path(name);
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw Error("cannot write " + path.string());
}

void OutputDir::Commit() {
  std::error_code ec;
  fs::path old;
  if (fs::exists(final_)) {
    old = final_.parent_path() /
          ("." + final_.filename().string() + ".old-" + std::to_string(getpid()));
    fs::remove_all(old, ec);
    fs::rename(final_, old, ec);
    if (ec) throw Error("cannot replace " + final_.string() + ": " + ec.message());
  }
  fs::rename(temp_, final_, ec);
  if (ec) throw Error("cannot create " + final_.string() + ": " + ec.message());
  committed_ = true;
  if (!old.empty()) fs::remove_all(old, ec);
}

std::string OutputDir::WroteLine() const {
  std::string list;
  for (const std::string& w : written_) list += (list.empty() ? "" : ", ") + w;
  return "wrote " + final_.string() + "/{" + list + "}";
}

}  // namespace throwcam
