// Writes the CAD parts the command-line tests plan on, all of them the paper's convex surface written
// differently (tests/cli/parts.sh): as one Bézier STEP face, as two STEP faces, with a circular hole as
// an IGES trimmed surface, as a multi-patch JSON part and as a NURBS JSON file with inserted knots.
// Usage: vcrf_write_cad_samples DIR
#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepLib.hxx>
#include <BRep_Builder.hxx>
#include <Geom2d_Circle.hxx>
#include <Geom_BezierSurface.hxx>
#include <Precision.hxx>
#include <TColgp_Array2OfPnt.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Face.hxx>

#include <exception>
#include <fstream>
#include <iostream>

#include "part/occt_writing.h"
#include "support/nurbs_shapes.h"
#include "vcrf/bezier_patch.h"

namespace {

using vcrf::BezierPatch;
using vcrf::Vec3;

Handle(Geom_BezierSurface) occt_bezier(const BezierPatch& patch) {
  TColgp_Array2OfPnt poles(1, patch.degree_u() + 1, 1, patch.degree_v() + 1);
  for (int i = 0; i <= patch.degree_u(); ++i)
    for (int j = 0; j <= patch.degree_v(); ++j) {
      const Vec3& p = patch.control_point(i, j);
      poles(i + 1, j + 1) = gp_Pnt(p.x(), p.y(), p.z());
    }
  return new Geom_BezierSurface(poles);
}

TopoDS_Face face_of(const BezierPatch& patch) {
  return BRepBuilderAPI_MakeFace(occt_bezier(patch), Precision::Confusion());
}

/// The patch with a circular hole of `radius` about (u, v) in its parameters.
TopoDS_Face holed_face(const BezierPatch& patch, double u, double v, double radius) {
  const Handle(Geom_BezierSurface) surface = occt_bezier(patch);
  const Handle(Geom2d_Circle) circle = new Geom2d_Circle(gp_Ax2d(gp_Pnt2d(u, v), gp_Dir2d(1, 0)), radius, Standard_False);
  TopoDS_Edge edge = BRepBuilderAPI_MakeEdge(circle, surface);
  BRepLib::BuildCurves3d(edge);
  BRepBuilderAPI_MakeFace with_hole(BRepBuilderAPI_MakeFace(surface, Precision::Confusion()).Face());
  with_hole.Add(BRepBuilderAPI_MakeWire(edge));
  return with_hole.Face();
}

std::string net_json(const std::vector<std::vector<Vec3>>& net) {
  std::string out = "[";
  for (std::size_t i = 0; i < net.size(); ++i) {
    out += i ? ",\n    [" : "\n    [";
    for (std::size_t j = 0; j < net[i].size(); ++j) {
      char p[128];
      std::snprintf(p, sizeof p, "%s[%.17g, %.17g, %.17g]", j ? ", " : "", net[i][j].x(), net[i][j].y(), net[i][j].z());
      out += p;
    }
    out += "]";
  }
  return out + "]";
}

std::vector<std::vector<Vec3>> net_of(const BezierPatch& patch) {
  std::vector<std::vector<Vec3>> net(patch.degree_u() + 1);
  for (int i = 0; i <= patch.degree_u(); ++i)
    for (int j = 0; j <= patch.degree_v(); ++j) net[i].push_back(patch.control_point(i, j));
  return net;
}

std::string numbers_json(const std::vector<double>& values) {
  std::string out = "[";
  for (std::size_t k = 0; k < values.size(); ++k) {
    char v[40];
    std::snprintf(v, sizeof v, "%s%.17g", k ? ", " : "", values[k]);
    out += v;
  }
  return out + "]";
}

void write_text(const std::filesystem::path& file, const std::string& text) {
  std::ofstream out(file);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: vcrf_write_cad_samples DIR\n";
    return 2;
  }
  try {
    const std::filesystem::path dir = argv[1];
    const BezierPatch convex = vcrf::paper_surface("convex");
    vcrf::test::write_step(face_of(convex), dir / "convex.step");

    const std::vector<BezierPatch> quarters = vcrf::test::split_bezier(convex, 0.37, 0.61);
    const std::vector<BezierPatch> halves = vcrf::test::split_bezier(convex, 0.37, 1.0);
    BRep_Builder builder;
    TopoDS_Compound two;
    builder.MakeCompound(two);
    builder.Add(two, face_of(halves[0]));
    builder.Add(two, face_of(halves[2]));
    vcrf::test::write_step(two, dir / "convex_two_faces.step");
    vcrf::test::write_iges(holed_face(convex, 0.5, 0.5, 0.1), dir / "convex_holed.igs");

    std::string part = "{\"type\": \"part\", \"patches\": [";
    for (std::size_t k = 0; k < quarters.size(); ++k)
      part += std::string(k ? "," : "") + "\n  {\"type\": \"bezier\", \"control_points\": " + net_json(net_of(quarters[k])) + "}";
    write_text(dir / "convex_split.json", part + "]}\n");

    vcrf::NurbsData d = vcrf::test::insert_knot_v(vcrf::test::insert_knot_u(vcrf::test::bezier_as_bspline(convex), 0.3), 0.55);
    write_text(dir / "convex_bspline.json",
               "{\"type\": \"nurbs\", \"degree\": [" + std::to_string(d.degree_u) + ", " + std::to_string(d.degree_v) +
                   "],\n \"knots_u\": " + numbers_json(d.knots_u) + ",\n \"knots_v\": " + numbers_json(d.knots_v) +
                   ",\n \"control_points\": " + net_json(d.control_points) + "}\n");
  } catch (const std::exception& e) {
    std::cerr << "vcrf_write_cad_samples: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
