// STEP and IGES parts through OpenCASCADE (OCCT): every face becomes a NurbsPatch with its trimming
// loops sampled into parameter-space polygons. The method is described in docs/cad-parts.md.
#include "vcrf/cad_import.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <optional>
#include <set>
#include <system_error>

// OpenCASCADE: seen by this file alone (a SYSTEM include of its object library, src/CMakeLists.txt).
#include <BRepBuilderAPI_NurbsConvert.hxx>
#include <BRepTools_WireExplorer.hxx>
#include <BRep_Tool.hxx>
#include <Geom2d_Curve.hxx>
#include <GeomAdaptor_Surface.hxx>
#include <Geom_BSplineSurface.hxx>
#include <Geom_RectangularTrimmedSurface.hxx>
#include <IGESControl_Reader.hxx>
#include <Interface_Check.hxx>
#include <Interface_CheckIterator.hxx>
#include <XSControl_WorkSession.hxx>
#include <IGESData_GlobalSection.hxx>
#include <IGESData_IGESModel.hxx>
#include <Interface_Static.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_Printer.hxx>
#include <STEPControl_Reader.hxx>
#include <Standard_Failure.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColStd_Array2OfReal.hxx>
#include <TColStd_SequenceOfAsciiString.hxx>
#include <TColgp_Array2OfPnt.hxx>
#include <TCollection_HAsciiString.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Wire.hxx>

#include "io/byte_stream.h"
#include "io/reader_process.h"
#include "vcrf/error.h"
#include "vcrf/nurbs_patch.h"

namespace vcrf {
namespace {

/// Each edge's pcurve is first cut into this many pieces, so that a closed edge (a full circle, whose
/// chord from start to end is a point) and an S-shaped one are seen before the error test refines.
constexpr int kInitialPiecesPerEdge = 8;
/// Bisection depth per initial piece: 2^16 pieces at most, far below any tolerance a CAD file needs.
constexpr int kMaxRefinementDepth = 16;
/// The chord error is estimated to first order at three points of each piece; half the tolerance is
/// allowed there, leaving the other half for the linearisation and for what lies between the points.
constexpr double kChordErrorShare = 0.5;
/// Pcurves may leave the surface's parameter rectangle by the file's own tolerances; slack, relative to
/// the rectangle's size, within which a loop counts as inside it (and is clamped) or on its border.
constexpr double kParamSlack = 1e-7;
/// A single loop on the border of the rectangle whose area is this close to the rectangle's is the
/// rectangle itself: the face is untrimmed.
constexpr double kNaturalAreaRatio = 1 - 1e-6;
/// How many of OCCT's failure messages go into an InputError.
constexpr int kMessagesQuoted = 2;

enum class CadFormat { step, iges };

std::optional<CadFormat> format_of(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".step" || ext == ".stp") return CadFormat::step;
  if (ext == ".iges" || ext == ".igs") return CadFormat::iges;
  return std::nullopt;
}

/// Collects what OCCT's readers report (they print to std::cout otherwise), to quote it in errors.
class MessageCollector final : public Message_Printer {
 public:
  const std::vector<std::string>& failures() const { return failures_; }

 protected:
  void send(const TCollection_AsciiString& text, const Message_Gravity gravity) const override {
    if (gravity >= Message_Alarm && static_cast<int>(failures_.size()) < kMessagesQuoted) {
      std::string s = text.ToCString();
      s.erase(std::remove(s.begin(), s.end(), '\n'), s.end());
      while (!s.empty() && (s.back() == ' ' || s.back() == '*')) s.pop_back();
      while (!s.empty() && (s.front() == ' ' || s.front() == '*')) s.erase(s.begin());
      if (!s.empty()) failures_.push_back(s);
    }
  }

 private:
  mutable std::vector<std::string> failures_;
};

/// For its lifetime, OCCT's process-wide messenger writes to a MessageCollector instead of its
/// printers (std::cout): the command line's output stays ours. The printers come back afterwards.
class CollectedOcctMessages {
 public:
  CollectedOcctMessages() : collector_(new MessageCollector) {
    Message_SequenceOfPrinters& printers = Message::DefaultMessenger()->ChangePrinters();
    saved_ = printers;
    printers.Clear();
    printers.Append(collector_);
  }
  ~CollectedOcctMessages() { Message::DefaultMessenger()->ChangePrinters() = saved_; }
  CollectedOcctMessages(const CollectedOcctMessages&) = delete;
  CollectedOcctMessages& operator=(const CollectedOcctMessages&) = delete;

