// import_cad against OpenCASCADE itself: the tests write small STEP and IGES files through OCCT, read
// them with import_cad, and compare the NURBS patches and trims with OCCT's own surfaces, face
// classifier and edge curves.
#include "vcrf/cad_import.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <regex>
#include <sstream>

#include <BRepAdaptor_Curve.hxx>
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakeVertex.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepBuilderAPI_Sewing.hxx>
#include <BRepClass_FaceClassifier.hxx>
#include <BRepLib.hxx>
#include <BRepTools.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCone.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakeRevol.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <BRepPrimAPI_MakeTorus.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <GeomAPI_ProjectPointOnSurf.hxx>
#include <Geom2d_Circle.hxx>
#include <GeomConvert.hxx>
#include <Geom_BSplineCurve.hxx>
#include <Geom_BSplineSurface.hxx>
#include <Geom_BezierSurface.hxx>
#include <Geom_CylindricalSurface.hxx>
#include <Geom_Plane.hxx>
#include <Geom_RectangularTrimmedSurface.hxx>
#include <Geom_SurfaceOfLinearExtrusion.hxx>
#include <Geom_TrimmedCurve.hxx>
#include <GC_MakeArcOfCircle.hxx>
#include <IGESControl_Controller.hxx>
#include <IGESControl_Writer.hxx>
#include <Interface_Static.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Precision.hxx>
#include <STEPControl_Controller.hxx>
#include <STEPControl_Reader.hxx>
#include <STEPControl_Writer.hxx>
#include <IGESControl_Reader.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColStd_Array2OfReal.hxx>
#include <TColgp_Array1OfPnt.hxx>
#include <TColgp_Array2OfPnt.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopLoc_Location.hxx>
#include <TopoDS_Compound.hxx>
#include <gp_Trsf.hxx>

#include "part/occt_writing.h"
#include "vcrf/error.h"
#include "vcrf/nurbs_patch.h"

namespace vcrf {
namespace {

namespace fs = std::filesystem;

Vec3 vec(const gp_Pnt& p) { return Vec3(p.X(), p.Y(), p.Z()); }
Vec3 vec(const gp_Vec& p) { return Vec3(p.X(), p.Y(), p.Z()); }
gp_Pnt pnt(const Vec3& p) { return gp_Pnt(p.x(), p.y(), p.z()); }

void write_step(const TopoDS_Shape& shape, const fs::path& file, const char* unit = "MM") {
  ASSERT_NO_THROW(test::write_step(shape, file, unit));
}

void write_iges(const TopoDS_Shape& shape, const fs::path& file, const char* unit = "MM") {
  ASSERT_NO_THROW(test::write_iges(shape, file, unit));
}

std::vector<TopoDS_Face> occt_faces(const fs::path& file) {
  const test::QuietOcct quiet;
  TopoDS_Shape shape;
  const std::string ext = file.extension().string();
  if (ext == ".step") {
    STEPControl_Reader r;
    EXPECT_EQ(r.ReadFile(file.string().c_str()), IFSelect_RetDone);
    r.TransferRoots();
    shape = r.OneShape();
  } else {
    IGESControl_Reader r;
    EXPECT_EQ(r.ReadFile(file.string().c_str()), IFSelect_RetDone);
    r.TransferRoots();
    shape = r.OneShape();
  }
  TopTools_IndexedMapOfShape map;
  TopExp::MapShapes(shape, TopAbs_FACE, map);
  std::vector<TopoDS_Face> faces;
  for (int k = 1; k <= map.Extent(); ++k) faces.push_back(TopoDS::Face(map(k)));
  return faces;
}

/// Points along every non-degenerate edge of the face, for distances to its boundary.
std::vector<Vec3> boundary_samples(const TopoDS_Face& face, int per_edge = 2000) {
  std::vector<Vec3> pts;
  for (TopExp_Explorer e(face, TopAbs_EDGE); e.More(); e.Next()) {
    const TopoDS_Edge& edge = TopoDS::Edge(e.Current());
    if (BRep_Tool::Degenerated(edge)) continue;
    const BRepAdaptor_Curve c(edge);
    for (int i = 0; i <= per_edge; ++i)
      pts.push_back(vec(c.Value(c.FirstParameter() + (c.LastParameter() - c.FirstParameter()) * i / per_edge)));
  }
  return pts;
}

double distance_to(const std::vector<Vec3>& pts, const Vec3& p) {
  double best = HUGE_VAL;
  for (const Vec3& q : pts) best = std::min(best, (q - p).norm());
  return best;
}

/// Over an n x n grid of the imported face's parameters: its points lie on OCCT's surface, and
/// contains() agrees with OCCT's classifier (at the point's projection on OCCT's face) wherever the
/// point is farther than `margin_mm` from the face's boundary. Returns how many points were classified.
int expect_agrees_with_occt(const PartFace& face, const TopoDS_Face& occt, double margin_mm, int n = 24) {
  const Handle(Geom_Surface) surface = BRep_Tool::Surface(occt);
  double u0, u1, v0, v1;
  BRepTools::UVBounds(occt, u0, u1, v0, v1);
  GeomAPI_ProjectPointOnSurf projector;
  projector.Init(surface, u0, u1, v0, v1);
  const std::vector<Vec3> boundary = boundary_samples(occt);
  const Vec2 lo = face.surface->param_lo(), hi = face.surface->param_hi();
  int classified = 0;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      const Vec2 uv = lo + (hi - lo).cwiseProduct(Vec2(i, j) / n);
      const Vec3 p = face.surface->point(uv);
      projector.Perform(pnt(p));
      EXPECT_TRUE(projector.NbPoints() > 0 && projector.LowerDistance() < 1e-7) << face.label << " at " << uv.transpose();
      if (projector.NbPoints() == 0 || distance_to(boundary, p) <= margin_mm) continue;
      double u, v;
      projector.LowerDistanceParameters(u, v);
      const TopAbs_State state = BRepClass_FaceClassifier(occt, gp_Pnt2d(u, v), 1e-7).State();
      if (state == TopAbs_ON) continue;
      EXPECT_EQ(face.contains(uv), state == TopAbs_IN) << face.label << " at " << uv.transpose();
      ++classified;
    }
  return classified;
}

/// A cubic x quadratic Bézier bump over about 60 x 40 mm.
Handle(Geom_BezierSurface) bezier_surface() {
  TColgp_Array2OfPnt poles(1, 4, 1, 3);
  const double z[4][3] = {{0, 4, 1}, {3, 12, 2}, {-2, 9, 5}, {1, 0, 3}};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 3; ++j) poles(i + 1, j + 1) = gp_Pnt(20.0 * i + 2.0 * j, 20.0 * j - 1.5 * i, z[i][j]);
  return new Geom_BezierSurface(poles);
}

