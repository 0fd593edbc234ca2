#include "simulate/covered_region.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace vcrf::simulate {
namespace {

struct PassContacts {
  std::vector<const ToolPosition*> cuts;  // cut positions with a contact, in file order
  double mean_across = 0;
};

std::vector<Vec2> contacts_xy(const ToolPosition& p) {
  std::vector<Vec2> xy;
  if (p.p1) xy.emplace_back(p.p1->x(), p.p1->y());
  if (p.p2) xy.emplace_back(p.p2->x(), p.p2->y());
  return xy;
}

}  // namespace

CoveredRegion::CoveredRegion(const Toolpath& path) {
  std::map<int, PassContacts> passes;
  for (const ToolPosition& p : path.positions)
    if (p.kind == PositionKind::Cut && p.p1) passes[p.pass].cuts.push_back(&p);
  if (passes.empty()) return;  // nothing covered

  for (const auto& [number, pass] : passes)
    if (pass.cuts.size() >= 2) {
      const Vec2 d = pass.cuts.back()->footprint - pass.cuts.front()->footprint;
      if (d.norm() > 0) {
        along_ = d.normalized();
        break;
      }
    }
  across_ = Vec2(-along_.y(), along_.x());
  for (auto& [number, pass] : passes) {
    double sum = 0;
    for (const ToolPosition* p : pass.cuts) sum += p->footprint.dot(across_);
    pass.mean_across = sum / static_cast<double>(pass.cuts.size());
  }
  auto by_across = [](const auto& a, const auto& b) { return a.second.mean_across < b.second.mean_across; };
  const PassContacts& first = std::min_element(passes.begin(), passes.end(), by_across)->second;
  const PassContacts& last = std::max_element(passes.begin(), passes.end(), by_across)->second;

  for (const auto& [number, pass] : passes) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const ToolPosition* p : pass.cuts)
      for (const Vec2& c : contacts_xy(*p)) lo = std::min(lo, c.dot(along_)), hi = std::max(hi, c.dot(along_));
    // ... and never beyond the pass's first and last cut footprint.
    const double start = pass.cuts.front()->footprint.dot(along_), end = pass.cuts.back()->footprint.dot(along_);
    spans_.push_back({pass.mean_across, std::max(lo, std::min(start, end)), std::min(hi, std::max(start, end))});
  }
  std::sort(spans_.begin(), spans_.end(), [](const Span& a, const Span& b) { return a.across < b.across; });
  auto outer_trace = [&](const PassContacts& pass, bool lowest) {
    Trace trace;
    for (const ToolPosition* p : pass.cuts) {
      double outer = lowest ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
      for (const Vec2& c : contacts_xy(*p)) outer = lowest ? std::min(outer, c.dot(across_)) : std::max(outer, c.dot(across_));
      trace.emplace_back(p->footprint.dot(along_), outer);
    }
    std::sort(trace.begin(), trace.end());
    return trace;
  };
  low_ = outer_trace(first, true);
  high_ = outer_trace(last, false);
}

double CoveredRegion::interpolate(const Trace& trace, double along) {
  if (along <= trace.front().first) return trace.front().second;
  if (along >= trace.back().first) return trace.back().second;
  const auto hi = std::lower_bound(trace.begin(), trace.end(), std::make_pair(along, -std::numeric_limits<double>::infinity()));
  const auto lo = hi - 1;
  const double w = hi->first > lo->first ? (along - lo->first) / (hi->first - lo->first) : 0.0;
  return lo->second + w * (hi->second - lo->second);
}

bool CoveredRegion::contains(double x, double y) const {
  if (low_.empty() || high_.empty()) return false;
  const Vec2 p(x, y);
  const double along = p.dot(along_), across = p.dot(across_);
  // The passes on either side across (the outermost one alone beyond it).
  const auto next = std::upper_bound(spans_.begin(), spans_.end(), across,
                                     [](double v, const Span& s) { return v < s.across; });
  const Span& after = next == spans_.end() ? spans_.back() : *next;
  const Span& before = next == spans_.begin() ? spans_.front() : *(next - 1);
  if (along < std::max(before.lo, after.lo) || along > std::min(before.hi, after.hi)) return false;
  return across >= interpolate(low_, along) && across <= interpolate(high_, along);
}

}  // namespace vcrf::simulate
