// libFuzzer target: the study-file loader on arbitrary text. A bad study must end in an
// InputError (file:line:col: message); any other exception, crash or sanitizer report is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "studies/study_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const throwcam::LoadedStudy loaded = throwcam::LoadStudyFromString(text, "fuzz.yaml");
    (void)throwcam::ResolvedStudyYaml(loaded.study);
  } catch (const throwcam::InputError&) {
  }
  return 0;
}