/// A rational B-spline (cubic in u over [0, 2] with an interior knot, quadratic in v over [0, 1]).
Handle(Geom_BSplineSurface) nurbs_surface() {
  TColgp_Array2OfPnt poles(1, 5, 1, 4);
  TColStd_Array2OfReal weights(1, 5, 1, 4);
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 4; ++j) {
      poles(i + 1, j + 1) = gp_Pnt(15.0 * i, 12.0 * j + 0.5 * i * j, 6.0 * std::sin(0.9 * i + 0.5 * j));
      weights(i + 1, j + 1) = 1.0 + 0.3 * ((i + 2 * j) % 3) - 0.15 * (i == 2);
    }
  TColStd_Array1OfReal ku(1, 3), kv(1, 3);
  TColStd_Array1OfInteger mu(1, 3), mv(1, 3);
  ku(1) = 0, ku(2) = 0.7, ku(3) = 2;
  mu(1) = 4, mu(2) = 1, mu(3) = 4;
  kv(1) = 0, kv(2) = 0.4, kv(3) = 1;
  mv(1) = 3, mv(2) = 1, mv(3) = 3;
  return new Geom_BSplineSurface(poles, weights, ku, kv, mu, mv, 3, 2);
}

constexpr double kHoleU = 1.0, kHoleV = 0.5, kHoleRadius = 0.3;

/// The NURBS surface with a circular hole in its parameters (a clockwise circle: a hole).
TopoDS_Face holed_nurbs_face() {
  const Handle(Geom_BSplineSurface) surface = nurbs_surface();
  const TopoDS_Face natural = BRepBuilderAPI_MakeFace(surface, Precision::Confusion());
  const Handle(Geom2d_Circle) circle =
      new Geom2d_Circle(gp_Ax2d(gp_Pnt2d(kHoleU, kHoleV), gp_Dir2d(1, 0)), kHoleRadius, Standard_False);
  TopoDS_Edge edge = BRepBuilderAPI_MakeEdge(circle, surface);
  BRepLib::BuildCurves3d(edge);
  BRepBuilderAPI_MakeFace with_hole(natural);
  with_hole.Add(BRepBuilderAPI_MakeWire(edge));
  return with_hole.Face();
}

class CadImportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("vcrf_cad_" + std::to_string(::getpid()) + "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  [[nodiscard]] fs::path file(const std::string& name) const { return dir_ / name; }

  fs::path dir_;
};

bool has_note(const Part& part, const std::string& text) {
  for (const std::string& n : part.notes())
    if (n.find(text) != std::string::npos) return true;
  return false;
}

std::string all_notes(const Part& part) {
  std::string s;
  for (const std::string& n : part.notes()) s += n + "\n";
  return s;
}

TEST_F(CadImportTest, BezierFaceIsOcctsSurfaceWithItsDerivatives) {
  const Handle(Geom_BezierSurface) bezier = bezier_surface();
  write_step(BRepBuilderAPI_MakeFace(bezier, Precision::Confusion()), file("bezier.step"));
  const Part part = import_cad(file("bezier.step"));
  ASSERT_EQ(part.faces().size(), 1u);
  const PartFace& face = part.faces().front();
  EXPECT_TRUE(face.trim.empty()) << all_notes(part);
  EXPECT_EQ(face.label.rfind("face 0 (", 0), 0u) << face.label;
  EXPECT_TRUE(face.contains(Vec2(0.5, 0.5)));
  EXPECT_TRUE(face.surface->param_lo().isApprox(Vec2(0, 0)) || face.surface->param_lo().norm() < 1e-12);
  EXPECT_NEAR(face.surface->param_hi().x(), 1, 1e-12);
  EXPECT_NEAR(face.surface->param_hi().y(), 1, 1e-12);
  for (int i = 0; i <= 20; ++i)
    for (int j = 0; j <= 20; ++j) {
      const double u = i / 20.0, v = j / 20.0;
      gp_Pnt p;
      gp_Vec su, sv, suu, svv, suv;
      bezier->D2(u, v, p, su, sv, suu, svv, suv);
      const SurfaceJet jet = face.surface->jet(Vec2(u, v));
      EXPECT_LT((jet.p - vec(p)).norm(), 1e-9);
      EXPECT_LT((jet.su - vec(su)).norm(), 1e-9);
      EXPECT_LT((jet.sv - vec(sv)).norm(), 1e-9);
      EXPECT_LT((jet.suu - vec(suu)).norm(), 1e-8);
      EXPECT_LT((jet.suv - vec(suv)).norm(), 1e-8);
      EXPECT_LT((jet.svv - vec(svv)).norm(), 1e-8);
    }
  EXPECT_TRUE(has_note(part, "STEP file, unit: millimetre")) << all_notes(part);
  EXPECT_TRUE(has_note(part, "1 face in the file, 1 read, 0 skipped")) << all_notes(part);
}

TEST_F(CadImportTest, PlacedFaceComesBackWhereItWasPlaced) {
  const Handle(Geom_BezierSurface) bezier = bezier_surface();
  gp_Trsf placement;
  placement.SetRotation(gp_Ax1(gp_Pnt(5, 5, 0), gp_Dir(0.3, -0.2, 1)), 0.7);
  placement.SetTranslationPart(gp_Vec(100, -40, 12));
  const TopoDS_Shape placed = BRepBuilderAPI_MakeFace(bezier, Precision::Confusion()).Shape().Located(TopLoc_Location(placement));
  write_step(placed, file("placed.step"));
  const Part part = import_cad(file("placed.step"));
  ASSERT_EQ(part.faces().size(), 1u);
  for (int i = 0; i <= 10; ++i)
    for (int j = 0; j <= 10; ++j) {
      const double u = i / 10.0, v = j / 10.0;
      const Vec3 expected = vec(bezier->Value(u, v).Transformed(placement));
      EXPECT_LT((part.faces()[0].surface->point(Vec2(u, v)) - expected).norm(), 1e-9);
    }
}

