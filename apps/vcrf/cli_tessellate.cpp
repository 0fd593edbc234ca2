// vcrf tessellate: writes a part of faces (Bézier, NURBS, multi-patch, STEP/IGES) as a triangle mesh
// (binary or ASCII STL, OBJ).
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <iostream>

#include "cli_common.h"
#include "io/atomic_file.h"
#include "commands.h"
#include "vcrf/error.h"
#include "vcrf/mesh_export.h"
#include "vcrf/tessellate.h"

namespace vcrf::cli {
namespace {

constexpr int kDefaultCells = 64;

constexpr const char* kUsage = R"(Usage: vcrf tessellate --surface NAME|FILE --out FILE [--format stl|stl-ascii|obj]
                       [--cells N | --cells-u N --cells-v M | --spacing MM]

Writes the part as a triangle mesh: each face a uniform grid of points S(u, v) on the surface, two
triangles per grid cell, all facing +z (the side the tool comes from), cut along the face's trim. Every vertex lies exactly on the surface;
the triangles deviate from it by O(cell size squared). The mesh is written to a temporary file beside
--out and renamed over it, so a failed run never leaves a partial file.

Resolution, one of:
  --cells N                 N x N cells a face (default 64 x 64: 8192 triangles a face)
  --cells-u N --cells-v M   N cells along u (the control net's rows), M along v (its columns)
  --spacing MM              the fewest cells that keep every grid edge at most MM long (bounded through
                            each face's proven speed bound); a cell's diagonal is at most its two edges together,
                            about 1.4 MM where the grid is near square, as on the paper's surfaces

Formats: stl (binary STL, float32 coordinates), stl-ascii (ASCII STL, 9 significant digits), obj
(Wavefront OBJ with shared vertices, 12 significant digits). Default: from the --out extension,
.stl -> stl, .obj -> obj.)";

/// The format named by --format, or else by the extension of --out.
MeshFormat choose_format(const std::string& format, const std::string& out) {
  if (!format.empty()) return mesh_format_from_string(format);
  std::string ext = std::filesystem::path(out).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".stl") return MeshFormat::StlBinary;
  if (ext == ".obj") return MeshFormat::Obj;
  throw InputError("cannot tell the mesh format from the name '" + out +
                   "' (expected .stl or .obj); give --format stl, stl-ascii or obj");
}

TriangleMesh tessellate_as_asked(const Part& part, const po::variables_map& vm) {
  const bool cells = vm.count("cells") > 0, cells_u = vm.count("cells-u") > 0, cells_v = vm.count("cells-v") > 0;
  const bool spacing = vm.count("spacing") > 0;
  if (static_cast<int>(cells) + static_cast<int>(cells_u || cells_v) + static_cast<int>(spacing) > 1)
    throw InputError("give only one of --cells, --cells-u with --cells-v, and --spacing");
  if (cells_u != cells_v) throw InputError("--cells-u and --cells-v go together; give both, or --cells N");
  if (spacing) return tessellate(part, vm["spacing"].as<double>());
  if (cells_u) return tessellate(part, vm["cells-u"].as<int>(), vm["cells-v"].as<int>());
  const int n = cells ? vm["cells"].as<int>() : kDefaultCells;
  return tessellate(part, n, n);
}

}  // namespace

int run_tessellate(const std::vector<std::string>& args) {
  std::string surface_spec, out, format;
  PartArgs part_args;
  po::options_description desc("Options");
  desc.add_options()("help,h", "show this help")
      ("surface", po::value(&surface_spec)->required(),
       "built-in surface (convex, concave, saddle: the paper's Table 1), a surface JSON file (Bézier, NURBS or a "
       "part of patches, docs/file-formats.md) or a STEP/IGES file (docs/cad-parts.md)")
      ("out,o", po::value(&out)->required(), "mesh file to write (replaced atomically; - for standard output with --format)")
      ("format", po::value(&format), "stl (binary), stl-ascii or obj (default: from the --out extension)")
      ("cells", po::value<int>(), "N x N grid cells (default 64)")
      ("cells-u", po::value<int>(), "cells along u (with --cells-v)")
      ("cells-v", po::value<int>(), "cells along v (with --cells-u)")
      ("spacing", po::value<double>(), "longest grid edge, mm: picks each face's cell counts");
  add_part_options(desc, part_args);
  po::variables_map vm;
  if (!parse_or_help(args, desc, kUsage, vm)) return kExitOk;

  const MeshFormat mesh_format = choose_format(format, out);
  require_writable(out);
  const Part part = load_part(surface_spec, part_args, false);
  if (part.mesh()) throw InputError(surface_spec + " is a mesh already: tessellate writes parts of faces as meshes");
  const TriangleMesh mesh = tessellate_as_asked(part, vm);
  write_mesh(mesh, out, mesh_format);
  if (out != "-")  // --out -: the mesh is standard output
    std::cout << "vcrf tessellate: " << mesh.triangles.size() << " triangles, " << mesh.vertices.size()
            << " vertices, written to " << out << "\n";
  return kExitOk;
}

}  // namespace vcrf::cli