  /// ": <first messages>" or nothing.
  [[nodiscard]] std::string quoted() const {
    std::string s;
    for (const std::string& m : collector_->failures()) s += (s.empty() ? ": " : "; ") + m;
    return s;
  }

 private:
  Handle(MessageCollector) collector_;
  Message_SequenceOfPrinters saved_;
};

/// What a reader gives: the shape in mm and what the file said about itself.
struct ReadShape {
  TopoDS_Shape shape;
  std::string format;  ///< "STEP" or "IGES"
  std::string unit;    ///< "unit: inch (converted to mm)"
};

/// OCCT's readers scale to the unit named by the static parameter xstep.cascade.unit; vcrf works in
/// mm, so it is set to MM before every read (the readers' controllers create it with that default).
void read_in_millimetres() { Interface_Static::SetCVal("xstep.cascade.unit", "MM"); }

std::string unit_note(std::string unit_name) {
  std::transform(unit_name.begin(), unit_name.end(), unit_name.begin(), [](unsigned char c) { return std::tolower(c); });
  if (unit_name.empty()) return "unit: not stated (read as mm)";
  const bool mm = unit_name == "millimetre" || unit_name == "millimeter" || unit_name == "mm";
  return "unit: " + unit_name + (mm ? "" : " (converted to mm)");
}

/// Refuses a file in which OCCT's reader failed on entities (a reference to an entity of the wrong type,
/// a parameter it could not read): such an entity keeps a null field that OCCT's transfer later
/// dereferences (fuzz_cad_step: a VERTEX_POINT naming a misspelt CARTESIAN_POINT crashed inside
/// StepToGeom::MakeCartesianPoint). Warnings, unknown entity types included, are left to the transfer.
void refuse_failed_entities(XSControl_Reader& reader, const std::string& name, const char* format) {
  const Interface_CheckIterator checks = reader.WS()->ModelCheckList(Standard_False);  // the load's checks
  if (checks.IsEmpty(Standard_True)) return;
  int failed = 0;
  std::string first;
  for (checks.Start(); checks.More(); checks.Next()) {
    const Handle(Interface_Check)& check = checks.Value();
    if (check.IsNull() || !check->HasFailed()) continue;
    ++failed;
    if (first.empty())
      first = "entity " + std::to_string(checks.Number()) + ": " +
              (check->NbFails() > 0 ? std::string(check->CFail(1)) : std::string("failed"));
  }
  if (failed > 0)
    throw InputError(name + ": a corrupt " + format + " file: " + std::to_string(failed) +
                     " entit" + (failed == 1 ? "y" : "ies") + " could not be read (" + first + ")");
}

ReadShape read_step(const std::string& name, const CollectedOcctMessages& messages) {
  STEPControl_Reader reader;
  read_in_millimetres();
  const IFSelect_ReturnStatus status = reader.ReadFile(name.c_str());
  if (status != IFSelect_RetDone) throw InputError(name + ": not a readable STEP file" + messages.quoted());
  refuse_failed_entities(reader, name, "STEP");
  TColStd_SequenceOfAsciiString lengths, angles, solid_angles;
  reader.FileUnits(lengths, angles, solid_angles);
  std::string unit;
  for (int i = 1; i <= lengths.Length(); ++i) {
    const std::string u = lengths(i).ToCString();
    if (unit.find(u) == std::string::npos) unit += (unit.empty() ? "" : ", ") + u;
  }
  reader.TransferRoots();
  if (reader.NbShapes() == 0) throw InputError(name + ": the STEP file holds no shape (no surface to read)");
  return {reader.OneShape(), "STEP", unit_note(unit)};
}

/// IGES global section unit flags (IGES 5.3, section 2.2.4.3, parameter 14).
std::string iges_unit_name(int flag, const Handle(TCollection_HAsciiString)& name) {
  switch (flag) {
    case 1: return "inch";
    case 2: return "millimetre";
    case 4: return "foot";
    case 5: return "mile";
    case 6: return "metre";
    case 7: return "kilometre";
    case 8: return "mil";
    case 9: return "micron";
    case 10: return "centimetre";
    case 11: return "microinch";
    default: return name.IsNull() ? std::string() : std::string(name->ToCString());
  }
}

/// IGES is a fixed format (IGES 5.3, section 2.1): lines of 80 columns, the section letter (S, G, D, P,
/// T) in column 73, the sections in that order. OCCT's IGES parser (igesread, in C) trusts the layout:
/// a file with short, shifted or NUL-holding lines crashed it (fuzz_cad_iges: SEGV in iges_newparam),
/// so the layout is checked first. Trailing blanks may be missing (up to column 73 must be there).
void check_iges_layout(const std::string& name) {
  std::ifstream in(name, std::ios::binary);
  if (!in) return;  // the reader reports an unreadable file
  static const std::string kSections = "SGDPT";
  std::size_t section = 0;
  std::string line;
  for (long number = 1; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::string where = name + ": not a readable IGES file: line " + std::to_string(number);
    for (const char c : line)
      if (static_cast<unsigned char>(c) < 0x20 && c != '\t')
        throw InputError(where + " holds a control character: not an IGES file in fixed (80-column) format");
    if (line.size() < 73 || line.size() > 80)
      throw InputError(where + " has " + std::to_string(line.size()) +
                       " columns: IGES lines have 80, the section letter in column 73");
    const std::size_t s = kSections.find(line[72]);
    if (s == std::string::npos)
      throw InputError(where + ": column 73 is '" + std::string(1, line[72]) +
                       "', not a section letter (S, G, D, P or T; compressed and binary IGES are not read)");
    if (s < section) throw InputError(where + ": section " + std::string(1, line[72]) + " after section " +
                                      std::string(1, kSections[section]));
    section = s;
  }
}

ReadShape read_iges(const std::string& name, const CollectedOcctMessages& messages) {
  IGESControl_Reader reader;  // the layout was checked before (check_iges_layout, in this process)
  read_in_millimetres();
  const IFSelect_ReturnStatus status = reader.ReadFile(name.c_str());
  if (status != IFSelect_RetDone) throw InputError(name + ": not a readable IGES file" + messages.quoted());
  const Handle(IGESData_IGESModel) model = reader.IGESModel();
  if (model.IsNull() || model->NbEntities() == 0)
    throw InputError(name + ": not a readable IGES file (no IGES entities in it)" + messages.quoted());
  refuse_failed_entities(reader, name, "IGES");
  const IGESData_GlobalSection& global = model->GlobalSection();
  const std::string unit = iges_unit_name(global.UnitFlag(), global.UnitName());
  reader.TransferRoots();
  if (reader.NbShapes() == 0) throw InputError(name + ": the IGES file holds no shape (no surface to read)");
  return {reader.OneShape(), "IGES", unit_note(unit)};
}

/// The surface kind as the file gives it, for labels and notes.
std::string surface_kind(const Handle(Geom_Surface)& surface) {
  const GeomAdaptor_Surface adaptor(surface);
  switch (adaptor.GetType()) {
    case GeomAbs_Plane: return "plane";
    case GeomAbs_Cylinder: return "cylinder";
    case GeomAbs_Cone: return "cone";
    case GeomAbs_Sphere: return "sphere";
    case GeomAbs_Torus: return "torus";
    case GeomAbs_BezierSurface: return "bezier";
    case GeomAbs_BSplineSurface: {
      const Handle(Geom_BSplineSurface) b = adaptor.BSpline();
      return b->IsURational() || b->IsVRational() ? "nurbs" : "bspline";
    }
    case GeomAbs_SurfaceOfRevolution: return "revolution";
    case GeomAbs_SurfaceOfExtrusion: return "extrusion";
    case GeomAbs_OffsetSurface: return "offset";
    default: return "other";
  }
}

/// How notes and messages name a face: "face 3 (cylinder)".
std::string face_label(const TopoDS_Face& face, int index) {
  return "face " + std::to_string(index) + " (" + surface_kind(BRep_Tool::Surface(face)) + ")";
}

/// Why a face is left out (a note when all faces are read, an InputError when it was asked for).
struct FaceSkipped {
  std::string reason;
};

Handle(Geom_BSplineSurface) bspline_of(const TopoDS_Face& face) {
  Handle(Geom_Surface) s = BRep_Tool::Surface(face);
  if (const auto trimmed = Handle(Geom_RectangularTrimmedSurface)::DownCast(s)) s = trimmed->BasisSurface();
  return Handle(Geom_BSplineSurface)::DownCast(s);
}

/// Appends to `loop` the pcurve c over [ta, tb] (ta > tb walks it backwards) as a polygon whose pieces
/// are within `tolerance` of the curve on the surface. The error of a piece is estimated at three
/// interior points q = c(t) through the surface's Jacobian J = [S_u S_v] at q: with d the parameter
/// offset from q to the chord's nearest point in the metric J^T J, the distance on the surface is
/// |J d| to first order.
class PcurveSampler {
 public:
  PcurveSampler(const Geom2d_Curve& curve, const Geom_Surface& surface, double tolerance)
      : curve_(curve), surface_(surface), allowed_(kChordErrorShare * tolerance) {}

