// Pieces every vcrf command shares: cutter and surface options, exit codes, number checks.
#pragma once

#include <boost/program_options.hpp>
#include <string>
#include <vector>

#include "vcrf/cutter.h"

namespace vcrf::cli {

namespace po = boost::program_options;

/// Exit codes: 0 success, 1 the check failed (verify), 2 bad input or usage.
inline constexpr int kExitOk = 0;
inline constexpr int kExitCheckFailed = 1;
inline constexpr int kExitBadInput = 2;

struct CutterArgs {
  std::string kind = "torus";
  double ro = 6.7;
  double ri = 6.0;
  [[nodiscard]] Cutter cutter() const;  // @throw InputError
};

/// Adds --cutter, --ro, --ri.
void add_cutter_options(po::options_description& desc, CutterArgs& args);

/// Parses `args` (without the command name) against `desc`; returns false and prints help if --help.
/// @throw po::error on unknown or malformed options.
bool parse_or_help(const std::vector<std::string>& args, const po::options_description& desc,
                   const std::string& usage, po::variables_map& vm);

}  // namespace vcrf::cli
