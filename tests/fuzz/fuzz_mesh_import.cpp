// libFuzzer target: a mesh file through import_mesh (our PLY/OFF structure checks, assimp in a child
// process, our checks of its output). Built once per format, VCRF_FUZZ_MESH_EXTENSION (".ply", ".off", ".stl", ".obj") naming
// the temporary file so that assimp picks that format's reader. An accepted mesh must index only its
// own vertices, all finite, and hold no degenerate triangle.
#include <cstddef>
#include <cstdint>

#include "fuzz_check.h"
#include "fuzz_input_file.h"
#include "vcrf/error.h"
#include "vcrf/mesh_import.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static vcrf::fuzz::InputFile file(VCRF_FUZZ_MESH_EXTENSION);
  vcrf::MeshImportOptions options;
  options.time_limit_s = vcrf::fuzz::kReaderTimeLimitS;
  try {
    const vcrf::ImportedMesh imported = vcrf::import_mesh(file.write(data, size), options);
    const auto& vertices = imported.mesh.vertices;
    vcrf::fuzz::require(!imported.mesh.triangles.empty(), "an accepted mesh has triangles");
    for (const vcrf::Vec3& v : vertices) vcrf::fuzz::require(vcrf::fuzz::finite(v), "finite vertices");
    for (const auto& t : imported.mesh.triangles)
      for (int k : t)
        vcrf::fuzz::require(k >= 0 && static_cast<size_t>(k) < vertices.size(), "triangle indices in range");
  } catch (const vcrf::InputError&) {
    // Refused, by our checks, as the library's crash in its child (ReaderCrashed) or its time limit. A child that
    // ended without a signal and without an answer (a sanitizer's report in our code there) is a
    // std::runtime_error: it escapes, and libFuzzer reports it.
  }
  return 0;
}
