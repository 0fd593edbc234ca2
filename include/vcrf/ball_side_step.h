// The ball-end mill's scallop in closed form, and the passes a ball needs to hold a target over a part
// (docs/scallop.md, "A ball-end mill in closed form"): baseline (d) of `vcrf baselines`.
#pragma once

#include <vector>

#include "vcrf/motion.h"
#include "vcrf/part_surface.h"

namespace vcrf {

/// The ridge between two passes of a ball of radius `radius` whose contacts lie `step_mm` apart (arc
/// length) on a cross section of curvature `curvature` (1/mm; > 0 convex, < 0 concave, 0 a plane),
/// measured along the surface normal at the crest. Exact for a cross section that is a line or a circle
/// (a plane, a cylinder along the feed). +inf where the two balls' sections no longer meet.
/// @throw InputError for a non-positive radius or step, or a concave section tighter than the ball
/// (curvature <= -1 / radius: the ball cannot touch it at one point).
[[nodiscard]] double ball_ridge_mm(double radius, double curvature, double step_mm);

/// The inverse: the largest arc-length step whose ridge is `target_mm` (monotone, bisected to 1e-12 mm).
/// @throw InputError as ball_ridge_mm, and for a non-positive target.
[[nodiscard]] double ball_side_step_mm(double radius, double curvature, double target_mm);

/// The passes a ball of `radius` needs over a part to hold `target_mm` (vertical, as the ridge is measured
/// in the simulation and by the scallop search).
struct BallStepReport {
  int passes = 0;
  double cutting_length_mm = 0;    ///< the ball centre's path (= the tip's) over every pass, on the part
  std::vector<double> offsets_mm;  ///< each pass line across the passes (along n)
  std::vector<double> curvatures;  ///< the worst cross-feed normal curvature (1/mm) each step was sized by
};

/// Steps across the part (its outline within options.boundary, passes along options.raster_angle_deg,
/// the first and last on the region's edges as the scallop search places them): at each pass line, the
/// step is the smallest over the line's stations (options.forward_step_mm apart) and over the next line's
/// of ball_side_step_mm(radius, kappa, target n_z) along the cross-feed tangent, projected on n: kappa
/// the surface's normal curvature across the feed there (finite differences of height_at 2 mm apart),
/// n_z the normal's vertical component (a ridge h along the normal stands h / n_z above the surface).
/// @throw InputError for bad options or radius, a region no pass line crosses, or more than max_passes.
[[nodiscard]] BallStepReport ball_side_steps(const PartSurface& part, const MotionOptions& options, double radius,
                                             double target_mm, int max_passes = 5000);

}  // namespace vcrf
