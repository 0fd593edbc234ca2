// libFuzzer target: a STEP or IGES file through import_cad (our checks, then OpenCASCADE's reader and
// our conversion in a child process).
// VCRF_FUZZ_CAD_EXTENSION (".step" or ".igs") names the temporary file. OCCT itself is not
// instrumented; an accepted part must have faces that evaluate to finite points.
#include <cstddef>
#include <cstdint>

#include "fuzz_check.h"
#include "fuzz_input_file.h"
#include "vcrf/cad_import.h"
#include "vcrf/error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static vcrf::fuzz::InputFile file(VCRF_FUZZ_CAD_EXTENSION);
  vcrf::CadImportOptions options;
  options.time_limit_s = vcrf::fuzz::kReaderTimeLimitS;
  try {
    const vcrf::Part part = vcrf::import_cad(file.write(data, size), options);
    for (const vcrf::PartFace& face : part.faces()) {
      const vcrf::Vec2 mid = 0.5 * (face.surface->param_lo() + face.surface->param_hi());
      vcrf::fuzz::require(vcrf::fuzz::finite(face.surface->point(mid)), "finite point");
    }
  } catch (const vcrf::InputError&) {
    // Refused, by our checks, as the library's crash in its child (ReaderCrashed) or its time limit. A child that
    // ended without a signal and without an answer (a sanitizer's report in our code there) is a
    // std::runtime_error: it escapes, and libFuzzer reports it.
  }
  return 0;
}
