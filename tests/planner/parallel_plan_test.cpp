// Planning on several threads gives exactly the toolpath of one thread (byte for byte once written),
// on a patch and on a mesh; an exception on a worker reaches the caller.
#include <gtest/gtest.h>

#include <new>
#include <thread>

#include "planner/parallel_chunks.h"
#include "vcrf/error.h"
#include "vcrf/mesh_surface.h"
#include "vcrf/patch_surface.h"
#include "vcrf/planner.h"
#include "vcrf/tessellate.h"
#include "vcrf/toolpath_io.h"

namespace vcrf {
namespace {

std::string plan_csv(const PartSurface& surface, int threads, std::size_t* progress_calls = nullptr) {
  FootprintSpec fp = paper_footprint();
  fp.across_start = 30, fp.across_end = 80, fp.side_step = 25;
  const Planner planner(surface, Cutter{CutterKind::Torus, 6.7, 6.0});
  PlanExecution run{threads, {}};
  std::size_t last_done = 0;
  if (progress_calls) {
    run.progress = [&](std::size_t done, std::size_t total) {
      EXPECT_LE(last_done, done);
      EXPECT_LE(done, total);
      last_done = done;
      ++*progress_calls;
    };
  }
  std::string csv = toolpath_to_csv(planner.plan(make_footprint(fp), run));
  if (progress_calls) {
    EXPECT_EQ(last_done, make_footprint(fp).size());
  }
  return csv;
}

TEST(ParallelPlan, PatchToolpathIsIdenticalForOneTwoAndFiveThreads) {
  const PatchSurface surface(paper_surface("saddle"), 1.0);
  std::size_t calls = 0;
  const std::string one = plan_csv(surface, 1, &calls);
  EXPECT_GT(calls, 1u);
  EXPECT_EQ(one, plan_csv(surface, 2));
  EXPECT_EQ(one, plan_csv(surface, 5));
}

TEST(ParallelPlan, MeshToolpathIsIdenticalForOneAndTwoThreads) {
  const MeshSurface surface(tessellate(paper_surface("convex"), 40, 40), 1.0);
  EXPECT_EQ(plan_csv(surface, 1), plan_csv(surface, 2));
}

TEST(ParallelChunks, CoversEveryJobOnceAndRethrowsAWorkersException) {
  std::vector<int> hits(1000, 0);
  for_each_chunk(hits.size(), 3, {}, [] { return std::make_unique<int>(0); },
                 [&](int&, std::size_t b, std::size_t e) {
                   for (std::size_t k = b; k < e; ++k) ++hits[k];
                 });
  for (int h : hits) EXPECT_EQ(h, 1);
  EXPECT_THROW(for_each_chunk(100, 2, {}, [] { return std::make_unique<int>(0); },
                              [](int&, std::size_t b, std::size_t) {
                                if (b >= 50) throw std::runtime_error("job failed");
                              }),
               std::runtime_error);
}

TEST(ParallelChunks, AWorkerThatCannotBuildItsScratchDoesNotEndTheProcess) {
  // Every worker but the calling one fails to build its scratch (as a std::bad_alloc would): the error
  // reaches the caller with the worker named, and the jobs the caller ran are done.
  const std::thread::id caller = std::this_thread::get_id();
  std::vector<int> hits(200, 0);
  try {
    for_each_chunk(hits.size(), 3, {},
                   [&] {
                     if (std::this_thread::get_id() != caller) throw std::bad_alloc();
                     return std::make_unique<int>(0);
                   },
                   [&](int&, std::size_t b, std::size_t e) {
                     for (std::size_t k = b; k < e; ++k) ++hits[k];
                   });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("could not build its scratch space"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("worker thread"), std::string::npos) << e.what();
  }
  // An InputError keeps its type (the CLI turns it into "vcrf: ..." and exit 2).
  EXPECT_THROW(for_each_chunk(10, 1, {}, []() -> std::unique_ptr<int> { throw InputError("too many samples"); },
                              [](int&, std::size_t, std::size_t) {}),
               InputError);
}

}  // namespace
}  // namespace vcrf
