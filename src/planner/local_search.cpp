#include "planner/local_search.h"

#include <Eigen/Dense>
#include <array>
#include <cmath>

namespace vcrf {
namespace {

constexpr int kDirections[8][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {1, -1}, {-1, 1}, {-1, -1}};
constexpr double kNewtonFromFraction = 1;   // Newton is tried before the compass's first step,
constexpr double kNewtonRetry = 1.0 / 16;  // and again each time its steps shrink this much more
constexpr int kMaxNewtonSteps = 30;
constexpr double kDifferenceFraction = 1e-4;  // finite-difference spacing, as a fraction of the first step
constexpr double kEigenFloor = 1e-6;          // relative: a Hessian eigenvalue below this is taken as this
constexpr int kLineSearchHalvings = 6;        // a Newton step is halved at most this often before it is given up
// Guard: every round halves the step or lowers f strictly, so the search ends, but a value that keeps
// creeping down by round-off could take a very long time: at most this many rounds (28 evaluations each).
constexpr int kMaxCompassRounds = 100'000;

struct Search {
  ParamCost f;
  const LocalSearchOptions& opt;
  LocalSearchResult r;
  std::array<double, kStallMoves> recent{};  // values after the last accepted moves (ring)
  int moves = 0;
  bool settled = false;  // stalled on a flat valley: nothing left worth gaining

  /// True once the last kStallMoves moves gained less than the value tolerance together.
  bool stalled() const {
    return opt.value_tolerance > 0 && moves >= kStallMoves && recent[moves % kStallMoves] - r.value < opt.value_tolerance;
  }

  double eval(const Vec2& x) {
    ++r.evaluations;
    return f(x);
  }
  Vec2 clamp(const Vec2& x) const { return x.cwiseMax(opt.lo).cwiseMin(opt.hi); }
  bool accept(const Vec2& x, double v) {
    recent[moves++ % kStallMoves] = r.value;
    r.x = x;
    r.value = v;
    if (opt.abort_at && opt.abort_at(x)) r.aborted = true;
    return r.aborted;
  }

  /// Compass search from the current point down to `fraction` of the first step. Returns the final
  /// fraction, or a negative number if aborted.
  double compass(double fraction, double stop) {
    int successes = 0;
    for (int round = 0; round < kMaxCompassRounds && fraction > stop; ++round) {
      Vec2 best_x = r.x;
      double best_v = r.value;
      for (const auto& d : kDirections) {
        const Vec2 x = clamp(r.x + Vec2(d[0] * opt.step.x(), d[1] * opt.step.y()) * fraction);
        if (x == r.x) continue;
        const double v = eval(x);
        if (v < best_v) best_v = v, best_x = x;
      }
      if (best_v < r.value) {
        const Vec2 move = best_x - r.x;
        if (accept(best_x, best_v)) return -1;
        // Pattern move (Hooke and Jeeves): carry on along the move, doubling, while it keeps paying;
        // this follows valleys that no compass direction lies along.
        for (double t = 1; t < 1e6; t *= 2) {
          const Vec2 y = clamp(r.x + t * move);
          const double v = y == r.x ? r.value : eval(y);
          if (!(v < r.value)) break;
          if (accept(y, v)) return -1;
        }
        if (stalled()) {
          settled = true;
          return stop;
        }
        if (++successes >= 2 && fraction < 1) fraction *= 2, successes = 0;
      } else {
        fraction *= 0.5;
        successes = 0;
      }
    }
    return fraction;
  }