/// The trimmed NURBS face read back from `path`: the patch is the surface, the hole is where OCCT
/// says, and the hole's polygon is within the tolerance of the circle on the surface.
void expect_holed_face(const fs::path& path, double tolerance) {
  CadImportOptions options;
  options.trim_tolerance_mm = tolerance;
  const Part part = import_cad(path, options);
  ASSERT_EQ(part.faces().size(), 1u);
  const PartFace& face = part.faces().front();
  EXPECT_EQ(face.label, "face 0 (nurbs)");
  ASSERT_EQ(face.trim.size(), 2u) << all_notes(part);  // the border and the hole
  const Handle(Geom_BSplineSurface) surface = nurbs_surface();
  for (int i = 0; i <= 16; ++i)
    for (int j = 0; j <= 16; ++j) {
      const Vec2 uv(2.0 * i / 16, 1.0 * j / 16);
      EXPECT_LT((face.surface->point(uv) - vec(surface->Value(uv.x(), uv.y()))).norm(), 1e-9);
    }

  // contains() against OCCT's classifier on the face as written, away from the circle by 0.01.
  const TopoDS_Face original = holed_nurbs_face();
  int inside = 0, outside = 0;
  for (int i = 1; i < 60; ++i)
    for (int j = 1; j < 30; ++j) {
      const Vec2 uv(2.0 * i / 60, 1.0 * j / 30);
      if (std::abs((uv - Vec2(kHoleU, kHoleV)).norm() - kHoleRadius) < 0.01) continue;
      const BRepClass_FaceClassifier classifier(original, gp_Pnt2d(uv.x(), uv.y()), 1e-9);
      const bool occt_in = classifier.State() == TopAbs_IN;
      EXPECT_EQ(face.contains(uv), occt_in) << uv.transpose();
      (occt_in ? inside : outside)++;
    }
  EXPECT_GT(inside, 100);
  EXPECT_GT(outside, 50);

  // The hole's polygon: its edges, on the surface, stay within the tolerance of the circle's image.
  const ParamLoop* hole = nullptr;
  for (const ParamLoop& loop : face.trim)
    if ((loop.front() - Vec2(kHoleU, kHoleV)).norm() < 2 * kHoleRadius) hole = &loop;
  ASSERT_NE(hole, nullptr);
  double worst = 0;
  for (std::size_t k = 0; k < hole->size(); ++k) {
    const Vec2& a = (*hole)[k];
    const Vec2& b = (*hole)[(k + 1) % hole->size()];
    // Vertices on the circle, up to the file's own approximation of the pcurve.
    EXPECT_NEAR((a - Vec2(kHoleU, kHoleV)).norm(), kHoleRadius, 1e-6);
    for (const double f : {0.25, 0.5, 0.75}) {
      const Vec2 m = a + f * (b - a), d = m - Vec2(kHoleU, kHoleV);
      const Vec2 on_circle = Vec2(kHoleU, kHoleV) + kHoleRadius * d.normalized();
      worst = std::max(worst, (face.surface->point(m) - vec(surface->Value(on_circle.x(), on_circle.y()))).norm());
    }
  }
  EXPECT_LT(worst, tolerance) << hole->size() << " vertices";
  EXPECT_GT(worst, tolerance / 50) << "the hole is sampled far finer than asked: " << hole->size() << " vertices";
}

TEST_F(CadImportTest, TrimmedNurbsFaceKeepsItsHoleInStep) {
  const TopoDS_Face face = holed_nurbs_face();
  ASSERT_EQ(BRepClass_FaceClassifier(face, gp_Pnt2d(kHoleU, kHoleV), 1e-9).State(), TopAbs_OUT);  // the fixture has a hole
  write_step(face, file("holed.step"));
  expect_holed_face(file("holed.step"), 1e-3);
  expect_holed_face(file("holed.step"), 1e-2);
}

TEST_F(CadImportTest, TrimmedNurbsFaceKeepsItsHoleInIges) {
  write_iges(holed_nurbs_face(), file("holed.igs"));
  expect_holed_face(file("holed.igs"), 1e-3);
  const Part part = import_cad(file("holed.igs"));
  EXPECT_TRUE(has_note(part, "IGES file, unit: millimetre")) << all_notes(part);
}

