// Reading STEP and IGES parts through OpenCASCADE: every face as a NURBS patch with its trimming loops.
// OCCT's headers stay in src/part/cad_import.cpp.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "vcrf/part.h"

namespace vcrf {

struct CadImportOptions {
  /// Indices (from 0, in the file's face order) of the faces to read; empty reads them all.
  std::vector<int> faces;
  /// Parameter-space vertices per trimming edge are chosen so that the loop is within this of the
  /// true trimming curve on the surface, mm.
  double trim_tolerance_mm = 1e-3;
  /// Wall-clock seconds OpenCASCADE and the conversion may take on the file (in their child process)
  /// before the file is refused as taking too long; 0: no limit.
  double time_limit_s = 600;
};

/// True for .step, .stp, .iges and .igs (any case).
[[nodiscard]] bool is_cad_file(const std::filesystem::path& file);

/// The file's faces, in mm whatever the file's unit, as a Part whose notes say what was read (faces
/// and their surface kinds, the file's unit, trims, faces skipped and why).
/// @throw InputError naming the file: unreadable, corrupt, no surface, a face index it does not have,
/// crashing OpenCASCADE or taking longer than the time limit.
[[nodiscard]] Part import_cad(const std::filesystem::path& file, const CadImportOptions& options = {});

}  // namespace vcrf
