#include "python_script.h"

#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <cstdlib>
#include <signal.h>

#include <filesystem>

#include "vcrf/error.h"

namespace vcrf::cli {
namespace {

std::filesystem::path binary_dir() {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path() : self.parent_path();
}

}  // namespace

std::string find_plot_script() {
  if (const char* env = std::getenv("VCRF_PLOT_SCRIPT"); env && *env) {
    if (!std::filesystem::is_regular_file(env)) throw InputError(std::string("VCRF_PLOT_SCRIPT=") + env + " is not a file");
    return env;
  }
  const std::filesystem::path dir = binary_dir();
  for (const std::filesystem::path& p : {dir / "vcrf_plot.py", dir / ".." / "share" / "vcrf" / "vcrf_plot.py"})
    if (std::filesystem::is_regular_file(p)) return p.string();
  throw InputError("cannot find the plotting script vcrf_plot.py beside " + dir.string() +
                   " or in ../share/vcrf; set VCRF_PLOT_SCRIPT to its path");
}

std::string find_python_with_matplotlib() {
  std::vector<std::string> candidates;
  if (const char* env = std::getenv("VCRF_PYTHON"); env && *env) candidates = {env};
  else candidates = {"python3", "/usr/bin/python3"};
  for (const std::string& python : candidates)
    if (run_program(python, {"-c", "import matplotlib"}, true) == 0) return python;
  throw InputError("vcrf plot needs Python 3 with matplotlib; tried " + candidates.front() +
                   (candidates.size() > 1 ? " and " + candidates.back() : std::string()) +
                   ". Install python3-matplotlib (bash scripts/install-deps.sh) or set VCRF_PYTHON");
}

int run_program(const std::string& program, const std::vector<std::string>& args, bool silence_output) {
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(program.c_str()));
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) return 127;
  if (pid == 0) {
    signal(SIGPIPE, SIG_DFL);  // vcrf ignores it (EPIPE instead); the program gets the default back
    if (silence_output) {
      const int null = open("/dev/null", O_WRONLY);
      if (null >= 0) dup2(null, STDOUT_FILENO), dup2(null, STDERR_FILENO);
    }
    execvp(program.c_str(), argv.data());
    _exit(127);
  }
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return 127;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

}  // namespace vcrf::cli