TEST_F(CadImportTest, TwoFacePartSharesItsEdgeAndFacesAreChosenByIndex) {
  // The NURBS surface cut at u = 1 into two faces, sewn along the cut.
  const Handle(Geom_BSplineSurface) left = Handle(Geom_BSplineSurface)::DownCast(nurbs_surface()->Copy());
  const Handle(Geom_BSplineSurface) right = Handle(Geom_BSplineSurface)::DownCast(nurbs_surface()->Copy());
  left->Segment(0, 1, 0, 1);
  right->Segment(1, 2, 0, 1);
  BRepBuilderAPI_Sewing sewing;
  sewing.Add(BRepBuilderAPI_MakeFace(left, Precision::Confusion()));
  sewing.Add(BRepBuilderAPI_MakeFace(right, Precision::Confusion()));
  sewing.Perform();
  write_step(sewing.SewedShape(), file("two.step"));

  const Part part = import_cad(file("two.step"));
  ASSERT_EQ(part.faces().size(), 2u) << all_notes(part);
  EXPECT_TRUE(has_note(part, "2 faces in the file, 2 read, 0 skipped")) << all_notes(part);
  const std::vector<TopoDS_Face> occt = occt_faces(file("two.step"));
  ASSERT_EQ(occt.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(part.faces()[k].label, "face " + std::to_string(k) + " (nurbs)");
    EXPECT_TRUE(part.faces()[k].trim.empty());
    EXPECT_GT(expect_agrees_with_occt(part.faces()[k], occt[k], 1e-2), 0);
  }
  // Which face is which half: the shared boundary u = 1 is the same curve on both.
  const bool first_is_left = part.faces()[0].surface->param_hi().x() < 1.5;
  const Face& l = *part.faces()[first_is_left ? 0 : 1].surface;
  const Face& r = *part.faces()[first_is_left ? 1 : 0].surface;
  EXPECT_NEAR(l.param_hi().x(), 1, 1e-12);
  EXPECT_NEAR(r.param_lo().x(), 1, 1e-12);
  for (int j = 0; j <= 10; ++j) EXPECT_LT((l.point(Vec2(1, j / 10.0)) - r.point(Vec2(1, j / 10.0))).norm(), 1e-9);

  CadImportOptions second;
  second.faces = {1};
  const Part one = import_cad(file("two.step"), second);
  ASSERT_EQ(one.faces().size(), 1u);
  EXPECT_EQ(one.faces()[0].label, "face 1 (nurbs)");
  EXPECT_TRUE(one.faces()[0].surface->param_lo().isApprox(part.faces()[1].surface->param_lo()));
  EXPECT_TRUE(has_note(one, "2 faces in the file, 1 read, 0 skipped")) << all_notes(one);

  for (const std::vector<int>& bad : {std::vector<int>{2}, std::vector<int>{-1}, std::vector<int>{0, 0}}) {
    CadImportOptions options;
    options.faces = bad;
    try {
      (void)import_cad(file("two.step"), options);
      ADD_FAILURE() << "face choice accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("two.step"), std::string::npos) << e.what();
      if (bad.size() == 1) {
        EXPECT_NE(std::string(e.what()).find("the file has 2 faces"), std::string::npos) << e.what();
      }
    }
  }
}

/// Largest coordinate of the CARTESIAN_POINTs written in a STEP file (in the file's unit).
double largest_step_coordinate(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  const std::regex point(R"(CARTESIAN_POINT\s*\(\s*'[^']*'\s*,\s*\(([^)]*)\))");
  double largest = 0;
  for (auto it = std::sregex_iterator(s.begin(), s.end(), point); it != std::sregex_iterator(); ++it) {
    std::stringstream coords((*it)[1].str());
    std::string c;
    while (std::getline(coords, c, ',')) largest = std::max(largest, std::abs(std::stod(c)));
  }
  return largest;
}

TEST_F(CadImportTest, InchStepComesBackInMillimetres) {
  const Handle(Geom_BezierSurface) bezier = bezier_surface();
  const TopoDS_Face face = BRepBuilderAPI_MakeFace(bezier, Precision::Confusion());
  write_step(face, file("inch.step"), "INCH");
  write_step(face, file("mm.step"));
  // The file itself is in inches: its coordinates are the millimetres / 25.4.
  EXPECT_NEAR(largest_step_coordinate(file("inch.step")) * 25.4, largest_step_coordinate(file("mm.step")), 1e-6);
  EXPECT_GT(largest_step_coordinate(file("mm.step")), 50);

  const Part part = import_cad(file("inch.step"));
  EXPECT_TRUE(has_note(part, "unit: inch (converted to mm)")) << all_notes(part);
  const Face& s = *part.faces().front().surface;
  for (int i = 0; i <= 10; ++i)
    for (int j = 0; j <= 10; ++j) {
      const double u = i / 10.0, v = j / 10.0;
      EXPECT_LT((s.point(Vec2(u, v)) - vec(bezier->Value(u, v))).norm(), 1e-9);
    }
}

TEST_F(CadImportTest, InchIgesComesBackInMillimetres) {
  write_iges(BRepPrimAPI_MakeBox(10, 20, 30).Shape(), file("box.igs"), "IN");
  std::ifstream in(file("box.igs"));
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find("4HINCH"), std::string::npos);  // the global section names the unit
  EXPECT_NE(text.str().find("1.181102"), std::string::npos);  // 30 mm written as 1.181102 inch

  const Part part = import_cad(file("box.igs"));
  EXPECT_TRUE(has_note(part, "IGES file, unit: inch (converted to mm)")) << all_notes(part);
  ASSERT_EQ(part.faces().size(), 6u);
  EXPECT_LT((part.bounds().min - Vec3(0, 0, 0)).norm(), 1e-6);
  EXPECT_LT((part.bounds().max - Vec3(10, 20, 30)).norm(), 1e-6);
}