  void append(double ta, double tb, ParamLoop& loop) {
    Vec2 pa = at(ta);
    loop.push_back(pa);
    for (int k = 1; k <= kInitialPiecesPerEdge; ++k) {
      const double t = ta + (tb - ta) * k / kInitialPiecesPerEdge;
      const double t_prev = ta + (tb - ta) * (k - 1) / kInitialPiecesPerEdge;
      const Vec2 pb = at(t);
      refine(t_prev, pa, t, pb, 0, loop);
      pa = pb;
    }
  }
  /// Some piece reached kMaxRefinementDepth before meeting the tolerance.
  [[nodiscard]] bool depth_exhausted() const { return depth_exhausted_; }

 private:
  Vec2 at(double t) const {
    const gp_Pnt2d p = curve_.Value(t);
    return Vec2(p.X(), p.Y());
  }

  double chord_error(const Vec2& a, const Vec2& b, double t) const {
    const Vec2 q = at(t);
    gp_Pnt p;
    gp_Vec su, sv;
    surface_.D1(q.x(), q.y(), p, su, sv);
    const Vec3 ju(su.X(), su.Y(), su.Z()), jv(sv.X(), sv.Y(), sv.Z());
    const auto image = [&](const Vec2& d) { return Vec3(ju * d.x() + jv * d.y()); };
    const Vec3 ab = image(b - a), aq = image(q - a);
    const double len2 = ab.squaredNorm();
    const double s = len2 > 0 ? std::clamp(aq.dot(ab) / len2, 0.0, 1.0) : 0.0;
    return (aq - s * ab).norm();
  }

