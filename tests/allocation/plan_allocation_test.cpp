// Planning positions one after another does not allocate (planner.cpp's Workspace): the heap
// allocations of planning a footprint of N positions and of 2N differ by far less than one a position
// (the output's own vectors grow by doubling). Its own binary: it replaces the global operator new to
// count, which no other test should see.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "vcrf/footprint.h"
#include "vcrf/patch_surface.h"
#include "vcrf/planner.h"

namespace {
std::atomic<long> allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace vcrf {
namespace {

long allocations_planning(const Planner& planner, const std::vector<FootprintPoint>& footprint) {
  const long before = allocations.load();
  const Toolpath path = planner.plan(footprint, PlanExecution{1, {}});
  const long spent = allocations.load() - before;
  EXPECT_EQ(path.positions.size(), footprint.size());
  return spent;
}

TEST(PlanAllocation, APositionPlannedOnAPatchAllocatesNothing) {
  for (const char* name : {"convex", "saddle"}) {
    const PatchSurface surface(paper_surface(name), 1.0);
    for (const CutterKind kind : {CutterKind::Torus, CutterKind::Bullnose}) {
      const Planner planner(surface, Cutter{kind, 6.7, 6.0});
      FootprintSpec spec = paper_footprint();
      spec.side_step = 36;  // 5 passes
      const std::vector<FootprintPoint> small = make_footprint(spec);
      spec.side_step = 18;  // 9 passes: the same positions and as many again
      const std::vector<FootprintPoint> large = make_footprint(spec);
      const long a = allocations_planning(planner, small), b = allocations_planning(planner, large);
      const double per_position = double(b - a) / double(large.size() - small.size());
      EXPECT_LT(per_position, 0.1) << name << ": " << a << " allocations for " << small.size() << " positions, " << b
                                   << " for " << large.size();
    }
  }
}

}  // namespace
}  // namespace vcrf