TEST_F(CadImportTest, PlaneAndCylinderFacesLieOnTheTrueSurfaces) {
  const gp_Ax3 frame(gp_Pnt(1, 2, 3), gp_Dir(0.2, 0.3, 1), gp_Dir(1, 0, -0.2));
  const gp_Pln plane(frame);
  constexpr double kRadius = 10, kA0 = 0.3, kA1 = 2.5, kZ0 = -4, kZ1 = 6;
  const Handle(Geom_CylindricalSurface) cylinder = new Geom_CylindricalSurface(gp_Ax3(gp::XOY()), kRadius);
  TopoDS_Compound both;
  BRep_Builder builder;
  builder.MakeCompound(both);
  builder.Add(both, BRepBuilderAPI_MakeFace(plane, -5, 7, -3, 4));
  builder.Add(both, BRepBuilderAPI_MakeFace(cylinder, kA0, kA1, kZ0, kZ1, Precision::Confusion()));
  write_step(both, file("analytic.step"));

  const Part part = import_cad(file("analytic.step"));
  ASSERT_EQ(part.faces().size(), 2u) << all_notes(part);
  EXPECT_EQ(part.faces()[0].label, "face 0 (plane)");
  EXPECT_EQ(part.faces()[1].label, "face 1 (cylinder)");
  constexpr int n = 30;
  {  // the plane: every point on it, and the patch spans exactly its rectangle
    const PartFace& f = part.faces()[0];
    EXPECT_TRUE(f.trim.empty());
    Vec2 lo(HUGE_VAL, HUGE_VAL), hi(-HUGE_VAL, -HUGE_VAL);
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n; ++j) {
        const Vec2 uv = f.surface->param_lo() + (f.surface->param_hi() - f.surface->param_lo()).cwiseProduct(Vec2(i, j) / n);
        const gp_Pnt p = pnt(f.surface->point(uv));
        EXPECT_LT(plane.Distance(p), 1e-9);
        const gp_Vec local(frame.Location(), p);
        const Vec2 xy(local.Dot(gp_Vec(frame.XDirection())), local.Dot(gp_Vec(frame.YDirection())));
        lo = lo.cwiseMin(xy);
        hi = hi.cwiseMax(xy);
      }
    EXPECT_LT((lo - Vec2(-5, -3)).norm(), 1e-9);
    EXPECT_LT((hi - Vec2(7, 4)).norm(), 1e-9);
  }
  {  // the cylinder: radius, angle range and height range, normals radial
    const PartFace& f = part.faces()[1];
    EXPECT_TRUE(f.trim.empty());
    double a_lo = HUGE_VAL, a_hi = -HUGE_VAL, z_lo = HUGE_VAL, z_hi = -HUGE_VAL;
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n; ++j) {
        const Vec2 uv = f.surface->param_lo() + (f.surface->param_hi() - f.surface->param_lo()).cwiseProduct(Vec2(i, j) / n);
        const SurfaceJet jet = f.surface->jet(uv);
        EXPECT_NEAR(std::hypot(jet.p.x(), jet.p.y()), kRadius, 1e-9);
        const Vec3 radial = Vec3(jet.p.x(), jet.p.y(), 0).normalized();
        EXPECT_LT(jet.su.cross(jet.sv).normalized().cross(radial).norm(), 1e-9);
        const double a = std::atan2(jet.p.y(), jet.p.x());
        a_lo = std::min(a_lo, a), a_hi = std::max(a_hi, a);
        z_lo = std::min(z_lo, jet.p.z()), z_hi = std::max(z_hi, jet.p.z());
      }
    EXPECT_NEAR(a_lo, kA0, 1e-9);
    EXPECT_NEAR(a_hi, kA1, 1e-9);
    EXPECT_NEAR(z_lo, kZ0, 1e-9);
    EXPECT_NEAR(z_hi, kZ1, 1e-9);
  }
}

