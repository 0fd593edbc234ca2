// vcrf sweep merge: joins the CSVs of a sweep's shards into one, sorted by run id.
#include <cstdio>
#include <iostream>

#include "cli_common.h"
#include "commands.h"
#include "io/atomic_file.h"
#include "vcrf/error.h"
#include "vcrf/sweep_csv.h"

namespace vcrf::cli {
namespace {

constexpr const char* kUsage = R"(Usage: vcrf sweep merge SHARD.csv [SHARD.csv ...] --out FILE [--allow-missing]

Joins the CSV files that the shards of one sweep wrote (vcrf sweep --shard I/N) into one file sorted by
run id. The files must share one header; a run id held twice is refused; run ids that no file holds
are listed and refused unless --allow-missing.)";

/// "1, 4, 7" for the first few ids, then how many more.
std::string list_ids(const std::vector<int>& ids) {
  constexpr std::size_t kShown = 20;
  std::string text;
  for (std::size_t k = 0; k < ids.size() && k < kShown; ++k) text += (k ? ", " : "") + std::to_string(ids[k]);
  if (ids.size() > kShown) text += " and " + std::to_string(ids.size() - kShown) + " more";
  return text;
}

}  // namespace

int run_sweep_merge(const std::vector<std::string>& args) {
  std::vector<std::string> inputs;
  std::string out;
  po::options_description desc("Options");
  desc.add_options()("help,h", "show this help")
      ("input", po::value(&inputs)->required(), "a shard's CSV file (positional, repeatable)")
      ("out,o", po::value(&out)->required(), "merged CSV file to write (atomically)")
      ("allow-missing", "write the merge even when some run ids are missing (they are still listed)")
      ("quiet,q", "print nothing but errors");
  po::positional_options_description positional;
  positional.add("input", -1);
  po::variables_map vm;
  po::store(po::command_line_parser(args).options(desc).positional(positional).style(kOptionStyle).run(), vm);
  if (vm.count("help")) {
    std::cout << kUsage << "\n\n" << desc << "\n";
    return kExitOk;
  }
  if (!vm.count("input")) throw InputError("no shard CSV files given (vcrf sweep merge SHARD.csv ... --out FILE)");
  po::notify(vm);

  std::vector<SweepCsvFile> files;
  for (const std::string& name : inputs) files.push_back({name, read_text_file(name, "sweep CSV")});
  const SweepMerge merged = merge_sweep_csvs(files);
  const std::size_t missing = merged.missing_ids.size();
  if (missing > 0 && !vm.count("allow-missing"))
    throw InputError(std::to_string(missing) + " of " + std::to_string(merged.grid_runs) +
                     " run ids are in none of the files: " + list_ids(merged.missing_ids) +
                     " (run the missing shards, or pass --allow-missing)");
  write_file_atomically(out, merged.csv);
  if (missing > 0)
    std::cerr << "vcrf sweep merge: warning: " << missing << " of " << merged.grid_runs
              << " run ids missing: " << list_ids(merged.missing_ids) << "\n";
  if (!vm.count("quiet"))
    std::printf("vcrf sweep merge: %d of %d runs from %zu files; written %s\n",
                merged.grid_runs - static_cast<int>(missing), merged.grid_runs, files.size(), out.c_str());
  return kExitOk;
}

}  // namespace vcrf::cli