  void refine(double ta, const Vec2& pa, double tb, const Vec2& pb, int depth, ParamLoop& loop) {
    bool fine = true;
    for (const double f : {0.25, 0.5, 0.75})
      if (chord_error(pa, pb, ta + f * (tb - ta)) > allowed_) {
        fine = false;
        break;
      }
    if (!fine && depth >= kMaxRefinementDepth) {
      depth_exhausted_ = true;
      fine = true;
    }
    if (fine) {
      loop.push_back(pb);
      return;
    }
    const double tm = 0.5 * (ta + tb);
    const Vec2 pm = at(tm);
    refine(ta, pa, tm, pm, depth + 1, loop);
    refine(tm, pm, tb, pb, depth + 1, loop);
  }

  const Geom2d_Curve& curve_;
  const Geom_Surface& surface_;
  double allowed_;
  bool depth_exhausted_ = false;
};

/// Removes repeated vertices (edge ends are pushed by both edges) and the closing repeat.
void drop_repeats(ParamLoop& loop) {
  ParamLoop out;
  for (const Vec2& v : loop)
    if (out.empty() || (v - out.back()).norm() > 0) out.push_back(v);
  while (out.size() > 1 && (out.back() - out.front()).norm() == 0) out.pop_back();
  loop = std::move(out);
}

struct SampledLoops {
  std::vector<ParamLoop> loops;
  bool depth_exhausted = false;
};

/// Every wire of the face as a polygon in the surface's parameters, its edges in wire order (their
/// orientation respected: a seam edge comes twice, once per side), degenerate edges left out.
SampledLoops sample_wires(const TopoDS_Face& face, const Geom_Surface& surface, double tolerance) {
  SampledLoops out;
  for (TopExp_Explorer w(face, TopAbs_WIRE); w.More(); w.Next()) {
    ParamLoop loop;
    for (BRepTools_WireExplorer e(TopoDS::Wire(w.Current()), face); e.More(); e.Next()) {
      const TopoDS_Edge& edge = e.Current();
      if (BRep_Tool::Degenerated(edge)) continue;
      double t0 = 0, t1 = 0;
      const Handle(Geom2d_Curve) pcurve = BRep_Tool::CurveOnSurface(edge, face, t0, t1);
      if (pcurve.IsNull()) throw FaceSkipped{"an edge has no curve in the surface's parameters"};
      PcurveSampler sampler(*pcurve, surface, tolerance);
      if (edge.Orientation() == TopAbs_REVERSED)
        sampler.append(t1, t0, loop);
      else
        sampler.append(t0, t1, loop);
      out.depth_exhausted = out.depth_exhausted || sampler.depth_exhausted();
    }
    drop_repeats(loop);
    if (loop.size() >= 3) out.loops.push_back(std::move(loop));
  }
  return out;
}

struct Interval {
  double lo, hi;
};

Interval loop_extent(const std::vector<ParamLoop>& loops, int axis) {
  Interval r{HUGE_VAL, -HUGE_VAL};
  for (const ParamLoop& loop : loops)
    for (const Vec2& v : loop) r = {std::min(r.lo, v[axis]), std::max(r.hi, v[axis])};
  return r;
}

/// The parameter interval along `axis` the face's NURBS is cut to: the loops' extent inside the
/// surface's. Along a periodic direction the loops may sit a period away from the surface's interval
/// or cross its seam; each loop is moved by whole periods to start in the interval, and the result is
/// the loops' extent (at most one period: OCCT's Segment cuts a periodic surface anywhere).
Interval face_interval(std::vector<ParamLoop>& loops, int axis, Interval domain, bool periodic, double period) {
  const double slack = kParamSlack * (domain.hi - domain.lo);
  if (periodic) {
    for (ParamLoop& loop : loops) {
      double lo = HUGE_VAL;
      for (const Vec2& v : loop) lo = std::min(lo, v[axis]);
      const double shift = period * std::floor((lo - domain.lo + slack) / period);
      if (shift != 0)
        for (Vec2& v : loop) v[axis] -= shift;
    }
    const Interval e = loop_extent(loops, axis);
    if (e.hi - e.lo > period + slack)
      throw FaceSkipped{"its trimming loops cross the seam of the periodic surface"};
    return {e.lo, std::min(e.hi, e.lo + period)};
  }
  const Interval e = loop_extent(loops, axis);  // beyond the surface's interval: clamped to it later
  return {std::max(e.lo, domain.lo), std::min(e.hi, domain.hi)};
}

bool differs(Interval a, Interval b, double slack) {
  return std::abs(a.lo - b.lo) > slack || std::abs(a.hi - b.hi) > slack;
}

double signed_area(const ParamLoop& loop) {
  double a = 0;
  for (std::size_t i = 0, j = loop.size() - 1; i < loop.size(); j = i++)
    a += loop[j].x() * loop[i].y() - loop[i].x() * loop[j].y();
  return 0.5 * a;
}

/// One loop that runs along the rectangle's border and encloses all of it.
bool is_natural_boundary(const std::vector<ParamLoop>& loops, const Vec2& lo, const Vec2& hi) {
  if (loops.size() != 1) return false;
  const Vec2 slack = kParamSlack * (hi - lo);
  for (const Vec2& v : loops.front()) {
    const bool on_u_side = std::abs(v.x() - lo.x()) <= slack.x() || std::abs(v.x() - hi.x()) <= slack.x();
    const bool on_v_side = std::abs(v.y() - lo.y()) <= slack.y() || std::abs(v.y() - hi.y()) <= slack.y();
    if (!on_u_side && !on_v_side) return false;
  }
  const Vec2 size = hi - lo;
  return std::abs(signed_area(loops.front())) >= kNaturalAreaRatio * size.x() * size.y();
}

/// OCCT's non-periodic B-spline (poles and knots from 1, multiplicities) as vcrf's NurbsData (full
/// knot vectors, control_points[i][j] along u with i).
NurbsData nurbs_data(const Geom_BSplineSurface& s) {
  NurbsData d;
  d.degree_u = s.UDegree();
  d.degree_v = s.VDegree();
  const int nu = s.NbUPoles(), nv = s.NbVPoles();
  TColStd_Array1OfReal ku(1, nu + d.degree_u + 1), kv(1, nv + d.degree_v + 1);
  s.UKnotSequence(ku);
  s.VKnotSequence(kv);
  d.knots_u.assign(ku.begin(), ku.end());
  d.knots_v.assign(kv.begin(), kv.end());
  TColgp_Array2OfPnt poles(1, nu, 1, nv);
  s.Poles(poles);
  const bool rational = s.IsURational() || s.IsVRational();
  TColStd_Array2OfReal weights(1, nu, 1, nv);
  if (rational) s.Weights(weights);
  d.control_points.assign(nu, std::vector<Vec3>(nv));
  if (rational) d.weights.assign(nu, std::vector<double>(nv));
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const gp_Pnt& p = poles(i + 1, j + 1);
      d.control_points[i][j] = Vec3(p.X(), p.Y(), p.Z());
      if (rational) d.weights[i][j] = weights(i + 1, j + 1);
    }
  return d;
}