/// A surface of revolution of a B-spline profile and an extrusion of a circular arc.
TopoDS_Shape revolution_and_extrusion() {
  TColgp_Array1OfPnt profile(1, 4);
  profile(1) = gp_Pnt(5, 0, 0), profile(2) = gp_Pnt(8, 0, 3), profile(3) = gp_Pnt(6, 0, 6), profile(4) = gp_Pnt(9, 0, 9);
  TColStd_Array1OfReal knots(1, 2);
  TColStd_Array1OfInteger mults(1, 2);
  knots(1) = 0, knots(2) = 1, mults(1) = 4, mults(2) = 4;
  const Handle(Geom_BSplineCurve) curve = new Geom_BSplineCurve(profile, knots, mults, 3);
  const TopoDS_Shape revolved = BRepPrimAPI_MakeRevol(BRepBuilderAPI_MakeEdge(curve), gp::OZ(), 1.5).Shape();
  const Handle(Geom_TrimmedCurve) arc = GC_MakeArcOfCircle(gp_Circ(gp_Ax2(gp_Pnt(30, 0, 0), gp::DZ()), 7), 0.2, 2.0, true).Value();
  const Handle(Geom_SurfaceOfLinearExtrusion) extrusion = new Geom_SurfaceOfLinearExtrusion(arc, gp_Dir(0.1, 0, 1));
  TopoDS_Compound both;
  BRep_Builder builder;
  builder.MakeCompound(both);
  builder.Add(both, revolved);
  builder.Add(both, BRepBuilderAPI_MakeFace(extrusion, 0.2, 2.0, 0, 12, Precision::Confusion()));
  return both;
}

/// A periodic B-spline cylinder (OCCT's own conversion of a cylinder) whose face runs across the seam,
/// u in [2 pi - 1, 2 pi + 1], with a hole on the seam: the patch must be cut across the seam.
TopoDS_Shape periodic_bspline_across_seam() {
  const Handle(Geom_CylindricalSurface) cylinder = new Geom_CylindricalSurface(gp_Ax3(gp::XOY()), 10);
  const Handle(Geom_BSplineSurface) surface =
      GeomConvert::SurfaceToBSplineSurface(new Geom_RectangularTrimmedSurface(cylinder, 0.0, 2 * M_PI, 0.0, 5.0));
  surface->SetUPeriodic();
  const TopoDS_Face face = BRepBuilderAPI_MakeFace(surface, -1.0, 1.0, 0.0, 5.0, Precision::Confusion());
  double u0, u1, v0, v1;
  BRepTools::UVBounds(face, u0, u1, v0, v1);
  const Handle(Geom2d_Circle) circle =
      new Geom2d_Circle(gp_Ax2d(gp_Pnt2d(0.5 * (u0 + u1), 2.5), gp_Dir2d(1, 0)), 0.8, Standard_False);
  TopoDS_Edge edge = BRepBuilderAPI_MakeEdge(circle, surface);
  BRepLib::BuildCurves3d(edge);
  BRepBuilderAPI_MakeFace with_hole(face);
  with_hole.Add(BRepBuilderAPI_MakeWire(edge));
  return with_hole.Face();
}

struct KindCase {
  std::string name;
  TopoDS_Shape (*shape)();
  std::vector<std::string> kinds;  // every face's label kind, in file order (a set of them)
};

void PrintTo(const KindCase& c, std::ostream* os) { *os << c.name; }

class SurfaceKinds : public CadImportTest, public ::testing::WithParamInterface<KindCase> {};

TEST_P(SurfaceKinds, ConvertAndAgreeWithOcct) {
  const KindCase& c = GetParam();
  const fs::path path = file(c.name + ".step");
  write_step(c.shape(), path);
  const Part part = import_cad(path);
  const std::vector<TopoDS_Face> occt = occt_faces(path);
  ASSERT_EQ(part.faces().size(), occt.size()) << all_notes(part);
  for (std::size_t k = 0; k < occt.size(); ++k) {
    const std::string& label = part.faces()[k].label;
    EXPECT_TRUE(std::any_of(c.kinds.begin(), c.kinds.end(), [&](const std::string& kind) { return label.find("(" + kind + ")") != std::string::npos; }))
        << label;
    EXPECT_GT(expect_agrees_with_occt(part.faces()[k], occt[k], 0.05, 16), 0) << label;
  }
  if (c.name == "periodic_bspline_across_seam") {  // cut across the seam: the face's own 2 radians
    ASSERT_EQ(part.faces().size(), 1u);
    EXPECT_EQ(part.faces()[0].trim.size(), 2u) << all_notes(part);
    const PartFace& f = part.faces()[0];
    const Vec2 lo = f.surface->param_lo(), hi = f.surface->param_hi();
    EXPECT_NEAR(hi.x() - lo.x(), 2.0, 1e-9);
    EXPECT_FALSE(f.contains(0.5 * (lo + hi)));  // the hole's centre, on the seam
    EXPECT_LT(std::abs(f.surface->point(0.5 * (lo + hi)).y()), 1e-9);  // the seam is at angle 0
    EXPECT_TRUE(f.contains(lo + 0.05 * (hi - lo)));
  }
}

