#include "studies/text_file.h"

#include <fstream>
#include <sstream>
#include <system_error>

#include "studies/study_error.h"

namespace throwcam {

std::string ReadTextFile(const std::filesystem::path& path, const std::string& what,
                         std::size_t max_bytes) {
  const SourceLocation where{path.string(), 0, 0};
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw InputError(where, "is a folder, not a " + what);
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(where, "cannot open the " + what);
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && size > max_bytes) {
    throw InputError(where, "the " + what + " is " + std::to_string(size) +
                                " bytes; more than the " + std::to_string(max_bytes) +
                                " bytes such a file can be");
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(where, "cannot read the " + what);
  return text.str();
}

}  // namespace throwcam
