// vcrf verify: checks a toolpath against a surface and a cutter with the independent verifier.
#include <iostream>

#include "cli_common.h"
#include "commands.h"
#include "vcrf/toolpath_io.h"
#include "vcrf/verifier.h"

namespace vcrf::cli {
namespace {

constexpr const char* kUsage = R"(Usage: vcrf verify --toolpath FILE [--surface NAME|FILE] [--cutter torus|bullnose] [--ro MM] [--ri MM]
                   [--tolerance MM] [--sample-spacing MM]

Checks every cut position of a toolpath (CSV or JSON) against the surface and the cutter solid,
without the planner's ray code: dense sampling around each position, refinement of the worst point,
exact penetration depth; p1 and p2 must lie on the surface and on the tool. Exits 1 if any position
gouges deeper than the tolerance or a contact is off by more than it.)";

}  // namespace

int run_verify(const std::vector<std::string>& args) {
  std::string toolpath_file, surface_spec = "convex";
  CutterArgs cutter_args;
  MeshImportOptions mesh_opt;
  VerifyOptions opt;
  po::options_description desc("Options");
  desc.add_options()("help,h", "show this help")
      ("toolpath", po::value(&toolpath_file)->required(), "toolpath file (CSV or JSON) to check")
      ("surface", po::value(&surface_spec)->default_value(surface_spec),
       "built-in surface name, Bézier JSON file, or mesh file (checked on its triangles)");
  add_mesh_options(desc, mesh_opt);
  add_cutter_options(desc, cutter_args);
  desc.add_options()
      ("tolerance", po::value(&opt.tolerance_mm)->default_value(opt.tolerance_mm), "largest gouge and contact error accepted, mm")
      ("sample-spacing", po::value(&opt.sample_spacing_mm)->default_value(opt.sample_spacing_mm),
       "spacing of the verifier's dense surface samples, mm")
      ("quiet,q", "print only the verdict line");
  po::variables_map vm;
  if (!parse_or_help(args, desc, kUsage, vm)) return kExitOk;
  const Cutter cutter = cutter_args.cutter();
  const Part part = load_part(surface_spec, mesh_opt, vm.count("quiet") > 0);
  const Toolpath path = read_toolpath(toolpath_file);
  const VerifyReport report =
      part.mesh ? verify_toolpath(path, *part.mesh, cutter, opt) : verify_toolpath(path, *part.patch, cutter, opt);
  if (vm.count("quiet")) std::cout << (report.passed ? "PASS" : "FAIL") << "\n";
  else std::cout << format_verify_report(report, opt);
  return report.passed ? kExitOk : kExitCheckFailed;
}

}  // namespace vcrf::cli
