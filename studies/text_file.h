// Reading a whole input file (a study, a calibration, a checkpoint stamp) with the bad-input
// rules: a missing, unreadable or oversized file is one InputError naming it.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

namespace throwcam {

// The bytes of `path`. `what` names the file in messages ("study file", "calibration file").
// Files larger than `max_bytes` are refused before they are read.
std::string ReadTextFile(const std::filesystem::path& path, const std::string& what,
                         std::size_t max_bytes = 64u << 20);

}  // namespace throwcam
