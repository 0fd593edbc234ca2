// The vcrf subcommands; each returns the process exit code.
#pragma once

#include <string>
#include <vector>

namespace vcrf::cli {

int run_plan(const std::vector<std::string>& args);
int run_verify(const std::vector<std::string>& args);
int run_tessellate(const std::vector<std::string>& args);
int run_compare(const std::vector<std::string>& args);
int run_bench(const std::vector<std::string>& args);
int run_baselines(const std::vector<std::string>& args);
int run_post(const std::vector<std::string>& args);
int run_export(const std::vector<std::string>& args);
int run_plot(const std::vector<std::string>& args);
int run_sweep(const std::vector<std::string>& args);
int run_sweep_merge(const std::vector<std::string>& args);

}  // namespace vcrf::cli
