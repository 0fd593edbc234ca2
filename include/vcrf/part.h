// A part: what every command plans on, checks, simulates, tessellates and draws. One or more
// parametric faces (Bézier, B-spline/NURBS, trimmed STEP/IGES faces), or one triangle mesh. Consumers
// take a Part and never ask what kind of file it came from.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "vcrf/face.h"
#include "vcrf/geometry.h"
#include "vcrf/triangle_mesh.h"

namespace vcrf {

/// A closed polygon in a face's parameters (the last vertex joins the first).
using ParamLoop = std::vector<Vec2>;

/// A face as it belongs to a part: its surface and the loops that trim it.
struct PartFace {
  std::shared_ptr<const Face> surface;
  /// Trimming loops in the surface's parameters, outer boundaries and holes in any orientation: a
  /// parameter belongs to the face iff it lies inside an odd number of loops. Empty: the whole
  /// parameter rectangle belongs to it.
  std::vector<ParamLoop> trim;
  std::string label;  ///< how reports name it: "patch 2", "face 7 (bspline)"

  /// Inside the parameter rectangle and the trim.
  [[nodiscard]] bool contains(const Vec2& uv) const;
  /// Distance in parameters from `uv` to the nearest trimming edge; +infinity for an untrimmed face.
  [[nodiscard]] double trim_distance(const Vec2& uv) const;
};

class Part {
 public:
  /// @throw InputError for no faces, a face without a surface, or a trim loop of fewer than 3
  /// vertices or with a non-finite vertex.
  [[nodiscard]] static Part of_faces(std::string name, std::vector<PartFace> faces);
  /// @throw InputError for a mesh without triangles.
  [[nodiscard]] static Part of_mesh(std::string name, TriangleMesh mesh);

  [[nodiscard]] const std::string& name() const { return name_; }
  /// One of the paper's built-in surfaces.
  [[nodiscard]] bool built_in() const { return built_in_; }
  void set_built_in(bool b) { built_in_ = b; }

  /// The parametric faces (empty for a mesh part).
  [[nodiscard]] const std::vector<PartFace>& faces() const { return faces_; }
  /// The mesh of a mesh part; null for a part of faces.
  [[nodiscard]] const TriangleMesh* mesh() const { return mesh_ ? &*mesh_ : nullptr; }

  /// A box around the part: the mesh's vertices, or a dense sampling (65 x 65) of each face inside its
  /// trim. The default footprint covers its XY extent.
  [[nodiscard]] const Box3& bounds() const { return bounds_; }

  /// What was read, for the user (faces and kinds, units, trims, warnings): printed by the CLI.
  [[nodiscard]] const std::vector<std::string>& notes() const { return notes_; }
  void add_note(std::string note) { notes_.push_back(std::move(note)); }

 private:
  std::string name_;
  bool built_in_ = false;
  std::vector<PartFace> faces_;
  std::optional<TriangleMesh> mesh_;
  Box3 bounds_;
  std::vector<std::string> notes_;
};

/// p' = scale Rz(rotate_z) p + translation: a placement that keeps a part machinable from above.
struct Similarity {
  double scale = 1;
  double rotate_z_rad = 0;
  Vec3 translation = Vec3::Zero();
  /// The linear part applied to a vector (a derivative).
  [[nodiscard]] Vec3 linear(const Vec3& v) const;
  [[nodiscard]] Vec3 apply(const Vec3& p) const { return linear(p) + translation; }
};

/// `part` moved by `placement`: a mesh's vertices, each face's surface (its parameters, hence its trim,
/// unchanged). @throw InputError for a scale that is not positive and finite or a non-finite angle or
/// translation.
[[nodiscard]] Part moved(const Part& part, const Similarity& placement);

}  // namespace vcrf
