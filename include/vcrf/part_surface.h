// What the planner needs from a part surface, written down once. A part of parametric faces is one
// model of this contract (each face its own parameters), a mesh another (one face, parametrised by XY).
#pragma once

#include <functional>
#include <limits>
#include <optional>

#include "vcrf/cutter.h"
#include "vcrf/function_ref.h"
#include "vcrf/geometry.h"
#include "vcrf/sample_set.h"

namespace vcrf {

/// A point on the exact surface and where it came from.
struct SurfacePoint {
  Vec3 p{0, 0, 0};
  Vec2 param{0, 0};          ///< in face `face`'s parameters
  bool on_boundary = false;  ///< on the part's edge (where the surface ends, not where faces meet)
  int face = 0;              ///< which face of the part (0 for a surface of one face)
};

/// The 2-D parameter domain of a surface and the size of one cell of its sample grid.
struct ParamDomain {
  Vec2 lo{0, 0}, hi{1, 1};
  Vec2 cell{0.01, 0.01};  ///< parameter step between neighbouring samples, per coordinate
  double cell_mm = 1;     ///< the largest distance on the surface that one cell step moves
};

/// Second-order shape of a smooth surface at a point: the derivatives of its parametrisation.
struct LocalShape {
  Vec3 normal, su, sv, suu, suv, svv;

  /// Second fundamental form II(w1, w2) for tangent vectors w1, w2 (3-D), measured along `up`
  /// (II > 0: the surface bends towards `up`).
  [[nodiscard]] double second_form(const Vec3& w1, const Vec3& w2, const Vec3& up) const;
};

/// Cost of a surface point for a local search; +infinity marks points that are not admissible.
/// Non-owning (vcrf/function_ref.h): bind it to a named callable.
using PointCost = FunctionRef<double(const Vec3&)>;

/// What a cost is, where it is the tool's touch along its axis, negated (cost(s) = -touch(s) plus a
/// constant: the drop, the final check of a pose, the axial touch): a surface may then take the lowest
/// cost over one of its planar elements in closed form (the tool's support point, docs/meshes.md,
/// "Closed-form facets"). The caller promises the cost is that touch.
struct AxialTouchShape {
  Vec3 centre;  ///< the axis's point in the insert-centre plane (cost = -touch; or any point on the axis
                ///< where the cost is -touch plus a constant)
  Vec3 axis;    ///< unit, from the tip into the tool
  double ro = 0, ri = 0;
  CutterKind kind = CutterKind::Torus;
};

/// What a cost is, where it is the circular ray's turn (the planner's tilt search, one sense): the
/// smallest turn of the tool about its pivot axis that brings a point onto the tool, +infinity beyond
/// `max_turn` and within `excluded_radius` of `excluded_centre` (the first contact's own ball). A surface
/// may then take the lowest cost inside a planar element in closed form (the first turn at which the
/// tool meets its plane, docs/meshes.md, "Closed-form facets"). The caller promises the cost is that turn.
struct TurnTouchShape {
  Vec3 origin;     ///< the pivot, the pseudo-insert centre O1
  Vec3 e, t, a;    ///< the pivot frame: e from the axis towards O1, t the axis before the turn, a = e x t
  double ro = 0, ri = 0;
  int sense = 1;   ///< +1: the tool turns by +b (t' = t cos b - e sin b), -1: by -b
  double max_turn = 0;
  Vec3 excluded_centre;
  double excluded_radius = 0;
};

/// Which closed form, if any, a polishing cost admits (at most one of the two is set).
struct CostShape {
  const AxialTouchShape* axial = nullptr;
  const TurnTouchShape* turn = nullptr;
  CostShape() = default;
  CostShape(const AxialTouchShape* shape) : axial(shape) {}  // NOLINT: implicit, as the pointer was
  CostShape(const TurnTouchShape* shape) : turn(shape) {}    // NOLINT
};

/// The contract: samples to fire rays from, and the exact surface behind them: one or more faces, each
/// parametrised over a 2-D domain, so that the planner can refine around any sample in its face.
class PartSurface {
 public:
  virtual ~PartSurface() = default;

