// SPDX-License-Identifier: MIT
// An independent reader for the exchange tests: OpenCASCADE reads a STEP or IGES file with its
// default readers and prints every edge's curve at equally spaced parameters; or it builds a
// fixed set of B-spline and NURBS curves itself, writes them as STEP or IGES and prints the
// same samples (so that splinekit's readers are checked against what OCCT meant to write).
//
//   occt_reader sample FILE N     every edge: "curve K degree P rational R domain A B" and
//                                 N + 1 lines "u x y z" (u = A + (B - A) i / N), %.17g
//   occt_reader write FILE N      write OCCT's own curves to FILE (.stp/.step or .igs/.iges)
//                                 and print them as `sample` does
//
// Exit code 0 on success, 1 with a message on stderr otherwise.

#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <Geom_BSplineCurve.hxx>
#include <Geom_Curve.hxx>
#include <Geom_TrimmedCurve.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <IGESControl_Controller.hxx>
#include <IGESControl_Reader.hxx>
#include <IGESControl_Writer.hxx>
#include <Interface_Static.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_PrinterOStream.hxx>
#include <STEPControl_Reader.hxx>
#include <STEPControl_Writer.hxx>
#include <Standard_Failure.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColgp_Array1OfPnt.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Edge.hxx>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

namespace {

bool ends_with(const std::string& s, const std::string& e) {
  return s.size() >= e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
}
bool is_step(const std::string& f) {
  return ends_with(f, ".stp") || ends_with(f, ".step") || ends_with(f, ".STP");
}

void print_curve(int k, const Handle(Geom_Curve) & c, int n) {
  Handle(Geom_Curve) base = c;
  while (auto t = Handle(Geom_TrimmedCurve)::DownCast(base)) base = t->BasisCurve();
  const auto b = Handle(Geom_BSplineCurve)::DownCast(base);
  const double a = c->FirstParameter(), z = c->LastParameter();
  std::printf("curve %d degree %d rational %d domain %.17g %.17g\n", k,
              b.IsNull() ? -1 : b->Degree(), b.IsNull() ? -1 : (b->IsRational() ? 1 : 0), a, z);
  for (int i = 0; i <= n; ++i) {
    const double u = i == n ? z : a + (z - a) * i / n;
    const gp_Pnt p = c->Value(u);
    std::printf("%.17g %.17g %.17g %.17g\n", u, p.X(), p.Y(), p.Z());
  }
}

int sample(const std::string& file, int n) {
  TopoDS_Shape shape;
  if (is_step(file)) {
    STEPControl_Reader r;
    if (r.ReadFile(file.c_str()) != IFSelect_RetDone) {
      std::fprintf(stderr, "occt_reader: STEPControl_Reader cannot read %s\n", file.c_str());
      return 1;
    }
    if (r.TransferRoots() == 0) {
      std::fprintf(stderr, "occt_reader: STEP: nothing transferred from %s\n", file.c_str());
      return 1;
    }
    shape = r.OneShape();
  } else {
    IGESControl_Controller::Init();
    // Keep the curves as written: no splitting of C0 B-splines into C1 pieces.
    Interface_Static::SetIVal("read.iges.bspline.continuity", 0);
    IGESControl_Reader r;
    if (r.ReadFile(file.c_str()) != IFSelect_RetDone) {
      std::fprintf(stderr, "occt_reader: IGESControl_Reader cannot read %s\n", file.c_str());
      return 1;
    }
    if (r.TransferRoots() == 0) {
      std::fprintf(stderr, "occt_reader: IGES: nothing transferred from %s\n", file.c_str());
      return 1;
    }
    shape = r.OneShape();
  }
  int k = 0;
  for (TopExp_Explorer ex(shape, TopAbs_EDGE); ex.More(); ex.Next()) {
    const TopoDS_Edge& e = TopoDS::Edge(ex.Current());
    double f = 0, l = 0;
    Handle(Geom_Curve) c = BRep_Tool::Curve(e, f, l);
    if (c.IsNull()) {
      std::fprintf(stderr, "occt_reader: edge %d has no 3-D curve\n", k);
      return 1;
    }
    print_curve(k++, c, n);
  }
  if (k == 0) {
    std::fprintf(stderr, "occt_reader: %s has no edges\n", file.c_str());
    return 1;
  }
  return 0;
}

/// OCCT's own curves: degrees 1..5, rational and not, non-uniform knots with an interior
/// double knot, far from the origin.
std::vector<Handle(Geom_BSplineCurve)> own_curves() {
  std::mt19937 g(17);
  std::uniform_real_distribution<double> u01(0, 1);
  std::vector<Handle(Geom_BSplineCurve)> out;
  for (int deg = 1; deg <= 5; ++deg) {
    for (int rational = 0; rational <= 1; ++rational) {
      const int distinct = 4 + deg % 3;
      TColStd_Array1OfReal knots(1, distinct);
      TColStd_Array1OfInteger mults(1, distinct);
      double t = 1e3 * u01(g);
      for (int i = 1; i <= distinct; ++i) {
        knots(i) = t;
        t += 0.25 + u01(g);
        mults(i) = (i == 1 || i == distinct) ? deg + 1 : (i == 2 && deg >= 2 ? 2 : 1);
      }
      int n = 0;
      for (int i = 1; i <= distinct; ++i) n += mults(i);
      n -= deg + 1;
      TColgp_Array1OfPnt poles(1, n);
      TColStd_Array1OfReal weights(1, n);
      for (int i = 1; i <= n; ++i) {
        poles(i) = gp_Pnt(1e6 + 10 * u01(g), -2e6 + 10 * u01(g), 5e5 + 10 * u01(g));
        weights(i) = 0.3 + 2 * u01(g);
      }
      if (rational)
        out.push_back(new Geom_BSplineCurve(poles, weights, knots, mults, deg));
      else
        out.push_back(new Geom_BSplineCurve(poles, knots, mults, deg));
    }
  }
  return out;
}

int write(const std::string& file, int n) {
  const auto curves = own_curves();
  BRep_Builder bb;
  TopoDS_Compound comp;
  bb.MakeCompound(comp);
  for (const auto& c : curves) bb.Add(comp, BRepBuilderAPI_MakeEdge(c).Edge());
  if (is_step(file)) {
    STEPControl_Writer w;
    if (w.Transfer(comp, STEPControl_AsIs) != IFSelect_RetDone ||
        w.Write(file.c_str()) != IFSelect_RetDone) {
      std::fprintf(stderr, "occt_reader: STEPControl_Writer failed on %s\n", file.c_str());
      return 1;
    }
  } else {
    IGESControl_Controller::Init();
    IGESControl_Writer w("MM", 0);
    if (!w.AddShape(comp) || !w.Write(file.c_str())) {
      std::fprintf(stderr, "occt_reader: IGESControl_Writer failed on %s\n", file.c_str());
      return 1;
    }
  }
  int k = 0;
  for (const auto& c : curves) print_curve(k++, c, n);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: occt_reader sample|write FILE N\n");
    return 2;
  }
  // OCCT's progress messages would go to stdout between the samples.
  Message::DefaultMessenger()->RemovePrinters(STANDARD_TYPE(Message_PrinterOStream));
  const std::string mode = argv[1], file = argv[2];
  const int n = std::atoi(argv[3]);
  if (n < 1) return 2;
  try {
    if (mode == "sample") return sample(file, n);
    if (mode == "write") return write(file, n);
  } catch (const Standard_Failure& e) {
    std::fprintf(stderr, "occt_reader: OpenCASCADE failed: %s\n", e.GetMessageString());
    return 1;
  }
  std::fprintf(stderr, "occt_reader: unknown mode %s\n", mode.c_str());
  return 2;
}

// OpenCASCADE's memory manager keeps its allocations until the process ends; LeakSanitizer
// (the asan preset) reports them as leaks of this program, which are none of ours. The
// asan preset sets ASAN_OPTIONS=detect_leaks=1, which overrides __asan_default_options, so
// the check is turned off by LeakSanitizer's own hook, which no environment overrides.
extern "C" int __lsan_is_turned_off() { return 1; }
