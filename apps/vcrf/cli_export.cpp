// vcrf export: the part, the tool positions, the contacts, tool glyphs and the simulated height map
// as VTK and PLY files for ParaView and MeshLab.
#include <filesystem>
#include <iostream>
#include <utility>
#include <vector>

#include "cli_common.h"
#include "io/atomic_file.h"
#include "io/file_reading.h"
#include "commands.h"
#include "progress_display.h"
#include "vcrf/error.h"
#include "vcrf/simulate.h"
#include "vcrf/tessellate.h"
#include "vcrf/toolpath_io.h"
#include "vcrf/viewer_export.h"

namespace vcrf::cli {
namespace {

constexpr const char* kUsage = R"(Usage: vcrf export --toolpath FILE --out-dir DIR [--surface NAME|FILE] [--cutter ...] [--ro MM] [--ri MM]
                   [--glyph-every N] [--axis-length MM] [--grid MM] [--no-map] [--cells N]

Writes, each as DIR/NAME.vtk (VTK legacy PolyData, ParaView) and DIR/NAME.ply (ASCII PLY, MeshLab):
  surface     the part's triangles (each face of a part of faces tessellated into --cells x --cells cells)
  axes        one segment per position from the tip along the axis; cell scalars pass, index, lift
  contacts    p1 and p2 as points; scalars which (1, 2), status, pass, index
  tools       a coarse torus at every --glyph-every-th cut position (0: none)
  height_map  the simulated machined surface (vcrf verify --simulate): the design surface on the
              grid with scalar height_mm (envelope - surface), covered, pass, and colours from blue
              (gouge) through white to red (material left); skipped with --no-map)";

}  // namespace

int run_export(const std::vector<std::string>& args) {
  std::string toolpath_file, surface_spec = "convex", out_dir;
  CutterArgs cutter_args;
  PartArgs part_args;
  SimulateOptions sim;
  int glyph_every = 40, cells = 150;
  double axis_length = 30;
  po::options_description desc("Options");
  desc.add_options()("help,h", "show this help")
      ("toolpath", po::value(&toolpath_file)->required(), "toolpath file (CSV or JSON)")
      ("surface", po::value(&surface_spec)->default_value(surface_spec), "built-in surface name, surface JSON file (Bézier, NURBS or a part of patches), STEP/IGES file, or mesh file")
      ("out-dir", po::value(&out_dir)->required(), "directory to write into (created if missing)");
  add_part_options(desc, part_args);
  add_cutter_options(desc, cutter_args);
  desc.add_options()
      ("glyph-every", po::value(&glyph_every)->default_value(glyph_every), "a tool glyph every N cut positions (0: none)")
      ("axis-length", decimal_value(&axis_length), "length of the axis segments, mm")
      ("cells", po::value(&cells)->default_value(cells), "parts of faces: cells per side of each face's surface mesh")
      ("grid", decimal_value(&sim.grid_mm), "height map grid, mm")
      ("no-map", "do not simulate or write the height map")
      ("quiet,q", "print nothing but errors");
  po::variables_map vm;
  if (!parse_or_help(args, desc, kUsage, vm)) return kExitOk;
  const bool quiet = vm.count("quiet") > 0;
  // Every option is checked before anything is written: a refused run leaves nothing behind.
  if (glyph_every < 0) throw InputError("--glyph-every must be 0 or more");
  if (!(axis_length > 0) || !std::isfinite(axis_length))
    throw InputError("--axis-length must be a positive number of mm");
  if (cells < 1 || cells > 4000) throw InputError("--cells must be 1 to 4000");
  if (!vm.count("no-map")) sim.validate();
  const Cutter cutter = cutter_args.cutter();
  const Part part = load_part(surface_spec, part_args, quiet);
  const Toolpath path = read_toolpath(toolpath_file);
  check_planned_cutter(path, cutter, toolpath_file);
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) throw InputError("cannot create output directory '" + out_dir + "': " + describe_file_error(ec));
  require_writable(std::filesystem::path(out_dir) / "surface.vtk");  // before the simulation's minutes

  // Every view is made (and every check run) before any file is written, and the files are renamed into
  // place together at the end: a refused or failed export leaves the directory as it was.
  std::vector<std::pair<std::string, ViewerData>> views;
  views.emplace_back("surface", surface_view(tessellate(part, cells, cells)));
  views.emplace_back("axes", axes_view(path, axis_length));
  views.emplace_back("contacts", contacts_view(path));
  if (glyph_every > 0) views.emplace_back("tools", tool_glyphs_view(path, cutter, glyph_every));
  if (!vm.count("no-map")) {
    ProgressDisplay display("simulating", "rows", !quiet);
    const SimulateProgress progress = [&](std::size_t done, std::size_t total) { display.update(done, total); };
    const SimulationReport r = simulate_machining(path, part, cutter, sim, progress);
    display.finish();
    views.emplace_back("height_map", height_map_view(r.map));
  }
  StagedFiles files;
  for (const auto& [name, data] : views) {
    files.add(std::filesystem::path(out_dir) / (name + ".vtk"), to_vtk(data, "vcrf " + name));
    files.add(std::filesystem::path(out_dir) / (name + ".ply"), to_ply(data));
  }
  files.commit();
  if (!quiet) std::cout << "vcrf export: wrote surface, axes, contacts" << (glyph_every > 0 ? ", tools" : "")
                        << (vm.count("no-map") ? "" : ", height_map") << " (.vtk and .ply) to " << out_dir << "\n";
  return kExitOk;
}

}  // namespace vcrf::cli
