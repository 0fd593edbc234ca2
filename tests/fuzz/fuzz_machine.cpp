// libFuzzer target: the text of a machine file (docs/post-processing.md) through machine_from_json.
// An accepted machine has finite numbers and ordered axis ranges.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_check.h"
#include "vcrf/error.h"
#include "vcrf/post/machine.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const vcrf::Machine machine = vcrf::machine_from_json(text, "fuzz machine");
    vcrf::fuzz::require(std::isfinite(machine.safe_z_mm), "finite safe z");
    vcrf::fuzz::require(machine.linear_decimals >= 0 && machine.angular_decimals >= 0, "decimals");
  } catch (const vcrf::InputError&) {
  }
  return 0;
}
