// vcrf post: converts a toolpath file (CSV or JSON) to APT CL data or to G-code for a machine.
#include <iostream>

#include "cli_common.h"
#include "io/atomic_file.h"
#include "commands.h"
#include "post_args.h"
#include "vcrf/error.h"
#include "vcrf/toolpath_io.h"

namespace vcrf::cli {
namespace {

constexpr const char* kUsage = R"(Usage: vcrf post --toolpath FILE --out FILE [--format apt|gcode] [--machine FILE.json]
                 [--cutter torus|bullnose] [--ro MM] [--ri MM] [APT options]

Writes a toolpath (CSV or JSON, from vcrf plan) as APT CL data (GOTO/x,y,z,i,j,k with the 7-parameter
CUTTER record) or as 5-axis G-code for the machine described by --machine (docs/post-processing.md,
examples in docs/machines/). The format defaults from the --out extension (.apt/.cl/.cls, .nc/.ngc/.gcode).
The output is written atomically. For G-code, every cutting segment keeps one rotary solution (split,
with a warning, where the limits allow none), and cut blocks are subdivided until the machine's
joint-linear interpolation keeps the tip within --linearisation-tolerance of the planned motion; the
blocks written and added, the largest deviation left and the warnings are printed.)";

}  // namespace

int run_post(const std::vector<std::string>& args) {
  std::string toolpath_file, out, format;
  CutterArgs cutter_args;
  PostArgs post_args;
  po::options_description desc("Options");
  desc.add_options()("help,h", "show this help")
      ("toolpath", po::value(&toolpath_file)->required(), "toolpath file (CSV or JSON) to convert")
      ("out,o", po::value(&out)->required(), "APT or G-code file to write (replaced atomically; - for standard output)")
      ("format", po::value(&format), "apt or gcode (default: from the --out extension)");
  add_cutter_options(desc, cutter_args);
  add_post_options(desc, post_args);
  desc.add_options()("quiet,q", "print nothing but errors");
  po::variables_map vm;
  if (!parse_or_help(args, desc, kUsage, vm)) return kExitOk;

  const Cutter cutter = cutter_args.cutter();
  if (format.empty()) {
    format = format_from_extension(out);
    if (!is_post_format(format))
      throw InputError("cannot tell the format from --out '" + out +
                       "': it must be apt or gcode, given by --format or by an extension .apt/.cl/.cls or .nc/.ngc/.gcode");
  }
  if (!is_post_format(format)) throw InputError("--format must be apt or gcode, not '" + format + "'");
  prepare_post(vm, format, post_args);
  require_writable(out);
  const Toolpath path = read_toolpath(toolpath_file);
  check_planned_cutter(path, cutter, toolpath_file);
  const PostOutcome outcome = write_post_output(path, cutter, format, post_args, out);
  const bool summary = !vm.count("quiet") && out != "-";  // --out -: the program is standard output
  print_post_outcome(outcome, "vcrf post", !summary, std::cout, std::cerr);
  if (summary)
    std::cout << "vcrf post: " << path.positions.size() << " positions from " << toolpath_file << " written as "
              << format << " to " << out << "\n";
  return kExitOk;
}

}  // namespace vcrf::cli