struct ImportedFace {
  PartFace face;
  std::string note;
};

ImportedFace import_face(const TopoDS_Face& original, int index, const std::string& file, double tolerance) {
  const std::string label = face_label(original, index);
  // Converted forward: the wires' edges then carry their orientation on the surface itself.
  BRepBuilderAPI_NurbsConvert convert(TopoDS::Face(original.Oriented(TopAbs_FORWARD)), Standard_True);
  if (!convert.IsDone()) throw FaceSkipped{"OpenCASCADE could not convert it to a NURBS surface"};
  const TopoDS_Shape converted_shape = convert.Shape();
  if (converted_shape.ShapeType() != TopAbs_FACE) throw FaceSkipped{"its NURBS conversion is not a face"};
  const TopoDS_Face converted = TopoDS::Face(converted_shape);
  const Handle(Geom_BSplineSurface) surface = bspline_of(converted);
  if (surface.IsNull()) throw FaceSkipped{"OpenCASCADE could not convert it to a NURBS surface"};

  SampledLoops sampled = sample_wires(converted, *surface, tolerance);
  std::vector<ParamLoop>& loops = sampled.loops;
  if (loops.empty()) throw FaceSkipped{"it has no boundary"};

  double u1, u2, v1, v2;
  surface->Bounds(u1, u2, v1, v2);
  const Interval du{u1, u2}, dv{v1, v2};
  const Interval fu = face_interval(loops, 0, du, surface->IsUPeriodic(), surface->IsUPeriodic() ? surface->UPeriod() : 0);
  const Interval fv = face_interval(loops, 1, dv, surface->IsVPeriodic(), surface->IsVPeriodic() ? surface->VPeriod() : 0);
  if (!(fu.hi > fu.lo && fv.hi > fv.lo)) throw FaceSkipped{"its boundary encloses no area in the surface's parameters"};

  // The NURBS is cut (exactly, by knot insertion) to the face's parameter box and made non-periodic.
  const Handle(Geom_BSplineSurface) cut = Handle(Geom_BSplineSurface)::DownCast(surface->Copy());
  if (differs(fu, du, kParamSlack * (u2 - u1)) || differs(fv, dv, kParamSlack * (v2 - v1))) cut->Segment(fu.lo, fu.hi, fv.lo, fv.hi);
  if (cut->IsUPeriodic()) cut->SetUNotPeriodic();
  if (cut->IsVPeriodic()) cut->SetVNotPeriodic();

  NurbsData data = nurbs_data(*cut);
  auto patch = std::make_shared<NurbsPatch>(std::move(data), file + ": " + label);
  const Vec2 lo = patch->param_lo(), hi = patch->param_hi();
  std::size_t vertices = 0;
  for (ParamLoop& loop : loops) {
    for (Vec2& v : loop) v = v.cwiseMax(lo).cwiseMin(hi);
    vertices += loop.size();
  }

  ImportedFace out;
  out.face.surface = std::move(patch);
  out.face.label = label;
  if (is_natural_boundary(loops, lo, hi)) {
    out.note = label + ": untrimmed";
  } else {
    out.note = label + ": " + std::to_string(loops.size()) + (loops.size() == 1 ? " trimming loop, " : " trimming loops, ") +
               std::to_string(vertices) + " vertices";
    out.face.trim = std::move(loops);
  }
  if (sampled.depth_exhausted) out.note += " (the trim tolerance was not reached on some edge)";
  return out;
}

