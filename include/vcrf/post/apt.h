// APT CL data (multi-axis GOTO/x,y,z,i,j,k records) for a toolpath (docs/file-formats.md, "APT CL data").
#pragma once

#include <optional>
#include <string>

#include "vcrf/cutter.h"
#include "vcrf/toolpath.h"

namespace vcrf {

struct AptOptions {
  std::string part_name = "VCRF";      ///< PARTNO text (upper-cased, commas dropped)
  double cut_feed_mm_per_min = 1000;   ///< FEDRAT of the cutting moves
  /// FEDRAT of the move into the first cut of a segment (from its approach or lift row); unset: the cut feed.
  std::optional<double> plunge_feed_mm_per_min;
  /// Part-frame z the tool retracts to between passes; unset: 25 mm above the highest tip.
  std::optional<double> safe_z_mm;
  /// APT h (height of the cutter); unset: 2 Ri, the height of the cutter solid vcrf models.
  std::optional<double> tool_height_mm;
  int decimals = 6;                    ///< digits after the point in every record
};

/// Default retract height: this far above the highest tip of the toolpath.
inline constexpr double kAptDefaultSafeClearanceMm = 25.0;

/// The CL file: PARTNO, UNITS/MM, MULTAX/ON, CUTTER/d,r,e,f,a,b,h, then per motion group (a segment
/// with its links, or a pass of the paper's scheme) a RAPID approach along the first row's axis from
/// the safe height, one GOTO per row by its kind (cut rows under the cut FEDRAT, the first cut of a
/// segment under the plunge FEDRAT, link rows each after a RAPID), a RAPID retract along the last
/// axis to the safe height; END, FINI.
/// @throw InputError if the options are not finite and positive where they must be.
[[nodiscard]] std::string toolpath_to_apt(const Toolpath& path, const Cutter& cutter, const AptOptions& options);

}  // namespace vcrf
