// The post-processing options shared by `vcrf plan` and `vcrf post`: APT CL data or 5-axis G-code.
#pragma once

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "cli_common.h"
#include "vcrf/post/apt.h"
#include "vcrf/post/gcode.h"
#include "vcrf/post/machine.h"
#include "vcrf/toolpath.h"

namespace vcrf::cli {

struct PostArgs {
  std::string machine_file;
  AptOptions apt;
  GcodeOptions gcode;
  std::optional<Machine> machine;  ///< read by load_machine
};

/// Adds --machine, --feed, --plunge-feed, --safe-z, --tool-height, --part-name, and for G-code
/// --linearisation-tolerance, --axis-tolerance, --rtcp, --inverse-time.
void add_post_options(po::options_description& desc, PostArgs& args);

/// True for the formats the post writes: "apt" and "gcode".
[[nodiscard]] bool is_post_format(const std::string& format);

/// The format named by an output file's extension: .apt/.cl/.cls apt, .nc/.ngc/.gcode gcode,
/// .json json, anything else csv.
[[nodiscard]] std::string format_from_extension(const std::string& out);

/// Checks the options against `format` and reads the machine file for gcode, before any long work.
/// @throw InputError when --machine is missing for gcode, given for another format, or the file is bad.
void prepare_post(const po::variables_map& vm, const std::string& format, PostArgs& args);

/// What the post reports to the user: a summary line (G-code: blocks written and added, the largest
/// deviation left) and the warnings, each naming a location.
struct PostOutcome {
  std::string summary;
  std::vector<std::string> warnings;
};

/// Writes `path` as APT or G-code to `out`, atomically. @throw InputError
[[nodiscard]] PostOutcome write_post_output(const Toolpath& path, const Cutter& cutter, const std::string& format,
                                            const PostArgs& args, const std::string& out);

/// The warnings to `err` (always, "vcrf COMMAND: warning: ..."), the summary to `out` unless quiet.
void print_post_outcome(const PostOutcome& outcome, const std::string& command, bool quiet, std::ostream& out,
                        std::ostream& err);

}  // namespace vcrf::cli