std::string plural(std::size_t n, const std::string& word) { return std::to_string(n) + " " + word + (n == 1 ? "" : "s"); }

void check_readable(const std::filesystem::path& file, const std::string& name) {
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (!std::filesystem::exists(status)) throw InputError(name + ": no such file");
  if (!std::filesystem::is_regular_file(status)) throw InputError(name + ": not a regular file");
  if (!std::ifstream(file, std::ios::binary)) throw InputError(name + ": cannot be opened for reading");
  if (std::filesystem::file_size(file, ec) == 0 && !ec) throw InputError(name + ": empty file");
}

/// The face indices to read, checked against the file's count.
std::vector<int> selected_faces(const CadImportOptions& options, int count, const std::string& name) {
  std::vector<int> chosen;
  if (options.faces.empty()) {
    for (int k = 0; k < count; ++k) chosen.push_back(k);
    return chosen;
  }
  std::set<int> seen;
  for (const int k : options.faces) {
    if (k < 0 || k >= count)
      throw InputError(name + ": no face " + std::to_string(k) + ": the file has " + plural(count, "face") +
                       (count > 1 ? " (0 to " + std::to_string(count - 1) + ")" : " (0)"));
    if (!seen.insert(k).second) throw InputError(name + ": face " + std::to_string(k) + " is chosen twice");
    chosen.push_back(k);
  }
  return chosen;
}

