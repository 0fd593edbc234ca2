// Regression tests for what the fuzz targets of tests/fuzz found (docs/hostile-inputs.md, "Fuzzing"):
// one named test per finding, and every input kept in tests/fuzz/regressions/TARGET/ fed again to the
// reader that target fuzzes: refused with an InputError or read, never a crash (under the sanitizer
// build, never a report).
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "part/part_json.h"
#include "vcrf/cad_import.h"
#include "vcrf/error.h"
#include "vcrf/mesh_import.h"
#include "vcrf/post/machine.h"
#include "vcrf/sweep_grid.h"
#include "vcrf/toolpath_io.h"

namespace vcrf {
namespace {

const std::filesystem::path kRegressions = std::filesystem::path(VCRF_SOURCE_DIR) / "tests/fuzz/regressions";

std::string contents(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

/// The InputError message of importing `file` as a mesh, or "imported".
std::string mesh_refusal(const std::filesystem::path& file) {
  try {
    (void)import_mesh(file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "imported";
}

/// `text` in a fresh temporary file named `name`.
std::filesystem::path temp_file(const std::string& name, const std::string& text) {
  const auto file = std::filesystem::temp_directory_path() /
                    ("vcrf_fuzz_finding_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" + name);
  std::ofstream(file, std::ios::binary) << text;
  return file;
}

const std::string kPlyHeader2D =
    "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nelement face 1\n"
    "property list uchar int vertex_indices\nend_header\n";

TEST(FuzzFinding, PlyFaceWithoutVerticesIsRefusedBeforeAssimpsTriangulationAborts) {
  // Read one element a line, as assimp does, the second vertex line's third number is left over.
  const auto file = temp_file("no_vertices.ply", kPlyHeader2D + "0 0\n40 0\n0\n");
  const std::string msg = mesh_refusal(file);
  std::filesystem::remove(file);
  EXPECT_NE(msg.find("face 0 has no vertices"), std::string::npos) << msg;
}

TEST(FuzzFinding, PlyElementReadAcrossLinesIsRefused) {
  // Token by token this is 2 vertices of (x, y) and a face of no vertices; assimp reads it a line at a
  // time (the first vertex "0 0", the second "0 40", the face "40 0 0 9 ...") and aborted.
  // Its header also holds the mangled line "pelement face  z" inside the vertex element, refused first
  // since the finding below; without that line the element read across lines is still refused.
  const std::string msg = mesh_refusal(
      kRegressions / "mesh_ply/face-without-vertices-assimp-triangulate-abort.ply");
  EXPECT_NE(msg.find("PLY header line 'pelement face  z' in element 'vertex' is not understood"), std::string::npos)
      << msg;
  const auto file = temp_file("across.ply", "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\n"
                                            "property float y\nelement face 1\nproperty list uchar int vertex_indices\n"
                                            "end_header\n0 0 0\n40 0 0\n0 40 0\n3 0 1 2\n");
  const std::string body = mesh_refusal(file);
  EXPECT_NE(body.find("vertex 0: its line holds more values than its properties declare"), std::string::npos) << body;
}

TEST(FuzzFinding, PlyMangledPropertyLineInsideAnElementIsRefused) {
  // CI's fuzzing (2026-12-21): a binary PLY whose vertex element holds the line "properKKK... y"
  // between its properties; this check read x, y, z and a valid face, assimp read another layout and
  // aborted in its triangulation (ai_assert numOut != mNumFaces).
  const std::string msg = mesh_refusal(
      kRegressions / "mesh_ply/mangled-property-line-assimp-triangulate-abort.ply");
  EXPECT_NE(msg.find("in element 'vertex' is not understood"), std::string::npos) << msg;
}

TEST(FuzzFinding, OffWithANulByteIsRefusedAsNotText) {
  const std::string msg = mesh_refusal(kRegressions / "mesh_off/nul-bytes-shift-lines-assimp-triangulate-abort.off");
  EXPECT_NE(msg.find("holds the control character 0x0b: not a text file"), std::string::npos) << msg;
}

TEST(FuzzFinding, PlyWithAVerticalTabBetweenNumbersIsRefused) {
  const auto file = temp_file("vtab.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                          "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                                          "end_header\n0 0\v0\n40 0 0\n0 40 0\n3 0 1 2\n");
  const std::string msg = mesh_refusal(file);
  std::filesystem::remove(file);
  EXPECT_NE(msg.find("vertex 0 holds the control character 0x0b"), std::string::npos) << msg;
}

TEST(FuzzFinding, StepEntityNamingAMisspeltEntityIsRefusedBeforeOcctDereferencesIt) {
  // "#25 = CARTESIAN_POIKT(...)" named by a VERTEX_POINT: OCCT kept a null point and crashed (SEGV in
  // StepGeom_CartesianPoint::NbCoordinates) transferring the face.
  try {
    (void)import_cad(kRegressions / "cad_step/vertex-names-misspelt-point-occt-segv.step");
    FAIL() << "imported";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("a corrupt STEP file"), std::string::npos) << e.what();
  }
}

TEST(FuzzFinding, IgesWithShiftedLinesIsRefusedBeforeOcctsParserReadsIt) {
  // Lines cut short, a NUL in the global section: OCCT's igesread crashed (SEGV in iges_newparam).
  try {
    (void)import_cad(kRegressions / "cad_iges/shifted-lines-occt-parser-segv.igs");
    FAIL() << "imported";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not a readable IGES file: line 3 has 57 columns"), std::string::npos) << e.what();
  }
}

/// The refusal of importing `file` (a mesh or a CAD file), which must be a crash of the library we
/// read it with, caught in its child process; "imported" or another refusal fails the test.
ReaderCrashed library_crash(const std::filesystem::path& file) {
  try {
    if (is_cad_file(file)) (void)import_cad(file);
    else (void)import_mesh(file);
    ADD_FAILURE() << "imported";
  } catch (const ReaderCrashed& e) {
    return e;
  } catch (const InputError& e) {
    ADD_FAILURE() << "refused, not a crash (a check of ours caught it: rename the test): " << e.what();
  }
  return ReaderCrashed("", 0);
}

// The three findings below crash the library itself (not instrumented), past any check of ours; the
// library runs in a child process (src/io/reader_process.h), so the file is refused by name and vcrf
// goes on. Should a new library version read or refuse them itself, these tests say so.
TEST(FuzzFinding, OffThatCrashesAssimpsReadFileIsRefusedAsTheReadersCrash) {
  // 4 values on a vertex line, faces with too few indices, '#' and CR bytes mid-line: SEGV in ReadFile.
  const auto file = kRegressions / "mesh_off/extra-values-comments-assimp-readfile-segv.off";
  const ReaderCrashed e = library_crash(file);
  EXPECT_EQ(e.signal(), SIGSEGV);
  EXPECT_EQ(std::string(e.what()).rfind("assimp reading " + file.string() + " crashed (SIGSEGV", 0), 0u) << e.what();
}

TEST(FuzzFinding, IgesBsplineSurfaceWithMismatchedParametersIsRefusedAsTheReadersCrash) {
  // A type-128 entity whose parameters do not add up: OCCT leaves its knot arrays null and
  // dereferences them (IGESGeom_BSplineSurface::Init from ReadOwnParams).
  const auto file = kRegressions / "cad_iges/bspline-surface-params-occt-readownparams-segv.igs";
  const ReaderCrashed e = library_crash(file);
  EXPECT_EQ(e.signal(), SIGSEGV);
  EXPECT_EQ(std::string(e.what()).rfind("OpenCASCADE reading " + file.string() + " crashed", 0), 0u) << e.what();
}

TEST(FuzzFinding, StepWhoseEdgesRecurseWithoutEndIsRefusedAsTheReadersCrash) {
  // OCCT recursed through StepShape_OrientedEdge::EdgeEnd until the stack ran out.
  const auto file = kRegressions / "cad_step/oriented-edge-recursion-occt-stack-overflow.step";
  EXPECT_EQ(library_crash(file).signal(), SIGSEGV);
}

/// Feeds `file` to the reader the fuzz target `target` exercises.
void read_as(const std::string& target, const std::filesystem::path& file) {
  if (target == "surface_json") (void)part_from_json(contents(file), file.string());
  else if (target == "toolpath") (void)read_toolpath(file);
  else if (target == "machine") (void)read_machine(file);
  else if (target == "sweep_grid") {
    SweepGrid grid = default_sweep_grid();
    apply_sweep_grid_json(grid, contents(file), file.string());
  } else if (target.rfind("mesh_", 0) == 0) (void)import_mesh(file);
  else if (target.rfind("cad_", 0) == 0) (void)import_cad(file);
  else FAIL() << "no reader for fuzz target directory " << target;
}

TEST(FuzzRegressions, EveryKeptInputIsRefusedOrReadWithoutCrashing) {
  int inputs = 0;
  for (const auto& dir : std::filesystem::directory_iterator(kRegressions)) {
    if (!dir.is_directory()) continue;
    for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
      ++inputs;
      SCOPED_TRACE(entry.path().string());
      try {
        read_as(dir.path().filename().string(), entry.path());
      } catch (const InputError&) {
        // Refused (ReaderCrashed: the library crashed in its child, by a signal). A sanitizer's report
        // in our code in the child is a std::runtime_error, which fails the test.
      }
    }
  }
  EXPECT_GT(inputs, 0);
}

}  // namespace
}  // namespace vcrf
