// vcrf: two-contact positioning of a toroidal cutter for 5-axis machining (VCRF method).
#include <signal.h>

#include <cerrno>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "cli_common.h"
#include "commands.h"
#include "io/atomic_file.h"
#include "io/file_reading.h"
#include "vcrf/error.h"

namespace {

constexpr const char* kUsage = R"(vcrf - two-contact tool positioning for 5-axis machining (vertical and circular ray firing)

Usage:
  vcrf plan   [options]   plan a toolpath on a surface (default: the paper's convex surface)
  vcrf verify [options]   check a toolpath against a surface and cutter, independently of the planner
  vcrf tessellate [opts]  write a Bézier surface as a triangle mesh (STL binary or ASCII, OBJ)
  vcrf compare [options]  plan one footprint on two or more surfaces and tabulate the differences
  vcrf bench [options]    time named workloads against the paper-faithful full-grid baseline
  vcrf baselines [opts]   passes and cutting length each strategy needs for a scallop target
  vcrf post   [options]   write a toolpath as APT CL data or as 5-axis G-code for a machine file
  vcrf export [options]   write the part, tool positions, contacts and simulated surface for ParaView/MeshLab
  vcrf plot   [options]   draw the contacts (the paper's Figure 10) and the simulated surface as PNG
  vcrf sweep [options]    plan and verify a grid of parameters, one CSV row per run (sweep merge: join shards)
  vcrf --help | vcrf COMMAND --help

Exit codes: 0 success, 1 verification failed, 2 bad input.)";

/// `status`, unless what was printed on standard output could not all be written (a closed pipe, a full
/// disk): then says so and returns the bad-input status. Files are written and renamed before the
/// summary is printed, so a summary lost this way never leaves a half-written file.
int checked_stdout(int status, const std::string& command) {
  errno = 0;
  std::cout.flush();
  const bool flushed = std::fflush(stdout) == 0;
  if (flushed && std::cout && !std::ferror(stdout)) return status;
  const int error = errno;
  std::cerr << "vcrf" << (command.empty() ? "" : " " + command) << ": error: cannot write to standard output: "
            << (error != 0 ? vcrf::describe_file_error(std::error_code(error, std::generic_category())) : "write failed")
            << "\n";
  return vcrf::cli::kExitBadInput;
}

int run(const std::string& command, std::vector<std::string> args);

}  // namespace

int main(int argc, char** argv) {
  // A closed pipe on standard output is an error with a message (EPIPE), not a silent death by SIGPIPE.
  ::signal(SIGPIPE, SIG_IGN);
  vcrf::remove_temp_files_on_interrupt();
  std::vector<std::string> args(argv + 1, argv + argc);
  const std::string command = args.empty() ? std::string() : args[0];
  return checked_stdout(run(command, args), command);
}

namespace {

int run(const std::string& command, std::vector<std::string> args) {
  using namespace vcrf::cli;
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    std::cout << kUsage << "\n";
    return args.empty() ? kExitBadInput : kExitOk;
  }
  args.erase(args.begin());
  try {
    if (command == "plan") return run_plan(args);
    if (command == "verify") return run_verify(args);
    if (command == "tessellate") return run_tessellate(args);
    if (command == "compare") return run_compare(args);
    if (command == "bench") return run_bench(args);
    if (command == "baselines") return run_baselines(args);
    if (command == "post") return run_post(args);
    if (command == "export") return run_export(args);
    if (command == "plot") return run_plot(args);
    if (command == "sweep") return run_sweep(args);
    std::cerr << "vcrf: unknown command '" << command << "' (try vcrf --help)\n";
    return kExitBadInput;
  } catch (const vcrf::InputError& e) {
    std::cerr << "vcrf " << command << ": error: " << e.what() << "\n";
  } catch (const boost::program_options::error& e) {
    std::cerr << "vcrf " << command << ": error: " << e.what() << " (try vcrf " << command << " --help)\n";
  } catch (const std::exception& e) {
    std::cerr << "vcrf " << command << ": error: " << e.what() << "\n";
  }
  return kExitBadInput;
}

}  // namespace
