// The sweep's CSV: one row per run (its parameters, the planner's counts and times, the verifier's
// verdict), and the merge of several shards' files into one. Columns: docs/sweep.md.
#pragma once

#include <string>
#include <vector>

#include "vcrf/sweep_grid.h"

namespace vcrf {

/// What one run measured.
struct SweepOutcome {
  int positions = 0;  ///< cut positions
  int lifts = 0;
  int two_contacts = 0, limited_at_p = 0, single_contact = 0, flat_contact = 0, no_surface = 0;
  double index_seconds = 0;   ///< building the planner (its shadow index), once per run
  double plan_seconds = 0;    ///< planning every position, after the index is built
  double verify_seconds = 0;  ///< the independent verifier over every cut position
  bool checked = false;       ///< some cut position had surface within reach (else no worst gouge)
  double worst_gouge_mm = 0;  ///< deepest penetration over the checked positions (negative: clearance)
  bool passed = true;         ///< the verifier's verdict
  int threads = 1;
  int passes = 0;                 ///< passes with a cut row
  double cutting_length_mm = 0;   ///< the tip's path over consecutive cut rows of each pass
  bool simulated = false;         ///< vcrf sweep --simulate: the swept surface was simulated
  double simulated_scallop_mm = 0;  ///< its largest scallop at least Ro + Ri inside the part (docs/simulation.md)
};

/// The header line, without the newline. Begins with run_id, grid_runs and grid_id.
[[nodiscard]] std::string sweep_csv_header();

/// The names of the columns that hold timings (they differ between otherwise equal runs).
[[nodiscard]] const std::vector<std::string>& sweep_csv_timing_columns();

/// Which sweep a row belongs to.
struct SweepIdentity {
  int grid_runs = 0;    ///< the number of runs in the whole grid (not the shard): a merge finds the missing
  std::string grid_id;  ///< sweep_grid_id(): a merge refuses rows of another sweep
};

/// One row, without the newline.
[[nodiscard]] std::string sweep_csv_row(const SweepRun& run, const SweepIdentity& sweep, const SweepOutcome& outcome);

/// One shard's CSV as read from a file.
struct SweepCsvFile {
  std::string name;  ///< for messages
  std::string text;
};

struct SweepMerge {
  std::string csv;               ///< the header, then every row sorted by run id
  int grid_runs = 0;             ///< the grid's size, as the rows give it
  std::vector<int> missing_ids;  ///< ids below grid_runs that no file holds
};

/// Joins shards' CSVs. @throw InputError naming the file (and line) for an empty file, a header that
/// differs from the first file's, a malformed row, rows that disagree on grid_runs or grid_id, a run id outside
/// 0..grid_runs-1 or held twice (in one file or two), or no rows at all.
[[nodiscard]] SweepMerge merge_sweep_csvs(const std::vector<SweepCsvFile>& files);

}  // namespace vcrf
