#include "studies/private_files.h"

#include <dlfcn.h>
#include <link.h>

#include <system_error>

#ifndef THROWCAM_INSTALL_PRIVATE_DIR
#error "THROWCAM_INSTALL_PRIVATE_DIR (the installed lib/throwcam/) comes from studies/CMakeLists.txt"
#endif

namespace throwcam {

std::vector<std::filesystem::path> PrivateFoldersOf(const std::filesystem::path& object) {
  std::vector<std::filesystem::path> folders;
  if (!object.empty()) {
    const std::filesystem::path own = object.parent_path();
    if (own.filename() == "throwcam" && own.parent_path().filename() == "lib") {
      folders.push_back(own);
    } else {
      folders.push_back(own.parent_path() / "lib" / "throwcam");
    }
  }
  const std::filesystem::path installed = THROWCAM_INSTALL_PRIVATE_DIR;
  if (folders.empty() || folders.front() != installed) folders.push_back(installed);
  return folders;
}

std::vector<std::filesystem::path> PrivateFolders(const void* code) {
  // The object that holds `code`: a shared object by its own name, the executable (whose link
  // map has no name; dladdr would give argv[0]) as the kernel knows it.
  Dl_info info{};
  link_map* map = nullptr;
  std::string object_name = "/proc/self/exe";
  if (dladdr1(code, &info, reinterpret_cast<void**>(&map), RTLD_DL_LINKMAP) != 0 &&
      map != nullptr && map->l_name != nullptr && map->l_name[0] != '\0') {
    object_name = map->l_name;
  }
  std::error_code error;
  const std::filesystem::path object = std::filesystem::canonical(object_name, error);
  return PrivateFoldersOf(error ? std::filesystem::path() : object);
}

std::filesystem::path FindPrivateFile(const std::string& name, const void* code) {
  for (const std::filesystem::path& folder : PrivateFolders(code)) {
    std::error_code error;
    if (std::filesystem::is_regular_file(folder / name, error)) return folder / name;
  }
  return {};
}

std::string PrivateFoldersText(const void* code) {
  std::string text;
  for (const std::filesystem::path& folder : PrivateFolders(code)) {
    text += (text.empty() ? "" : ", ") + folder.string();
  }
  return text;
}

}  // namespace throwcam
