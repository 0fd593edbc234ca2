#include "bench_workloads.h"

#include "vcrf/bezier_patch.h"
#include "vcrf/mesh_surface.h"
#include "vcrf/patch_surface.h"
#include "vcrf/tessellate.h"

namespace vcrf::cli {
namespace {

std::function<std::unique_ptr<PartSurface>(double)> patch(const std::string& name) {
  return [name](double spacing) { return std::make_unique<PatchSurface>(paper_surface(name), spacing); };
}

/// A mesh of the paper surface `name` with 2 * cells^2 triangles.
std::function<std::unique_ptr<PartSurface>(double)> mesh(const std::string& name, int cells) {
  return [name, cells](double spacing) {
    return std::make_unique<MeshSurface>(tessellate(paper_surface(name), cells, cells), spacing);
  };
}

/// The paper's footprint with its passes `side` mm apart and positions `forward` mm apart.
std::vector<FootprintPoint> paper_steps(double side, double forward) {
  FootprintSpec fp = paper_footprint();
  fp.side_step = side;
  fp.forward_step = forward;
  return make_footprint(fp);
}

}  // namespace

std::vector<Workload> bench_workloads(bool quick) {
  std::vector<Workload> out;
  const Cutter torus{CutterKind::Torus, 6.7, 6.0}, bullnose{CutterKind::Bullnose, 6.7, 6.0};
  for (const char* s : {"convex", "concave", "saddle"}) {
    for (const Cutter& c : {torus, bullnose}) {
      out.push_back({std::string("paper-") + s + "-" + std::string(to_string(c.kind)),
                     std::string("the paper's ") + s + " surface, 760 positions", patch(s), c,
                     make_footprint(paper_footprint()), true, 1});
    }
  }
  if (!quick) {
    // 2 * 150^2 = 45,000 triangles, timed on one thread beside its cold starts and drop-only.
    out.push_back({"mesh-45k", "convex surface as a mesh of 45,000 triangles, 760 positions", mesh("convex", 150),
                   torus, make_footprint(paper_footprint()), false, 1});
  }
  const int cells = quick ? 100 : 708;  // 2 * 708^2 = 1,002,528 triangles
  out.push_back({quick ? "mesh-20k" : "mesh-1m",
                 "convex surface as a mesh of " + std::to_string(2 * cells * cells) + " triangles, 760 positions",
                 mesh("convex", cells), torus, make_footprint(paper_footprint()), false, 0});
  // 101 passes x 991 positions = 100,091 cut positions (quick: 2,000-odd).
  out.push_back({quick ? "dense-2k" : "dense-100k", "convex surface, passes 1.5 mm apart, positions every 0.15 mm",
                 patch("convex"), torus, quick ? paper_steps(10, 1) : paper_steps(1.5, 0.15152), false, 0});
  return out;
}

std::vector<Workload> scaling_workloads(bool quick) {
  std::vector<Workload> out;
  const Cutter torus{CutterKind::Torus, 6.7, 6.0};
  // 2 * 2236^2 = 9,999,392 triangles: the largest, timed on all threads (one-thread runs of the cold
  // start and the reference would take most of the series' time).
  for (int cells : quick ? std::vector<int>{22, 71} : std::vector<int>{22, 71, 224, 708, 2236}) {
    out.push_back({"scale-mesh-" + std::to_string(2 * cells * cells), "convex mesh, 760 positions",
                   mesh("convex", cells), torus, make_footprint(paper_footprint()), false, cells > 1000 ? 0 : 1});
  }
  for (double forward : quick ? std::vector<double>{2, 1} : std::vector<double>{2, 0.5, 0.125}) {
    const auto fp = paper_steps(18, forward);
    out.push_back({"scale-footprint-" + std::to_string(fp.size()), "convex patch", patch("convex"), torus, fp, false, 1});
  }
  if (!quick) {  // 668 passes 0.225 mm apart x 1,501 positions 0.1 mm apart: about a million, all threads
    const auto fp = paper_steps(0.225, 0.1);
    out.push_back({"scale-footprint-" + std::to_string(fp.size()), "convex patch", patch("convex"), torus, fp, false, 0});
  }
  return out;
}

}  // namespace vcrf::cli
