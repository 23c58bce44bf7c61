#include "studies/output_dir.h"

#include <unistd.h>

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

void OutputDir::WriteText(const std::string& name, const std::string& text) const {
  const fs::path path = File(name);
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

}  // namespace throwcam
