// Pieces every vcrf command shares: cutter and surface options, exit codes, number checks.
#pragma once

#include <boost/program_options.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "vcrf/cutter.h"
#include "vcrf/tool_body.h"
#include "vcrf/part.h"
#include "vcrf/part_io.h"
#include "vcrf/part_surface.h"
#include "vcrf/triangle_mesh.h"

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

/// The tool's body, shank and holder as the command line gives them (docs/cutters.md, "The tool body").
struct BodyArgs {
  std::string body_face = "ri";     ///< mm above the tip, or "ri"
  std::string body_length = "inf";  ///< mm above the insert centres, or "inf"
  std::string shank, holder;        ///< "D,L" or empty
  /// @throw InputError naming the option for a malformed or invalid value.
  [[nodiscard]] ToolBody body(const Cutter& cutter) const;
};

/// Adds --body-face, --body-length, --shank and --holder.
void add_body_options(po::options_description& desc, BodyArgs& args);

/// How parts are read, as the command line gives it: mesh import options and --faces.
struct PartArgs {
  PartLoadOptions load;
  std::string faces = "all";
  double read_time_limit_s = MeshImportOptions{}.time_limit_s;  ///< both readers' (CadImportOptions has the same)
  /// @throw InputError for a --faces that is not "all" or a comma-separated list of indices from 0.
  [[nodiscard]] PartLoadOptions options() const;
};

/// Adds --scale, --mesh-index, --faces and --read-time-limit.
void add_part_options(po::options_description& desc, PartArgs& args);

/// Loads `spec` (vcrf::load_part) and prints what was read (the part's notes) to stderr unless
/// `quiet`. @throw InputError
[[nodiscard]] Part load_part(const std::string& spec, const PartArgs& args, bool quiet);

/// The part as the planner's surface, sampled `spacing_mm` apart; a mesh as itself (`mesh_model`
/// "exact") or as the smooth surface it approximates ("smooth", docs/meshes.md). @throw InputError
[[nodiscard]] std::unique_ptr<PartSurface> part_surface(const Part& part, double spacing_mm,
                                                        const std::string& mesh_model = "exact");

/// The shortest decimal text that reads back as `v` ("0.2", not "0.20000000000000001").
[[nodiscard]] std::string shortest_decimal(double v);

/// An option bound to `target` whose default, shown by --help, is its current value as
/// shortest_decimal() writes it.
[[nodiscard]] po::typed_value<double>* decimal_value(double* target);

/// The part's bounds, of which the default footprint covers the XY extent (Part::bounds: a mesh's
/// vertices, a dense sampling of each face inside its trim).
[[nodiscard]] inline const Box3& part_bounds(const Part& part) { return part.bounds(); }

/// Warns on stderr (unless `quiet`) when the tool is wider than the part in both x and y: every
/// position then rests on the part's rim or corners, which is rarely what was meant.
void warn_if_tool_larger(const Part& part, const Box3& bounds, const Cutter& cutter, bool quiet);

/// The mesh's largest vertical distance from its smooth model (--mesh-model smooth), mm: the gap a
/// smoothed plan's contacts can leave (SmoothedMeshSurface::max_deviation_from_mesh).
[[nodiscard]] double smooth_model_deviation(const TriangleMesh& mesh);

/// verify's --contact-tolerance: a number of mm, or "auto": `tolerance` plus the mesh's deviation from its
/// smooth model (for a patch, `tolerance`); `note` gets a line saying what auto chose. @throw InputError
[[nodiscard]] double contact_tolerance(const std::string& text, const Part& part, double tolerance, std::string& note);

/// Adds --cutter, --ro, --ri.
void add_cutter_options(po::options_description& desc, CutterArgs& args);

/// The whole text of `file`; `what` says what it is for the message ("grid file").
/// @throw InputError naming the file when it cannot be read.
[[nodiscard]] std::string read_text_file(const std::string& file, const std::string& what);

/// The command-line style of every command: boost's default without abbreviations, which would take
/// "--part x.step" for "--part-name x.step" and plan on the default surface without a word.
inline constexpr int kOptionStyle = po::command_line_style::default_style & ~po::command_line_style::allow_guessing;

/// Parses `args` (without the command name) against `desc`; returns false and prints help if --help.
/// @throw po::error on unknown or malformed options.
bool parse_or_help(const std::vector<std::string>& args, const po::options_description& desc,
                   const std::string& usage, po::variables_map& vm);

}  // namespace vcrf::cli
