// libFuzzer target: a toolpath file (CSV or JSON, chosen by content) through read_toolpath. An accepted
// toolpath must survive a round trip: written as JSON and read back, it writes the same JSON again
// (and the same for CSV when it can be written as CSV).
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_check.h"
#include "fuzz_input_file.h"
#include "vcrf/error.h"
#include "vcrf/toolpath_io.h"

namespace {

vcrf::Toolpath read_text(vcrf::fuzz::InputFile& file, const std::string& text) {
  return vcrf::read_toolpath(file.write(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static vcrf::fuzz::InputFile file(".toolpath");
  vcrf::Toolpath path;
  try {
    path = vcrf::read_toolpath(file.write(data, size));
  } catch (const vcrf::InputError&) {
    return 0;
  }
  const std::string json = vcrf::toolpath_to_json(path);
  try {
    vcrf::fuzz::require(vcrf::toolpath_to_json(read_text(file, json)) == json, "JSON round trip");
  } catch (const vcrf::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    vcrf::fuzz::fail("a toolpath written as JSON reads back");
  }
  std::string csv;
  try {
    csv = vcrf::toolpath_to_csv(path);
  } catch (const vcrf::InputError&) {
    return 0;  // body-collision cuts: CSV refuses them by design
  }
  try {
    vcrf::fuzz::require(vcrf::toolpath_to_csv(read_text(file, csv)) == csv, "CSV round trip");
  } catch (const vcrf::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    vcrf::fuzz::fail("a toolpath written as CSV reads back");
  }
  return 0;
}