  /// Newton steps with central differences at spacing h (per coordinate), within a trust region of
  /// `reach` steps of the compass. A coordinate on the box's edge whose slope points out of the box is
  /// held there (the optimum is on the edge) and Newton runs in the other one. Where the Hessian is not
  /// positive definite (away from the optimum of a curved valley) its eigenvalues are taken by magnitude,
  /// which still gives a descent direction. Returns true if it converged to steps below `stop`, false
  /// if it gave up (the compass search then carries on).
  bool newton(const Vec2& h, const Vec2& stop, double reach) {
    for (int it = 0; it < kMaxNewtonSteps; ++it) {
      // The stencil's centre: the current point, or one difference inside the box where the current
      // point is on its edge and the slope leads inwards (then the stencil's outer points are on the edge).
      Vec2 x = r.x;
      double f0 = r.value;
      bool held[2] = {false, false};
      for (int i = 0; i < 2; ++i) {
        const bool at_lo = x[i] - opt.lo[i] < h[i], at_hi = opt.hi[i] - x[i] < h[i];
        if (!at_lo && !at_hi) continue;
        if (at_lo && at_hi) return false;  // a box thinner than the differences
        Vec2 inward = x;
        inward[i] = at_lo ? opt.lo[i] + h[i] : opt.hi[i] - h[i];
        const double f_in = eval(inward);
        if (f_in >= f0) {
          held[i] = true;  // the slope points out of the box: the optimum is on its edge
        } else {
          if (accept(inward, f_in)) return true;  // lower already: keep it, whatever Newton does next
          x = inward, f0 = f_in;
        }
      }
      if (held[0] && held[1]) {
        // A corner of the box with both slopes pointing out: the optimum is the corner itself.
        const Vec2 corner(x[0] - opt.lo[0] < opt.hi[0] - x[0] ? opt.lo[0] : opt.hi[0],
                          x[1] - opt.lo[1] < opt.hi[1] - x[1] ? opt.lo[1] : opt.hi[1]);
        const double f_corner = corner == x ? f0 : eval(corner);
        if (f_corner < r.value) accept(corner, f_corner);
        return true;
      }
      Vec2 step(0, 0);
      if (held[0] || held[1]) {
        const int i = held[0] ? 1 : 0;
        Vec2 e(0, 0);
        e[i] = h[i];
        const double fp = eval(x + e), fm = eval(x - e);
        const double g = (fp - fm) / (2 * h[i]), curv = (fp - 2 * f0 + fm) / (h[i] * h[i]);
        if (!std::isfinite(g) || !(curv > 0)) return false;
        step[i] = -g / curv;
      } else {
        const double fxp = eval(x + Vec2(h.x(), 0)), fxm = eval(x - Vec2(h.x(), 0));
        const double fyp = eval(x + Vec2(0, h.y())), fym = eval(x - Vec2(0, h.y()));
        const double fpp = eval(x + h), fmm = eval(x - h);
        if (!std::isfinite(fxp + fxm + fyp + fym + fpp + fmm)) return false;
        const Vec2 g((fxp - fxm) / (2 * h.x()), (fyp - fym) / (2 * h.y()));
        Eigen::Matrix2d H;
        H(0, 0) = (fxp - 2 * f0 + fxm) / (h.x() * h.x());
        H(1, 1) = (fyp - 2 * f0 + fym) / (h.y() * h.y());
        // f(x + h) = f0 + g.h + (Hxx hx^2 + 2 Hxy hx hy + Hyy hy^2) / 2, and likewise for x - h.
        H(0, 1) = H(1, 0) = ((fpp + fmm - 2 * f0) / 2 - (H(0, 0) * h.x() * h.x() + H(1, 1) * h.y() * h.y()) / 2) /
                            (h.x() * h.y());
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(H);
        const Vec2 lambda = eig.eigenvalues().cwiseAbs();
        if (!(lambda.maxCoeff() > 0) || !lambda.allFinite()) return false;
        const Vec2 floor = lambda.cwiseMax(kEigenFloor * lambda.maxCoeff());
        const Eigen::Matrix2d& V = eig.eigenvectors();
        step = -V * (V.transpose() * g).cwiseQuotient(floor);
      }
      // Trust region: at most `reach` compass steps, whatever the quadratic model says.
      const double scale = step.cwiseAbs().cwiseQuotient(opt.step).maxCoeff() / reach;
      if (scale > 1) step /= scale;
      double t = 1;
      bool improved = false;
      for (int k = 0; k < kLineSearchHalvings; ++k) {
        const Vec2 y = clamp(x + t * step);
        const double v = eval(y);
        if (v < r.value) {
          const double gain = r.value - v;
          if (accept(y, v) || gain < opt.value_tolerance) return true;
          improved = true;
          break;
        }
        t *= 0.5;
      }
      if (!improved) return false;
      if ((t * step).cwiseAbs().cwiseQuotient(stop).maxCoeff() < 2) return true;
    }
    return false;
  }
};

}  // namespace

LocalSearchResult local_minimize(ParamCost f, const Vec2& start,
                                 const LocalSearchOptions& opt) {
  Search s{f, opt, {}};
  s.r.x = start;
  s.r.value = s.eval(start);
  if (opt.abort_at && opt.abort_at(start)) {
    s.r.aborted = true;
    return s.r;
  }
  // Finite-difference spacing: a Hessian from differences at spacing h carries round-off of about
  // eps |f| / h^2, so h stays near eps^(1/4) of a step; the optimum of the local quadratic found with it
  // is still exact to O(h^2 f''') in position, far below any stop asked.
  const Vec2 h = opt.step * kDifferenceFraction;
  const Vec2 stop = opt.step * opt.stop_fraction;
  // Newton finishes what the compass finds. Starts are discrete minima of the samples, within a step or
  // two of their optimum, so Newton (within a trust region of two compass steps) is tried first, and
  // again each time the compass's steps shrink by kNewtonRetry: a compass search crawls along the long,
  // nearly flat valleys of the circular rays' angles (where tool and surface nearly conform), which
  // Newton crosses in a step or two. Where Newton fails (not locally convex, a minimum on a crease)
  // the compass carries on, down to the stop.
  double fraction = 1.0;
  double next_newton = kNewtonFromFraction;
  while (true) {
    fraction = s.compass(fraction, std::max(next_newton, opt.stop_fraction));
    if (fraction < 0 || s.settled || s.r.aborted || fraction <= opt.stop_fraction) return s.r;
    if (s.newton(h, stop, 2 * fraction) || s.r.aborted) return s.r;
    next_newton *= kNewtonRetry;
    fraction = std::min(fraction * 2, 1.0);
  }
}

}  // namespace vcrf
