#include "studies/image_codecs.h"

#include <dlfcn.h>

#include "core/check.h"
#include "studies/private_files.h"

namespace throwcam {
namespace {

constexpr const char* kModule = "libthrowcam_image_codecs.so";
constexpr size_t kMessageSize = 512;

using DecodeFn = int (*)(const char*, int, cv::Mat*, char*, size_t);
using EncodeFn = int (*)(const char*, const cv::Mat*);

struct Codecs {
  std::string path;
  DecodeFn decode = nullptr;
  EncodeFn encode = nullptr;
};

// Opened once, by the first caller (a function-local static: thread-safe), and kept open.
const Codecs& Module() {
  static const Codecs codecs = [] {
    Codecs c;
    const void* here = reinterpret_cast<const void*>(&DecodeImageFile);
    c.path = FindPrivateFile(kModule, here).string();
    if (c.path.empty()) {
      throw Error(std::string("cannot read or write images: throwcam's module ") + kModule +
                  " is in none of " + PrivateFoldersText(here) +
                  " (build the target throwcam_image_codecs, or reinstall throwcam)");
    }
    void* handle = dlopen(c.path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) throw Error("cannot load " + c.path + ": " + dlerror());
    c.decode = reinterpret_cast<DecodeFn>(dlsym(handle, "throwcam_image_decode"));
    c.encode = reinterpret_cast<EncodeFn>(dlsym(handle, "throwcam_image_encode"));
    if (c.decode == nullptr || c.encode == nullptr) {
      throw Error(c.path + " is not throwcam's image-codecs module (no throwcam_image_decode)");
    }
    return c;
  }();
  return codecs;
}

}  // namespace

cv::Mat DecodeImageFile(const std::string& path, int flags, std::string* error) {
  cv::Mat image;
  char message[kMessageSize] = {0};
  Module().decode(path.c_str(), flags, &image, message, sizeof message);
  if (error != nullptr) *error = message;
  return image;
}

bool EncodeImageFile(const std::string& path, const cv::Mat& image) {
  return Module().encode(path.c_str(), &image) != 0;
}

std::string ImageCodecsModulePath() { return Module().path; }

}  // namespace throwcam