INSTANTIATE_TEST_SUITE_P(
    CadImport, SurfaceKinds,
    ::testing::Values(
        KindCase{"sphere", [] { return BRepPrimAPI_MakeSphere(gp_Pnt(3, -2, 1), 7).Shape(); }, {"sphere"}},
        KindCase{"cone", [] { return BRepPrimAPI_MakeCone(6, 2, 9).Shape(); }, {"cone", "plane"}},
        KindCase{"torus", [] { return BRepPrimAPI_MakeTorus(12, 4).Shape(); }, {"torus"}},
        KindCase{"holed_cylinder",  // a cylinder drilled through across its seam, and its caps
                     [] {
                       const TopoDS_Shape body = BRepPrimAPI_MakeCylinder(gp_Ax2(gp::Origin(), gp::DZ()), 10, 20).Shape();
                       const TopoDS_Shape drill = BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(-20, 0, 10), gp::DX()), 3, 40).Shape();
                       return BRepAlgoAPI_Cut(body, drill).Shape();
                     },
                     {"cylinder", "plane"}},
        KindCase{"revolution_extrusion", revolution_and_extrusion, {"revolution", "extrusion"}},
        KindCase{"periodic_bspline_across_seam", periodic_bspline_across_seam, {"nurbs"}}),
    [](const ::testing::TestParamInfo<KindCase>& param_info) { return param_info.param.name; });

void expect_refused(const fs::path& path, const std::string& why, const CadImportOptions& options = {}) {
  try {
    (void)import_cad(path, options);
    ADD_FAILURE() << path << " was accepted";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(path.string()), std::string::npos) << message;
    EXPECT_NE(message.find(why), std::string::npos) << message;
  }
}

TEST_F(CadImportTest, BadFilesAreRefusedNamingTheFile) {
  std::ofstream(file("garbage.step")) << "this is not a STEP file;\nfoo(1,2;\n";
  expect_refused(file("garbage.step"), "not a readable STEP file");
  std::ofstream(file("garbage.igs")) << "nothing like IGES here\n";
  expect_refused(file("garbage.igs"), "not a readable IGES file");
  std::ofstream(file("empty.igs")).flush();
  expect_refused(file("empty.igs"), "empty file");
  expect_refused(file("missing.stp"), "no such file");
  expect_refused(file("part.txt"), "not a STEP or IGES file name");
  fs::create_directories(file("dir.step"));
  expect_refused(file("dir.step"), "not a regular file");

  // Only a vertex, only a curve: no face to read.
  write_step(BRepBuilderAPI_MakeVertex(gp_Pnt(1, 2, 3)), file("vertex.step"));
  expect_refused(file("vertex.step"), "no face or surface");
  write_step(BRepBuilderAPI_MakeEdge(gp_Pnt(0, 0, 0), gp_Pnt(10, 5, 0)), file("curve.step"));
  expect_refused(file("curve.step"), "no face or surface");

  // A truncated STEP file.
  write_step(holed_nurbs_face(), file("whole.step"));
  std::ifstream in(file("whole.step"));
  std::stringstream text;
  text << in.rdbuf();
  std::ofstream(file("truncated.step")) << text.str().substr(0, text.str().size() / 2);
  try {
    const Part part = import_cad(file("truncated.step"));
    ADD_FAILURE() << "truncated file accepted: " << all_notes(part);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("truncated.step"), std::string::npos) << e.what();
  }

  CadImportOptions options;
  options.faces = {3};
  expect_refused(file("whole.step"), "no face 3: the file has 1 face", options);
  CadImportOptions tolerance;
  tolerance.trim_tolerance_mm = 0;
  expect_refused(file("whole.step"), "trim tolerance", tolerance);
}

TEST(CadFileNames, AreRecognisedByExtension) {
  for (const char* name : {"a.step", "b.STP", "dir/c.iges", "d.IGS", "e.Step"}) EXPECT_TRUE(is_cad_file(name)) << name;
  for (const char* name : {"a.json", "b.stl", "step", "c.step.txt", "d.ig"}) EXPECT_FALSE(is_cad_file(name)) << name;
}

}  // namespace
}  // namespace vcrf