/// What the child process reads from a file: the part's faces and its notes (the Part itself, with
/// its bounds, is made once, in the parent).
struct ImportedFaces {
  std::vector<PartFace> faces;
  std::vector<std::string> notes;
};

ImportedFaces import_shape(const ReadShape& read, const std::string& name, const CadImportOptions& options) {
  TopTools_IndexedMapOfShape faces;  // each face once, in the order the file gives them
  TopExp::MapShapes(read.shape, TopAbs_FACE, faces);
  if (faces.Extent() == 0) {
    TopTools_IndexedMapOfShape edges, vertices;
    TopExp::MapShapes(read.shape, TopAbs_EDGE, edges);
    TopExp::MapShapes(read.shape, TopAbs_VERTEX, vertices);
    throw InputError(name + ": the " + read.format + " file holds no face or surface (only " + plural(edges.Extent(), "edge") +
                     " and " + plural(vertices.Extent(), "vertex") + ")");
  }
  const bool all = options.faces.empty();
  const std::vector<int> chosen = selected_faces(options, faces.Extent(), name);

  std::vector<PartFace> part_faces;
  std::vector<std::string> face_notes;
  std::size_t skipped = 0;
  for (const int k : chosen) {
    const TopoDS_Face& face = TopoDS::Face(faces(k + 1));
    try {
      ImportedFace imported = import_face(face, k, name, options.trim_tolerance_mm);
      part_faces.push_back(std::move(imported.face));
      face_notes.push_back(std::move(imported.note));
    } catch (const FaceSkipped& skip) {
      const std::string label = face_label(face, k);
      if (!all) throw InputError(name + ": " + label + " cannot be read: " + skip.reason);
      face_notes.push_back(label + ": skipped: " + skip.reason);
      ++skipped;
    } catch (const InputError& e) {  // the NURBS itself refused (NurbsPatch names the face)
      if (!all) throw;
      face_notes.push_back(std::string(e.what()) + " (skipped)");
      ++skipped;
    } catch (const Standard_Failure& failure) {  // OCCT gave up on this face alone
      const std::string label = face_label(face, k);
      const std::string reason = std::string("OpenCASCADE failed on it: ") + failure.DynamicType()->Name() + " " +
                                 (failure.GetMessageString() ? failure.GetMessageString() : "");
      if (!all) throw InputError(name + ": " + label + " cannot be read: " + reason);
      face_notes.push_back(label + ": skipped: " + reason);
      ++skipped;
    }
  }
  if (part_faces.empty())
    throw InputError(name + ": none of its " + plural(faces.Extent(), "face") + " could be read (" + face_notes.front() + ")");

  ImportedFaces out;
  out.faces = std::move(part_faces);
  out.notes.push_back(read.format + " file, " + read.unit);
  out.notes.push_back(plural(faces.Extent(), "face") + " in the file, " + std::to_string(chosen.size() - skipped) +
                      " read, " + std::to_string(skipped) + " skipped");
  for (std::string& n : face_notes) out.notes.push_back(std::move(n));
  return out;
}

