// A file with the given text in a scratch folder of this test process (tag names the folder).
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace throwcam {

inline std::filesystem::path WriteScratchFile(const std::string& tag, const std::string& name,
                                              const std::string& text) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("throwcam_" + tag + "_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / name, std::ios::binary) << text;
  return dir / name;
}

}  // namespace throwcam