  [[nodiscard]] virtual const SampleSet& samples() const = 0;
  [[nodiscard]] virtual Box3 bounds() const = 0;
  /// Number of faces; samples().face_of(k) and SurfacePoint::face index them.
  [[nodiscard]] virtual int face_count() const { return 1; }
  /// The parameter domain of one face.
  [[nodiscard]] virtual ParamDomain domain(int face) const = 0;

  /// Height of the part's upper envelope above (x, y); none where no part lies under the point (off
  /// its outline, or in a hole). Thread-safe. The motion layer reads the part's outline from it.
  [[nodiscard]] virtual std::optional<double> height_at(const Vec2& xy) const = 0;

  /// Point at a parameter inside a face's domain (samples().params[k] on face samples().face_of(k) gives
  /// samples().points[k]).
  [[nodiscard]] virtual Vec3 point(int face, const Vec2& param) const = 0;

  /// Whether a parameter inside the face's domain belongs to the part (a trimmed face's trim); a
  /// search treats the others as not admissible.
  [[nodiscard]] virtual bool admits(int face, const Vec2& param) const {
    (void)face, (void)param;
    return true;
  }

  /// Whether a parameter lies on the part's edge: the edge of its face's domain or trim that no other
  /// face continues.
  [[nodiscard]] virtual bool on_edge(int face, const Vec2& param) const;

  /// The same point on another face, where `at` lies on its face's edge and another face continues
  /// the part there; none otherwise (and always for a surface of one face). A search that ends on a
  /// shared edge carries on from there in the neighbouring face.
  [[nodiscard]] virtual std::optional<SurfacePoint> across_edge(const SurfacePoint& at) const {
    (void)at;
    return std::nullopt;
  }

  /// Shape at a parameter, where the surface is smooth there (on an edge two faces share, only where
  /// both give the same shape).
  [[nodiscard]] virtual std::optional<LocalShape> local_shape(int face, const Vec2& param) const = 0;

  /// The surface point of a face parameter, with its edge flag.
  [[nodiscard]] SurfacePoint at(int face, const Vec2& param) const {
    return SurfacePoint{point(face, param), param, on_edge(face, param), face};
  }

  /// Where a cost is not smooth (on a mesh its minima sit on facets, edges or vertices, and a search in
  /// the parameters stalls on creases), improves a local search's result `at` on the surface's own
  /// elements until steps move less than `stop_mm`. Smooth surfaces return `at` as it is.
  /// `shape`: where the cost is an axial touch or a circular ray's turn, its tool (closed forms on
  /// planar elements); or none.
  [[nodiscard]] virtual SurfacePoint polish(const SurfacePoint& at, const PointCost& cost, double stop_mm,
                                            CostShape shape = {}) const {
    (void)cost, (void)stop_mm, (void)shape;
    return at;
  }

  /// The lowest cost on the surface within radius_mm of `at`, looked for everywhere in that disk, not by
  /// descent: on a mesh every vertex, edge and facet there; on a smooth surface polish() of `at`.
  /// Costs at or above `resolve_below` need not be told apart: where the lowest is below it, it is found
  /// as without; elsewhere the point returned may be any no better than the truth and no worse than `at`.
  [[nodiscard]] virtual SurfacePoint lowest_near(const SurfacePoint& at, const PointCost& cost, double radius_mm,
                                                 double stop_mm, CostShape shape = {},
                                                 double resolve_below = std::numeric_limits<double>::infinity()) const {
    (void)radius_mm, (void)resolve_below;
    return polish(at, cost, stop_mm, shape);
  }

  /// Where this surface stands in for another (a smooth surface fitted to a mesh), the one each planned
  /// position must finally touch and clear exactly; none otherwise.
  [[nodiscard]] virtual const PartSurface* clearance_surface() const { return nullptr; }
};

}  // namespace vcrf