ImportedFaces import_here(const std::string& name, CadFormat format, const CadImportOptions& options) {
  try {
    const CollectedOcctMessages messages;
    const ReadShape read = format == CadFormat::step ? read_step(name, messages) : read_iges(name, messages);
    return import_shape(read, name, options);
  } catch (const Standard_Failure& failure) {
    const char* what = failure.GetMessageString();
    throw InputError(name + ": OpenCASCADE failed while reading it: " + (what && *what ? what : failure.DynamicType()->Name()));
  }
}

/// What the child read, as bytes: each face's NURBS, trim and label, the notes.
std::string to_bytes(const ImportedFaces& read) {
  ByteWriter out;
  out.put(read.faces.size());
  for (const PartFace& face : read.faces) {
    const NurbsData& d = dynamic_cast<const NurbsPatch&>(*face.surface).data();
    out.put(d.degree_u);
    out.put(d.degree_v);
    out.put(d.knots_u);
    out.put(d.knots_v);
    out.put(d.control_points);
    out.put(d.weights);
    out.put(face.trim);
    out.put(face.label);
  }
  out.put(read.notes);
  return out.take();
}

/// The part that to_bytes wrote, its faces named as import_face names them.
Part part_of(const std::string& bytes, const std::string& name) {
  ByteReader in(bytes);
  std::vector<PartFace> faces;
  for (auto n = in.get<std::size_t>(); n > 0; --n) {  // no count trusted for an allocation
    PartFace& face = faces.emplace_back();
    NurbsData d;
    d.degree_u = in.get<int>();
    d.degree_v = in.get<int>();
    d.knots_u = in.get<std::vector<double>>();
    d.knots_v = in.get<std::vector<double>>();
    d.control_points = in.get<std::vector<std::vector<Vec3>>>();
    d.weights = in.get<std::vector<std::vector<double>>>();
    face.trim = in.get<std::vector<ParamLoop>>();
    face.label = in.get<std::string>();
    face.surface = std::make_shared<NurbsPatch>(std::move(d), name + ": " + face.label);
  }
  std::vector<std::string> notes = in.get<std::vector<std::string>>();
  if (!in.at_end()) throw std::runtime_error(name + ": the CAD reader's answer has bytes left over");
  Part part = Part::of_faces(name, std::move(faces));
  for (std::string& note : notes) part.add_note(std::move(note));
  return part;
}

}  // namespace

bool is_cad_file(const std::filesystem::path& file) { return format_of(file).has_value(); }

Part import_cad(const std::filesystem::path& file, const CadImportOptions& options) {
  const std::string name = file.string();
  const std::optional<CadFormat> format = format_of(file);
  if (!format) throw InputError(name + ": not a STEP or IGES file name (.step, .stp, .iges or .igs)");
  if (!(options.trim_tolerance_mm > 0) || !std::isfinite(options.trim_tolerance_mm))
    throw InputError(name + ": the trim tolerance must be a positive number of mm");
  check_readable(file, name);
  if (*format == CadFormat::iges) check_iges_layout(name);  // text only: here, where a fuzzer sees it
  // OpenCASCADE (and our conversion of what it read) runs in a child process: a file it crashes on is
  // refused, and vcrf goes on.
  return part_of(read_in_child_process("OpenCASCADE reading " + name, options.time_limit_s,
                                       [&] { return to_bytes(import_here(name, *format, options)); }),
                 name);
}

}  // namespace vcrf
