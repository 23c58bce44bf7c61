// libFuzzer target: the CSV reader on arbitrary bytes, as a table and as a stream of rows, with
// every field read as a number and as an integer. Bad bytes must end in InputError only (never
// a crash, a hang, or memory beyond the line limit), and the two readings must agree.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>

#include "studies/csv_table.h"

namespace {

void ReadFields(const throwcam::CsvReader& r) {
  for (size_t c = 0; c < r.fields().size(); ++c) {
    try {
      (void)r.Number(c);
    } catch (const throwcam::InputError&) {
    }
    try {
      (void)r.Integer(c);
    } catch (const throwcam::InputError&) {
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  throwcam::CsvLimits limits;
  limits.max_line_bytes = 256;
  limits.max_rows = 64;
  long streamed = -1;
  try {
    std::istringstream in(bytes);
    throwcam::CsvReader r(in, "fuzz.csv", limits);
    streamed = 0;
    while (r.Next()) {
      ReadFields(r);
      if (r.fields().size() != r.header().size()) std::abort();
      ++streamed;
    }
  } catch (const throwcam::InputError&) {
    streamed = -1;
  }
  try {
    std::istringstream in(bytes);
    throwcam::CsvReader r(in, "fuzz.csv", limits);
    const throwcam::CsvTable t = throwcam::CsvTable::Read(r, limits);
    if (streamed >= 0 && static_cast<long>(t.rows()) != streamed) std::abort();
    if (t.rows() > limits.max_rows) std::abort();
  } catch (const throwcam::InputError&) {
    if (streamed >= 0 && streamed <= static_cast<long>(limits.max_rows)) std::abort();
  }
  return 0;
}
