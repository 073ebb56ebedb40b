// SPDX-License-Identifier: MIT
// OpenCASCADE as an independent implementation of the surface forms: the same random
// B-spline and NURBS surfaces built in both (Geom_BSplineSurface: poles indexed (u, v) like
// splinekit's rows along u; distinct knots with multiplicities), evaluated by both —
// points, first and second partials (D2), normals, Gaussian and mean curvature
// (GeomLProp_SLProps) — to 1e-12 of each quantity's scale (curvatures 1e-9, below); and the
// operations (knot insertion, degree elevation) compared point for point the same way. Built only
// when OpenCASCADE is found (Debian's libocct-modeling-data-dev, scripts/setup.sh). Exit 1 on any
// disagreement, naming it.
#include <GeomLProp_SLProps.hxx>
#include <Geom_BSplineSurface.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColStd_Array2OfReal.hxx>
#include <TColgp_Array2OfPnt.hxx>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <splinekit/splinekit.hpp>
#include <vector>

namespace sk = splinekit;

namespace {

int failures = 0;

void check(double got, double want, double tol, const char* what, int trial) {
  if (!(std::abs(got - want) <= tol)) {
    if (failures < 20)
      std::printf("trial %d: %s: splinekit %.17g, OCCT %.17g (tolerance %.3g)\n", trial, what, got,
                  want, tol);
    ++failures;
  }
}

std::vector<double> random_knots(std::mt19937& g, std::size_t n, int p) {
  std::uniform_real_distribution<double> U(0, 1);
  std::vector<double> inner;
  while (inner.size() < n - static_cast<std::size_t>(p) - 1) {
    const double t = U(g);
    const std::size_t rep = std::min<std::size_t>(
        1 + g() % static_cast<unsigned>(p), n - static_cast<std::size_t>(p) - 1 - inner.size());
    for (std::size_t r = 0; r < rep; ++r) inner.push_back(t);
  }
  std::sort(inner.begin(), inner.end());
  std::vector<double> t(static_cast<std::size_t>(p) + 1, 0.0);
  t.insert(t.end(), inner.begin(), inner.end());
  t.insert(t.end(), static_cast<std::size_t>(p) + 1, 1.0);
  return t;
}

// distinct knots and multiplicities, OCCT's form
void occt_knots(const sk::knot_vector<double>& k, TColStd_Array1OfReal*& values,
                TColStd_Array1OfInteger*& mults) {
  std::vector<double> v;
  std::vector<int> m;
  for (std::size_t i = 0; i < k.size(); ++i) {
    if (!v.empty() && v.back() == k[i]) {
      ++m.back();
    } else {
      v.push_back(k[i]);
      m.push_back(1);
    }
  }
  values = new TColStd_Array1OfReal(1, static_cast<int>(v.size()));
  mults = new TColStd_Array1OfInteger(1, static_cast<int>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i) {
    values->SetValue(static_cast<int>(i) + 1, v[i]);
    mults->SetValue(static_cast<int>(i) + 1, m[i]);
  }
}

template <class S>
Handle(Geom_BSplineSurface) to_occt(const S& s, const std::vector<double>* w) {
  const int nu = static_cast<int>(s.size_u()), nv = static_cast<int>(s.size_v());
  TColgp_Array2OfPnt poles(1, nu, 1, nv);
  TColStd_Array2OfReal weights(1, nu, 1, nv);
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const auto p = s.control_point(static_cast<std::size_t>(i), static_cast<std::size_t>(j));
      poles.SetValue(i + 1, j + 1, gp_Pnt(p[0], p[1], p[2]));
      weights.SetValue(i + 1, j + 1, w ? (*w)[static_cast<std::size_t>(i * nv + j)] : 1.0);
    }
  TColStd_Array1OfReal *ku, *kv;
  TColStd_Array1OfInteger *mu, *mv;
  occt_knots(s.knots_u(), ku, mu);
  occt_knots(s.knots_v(), kv, mv);
  Handle(Geom_BSplineSurface) r =
      w ? new Geom_BSplineSurface(poles, weights, *ku, *kv, *mu, *mv, s.degree_u(), s.degree_v())
        : new Geom_BSplineSurface(poles, *ku, *kv, *mu, *mv, s.degree_u(), s.degree_v());
  delete ku;
  delete kv;
  delete mu;
  delete mv;
  return r;
}

double norm(const gp_Vec& v) { return v.Magnitude(); }

template <class S>
void compare(const S& s, const Handle(Geom_BSplineSurface) & o, std::mt19937& g, int trial,
             double scale, bool geometry) {
  std::uniform_real_distribution<double> T(0, 1);
  for (int k = 0; k < 50; ++k) {
    const double u = T(g), v = T(g);
    gp_Pnt P;
    gp_Vec Du, Dv, Duu, Dvv, Duv;
    o->D2(u, v, P, Du, Dv, Duu, Dvv, Duv);
    const auto p = s(u, v);
    const double tp = 1e-12 * scale;
    check(p[0], P.X(), tp, "x", trial);
    check(p[1], P.Y(), tp, "y", trial);
    check(p[2], P.Z(), tp, "z", trial);
    const std::pair<std::pair<int, int>, const gp_Vec*> ders[] = {
        {{1, 0}, &Du}, {{0, 1}, &Dv}, {{2, 0}, &Duu}, {{0, 2}, &Dvv}, {{1, 1}, &Duv}};
    // a derivative is a difference of terms of size |P| (p / span)^ku (q / span)^kv: both
    // libraries round those, so the tolerance is 1e-12 of the larger of them and the result
    const auto span_width = [](const sk::knot_vector<double>& t, double x) {
      const std::size_t k = t.find_span(x);
      return t[k + 1] - t[k];
    };
    const double wu = s.degree_u() / span_width(s.knots_u(), u);
    const double wv = s.degree_v() / span_width(s.knots_v(), v);
    for (const auto& [kk, d] : ders) {
      const auto q = s.derivative(u, v, kk.first, kk.second);
      const double terms = scale * std::pow(wu, kk.first) * std::pow(wv, kk.second);
      const double td = 1e-12 * std::max({norm(*d), scale, terms});
      check(q[0], d->X(), td, "derivative x", trial);
      check(q[1], d->Y(), td, "derivative y", trial);
      check(q[2], d->Z(), td, "derivative z", trial);
    }
    if (!geometry) continue;
    GeomLProp_SLProps props(o, u, v, 2, 1e-12);
    if (!props.IsNormalDefined() || !props.IsCurvatureDefined()) continue;
    const auto c = s.curvature(u, v);
    const gp_Dir n = props.Normal();
    check(c.normal[0], n.X(), 1e-10, "normal x", trial);
    check(c.normal[1], n.Y(), 1e-10, "normal y", trial);
    check(c.normal[2], n.Z(), 1e-10, "normal z", trial);
    // curvatures: relative to the largest principal curvature (1e-9: the second derivatives'
    // rounding divided by the metric, on random nets with uneven parameterizations)
    const double kscale =
        std::max({std::abs(props.MaxCurvature()), std::abs(props.MinCurvature()), 1e-300});
    check(c.gaussian, props.GaussianCurvature(), 1e-9 * kscale * kscale, "gaussian", trial);
    check(c.mean, props.MeanCurvature(), 1e-9 * kscale, "mean", trial);
    check(c.k1, props.MaxCurvature(), 1e-9 * kscale, "k1", trial);
    check(c.k2, props.MinCurvature(), 1e-9 * kscale, "k2", trial);
  }
}

}  // namespace

int main() {
  std::mt19937 g(1616);
  std::uniform_real_distribution<double> X(-1, 1), W(0.3, 3);
  int compared = 0;
  for (int trial = 0; trial < 100; ++trial) {
    const int p = 1 + static_cast<int>(g() % 4), q = 1 + static_cast<int>(g() % 4);
    const std::size_t nu = static_cast<std::size_t>(p) + 1 + g() % 7;
    const std::size_t nv = static_cast<std::size_t>(q) + 1 + g() % 7;
    const double offset = trial % 4 == 1 ? 1e3 : 0, scale = trial % 4 == 2 ? 1e-3 : 1;
    std::vector<double> cp(nu * nv * 3), w(nu * nv);
    for (auto& x : cp) x = offset + scale * X(g);
    for (auto& x : w) x = W(g);
    const sk::knot_vector<double> ku(random_knots(g, nu, p), p), kv(random_knots(g, nv, q), q);
    const sk::bspline_surface<double> s(ku, kv, cp, 3);
    const sk::nurbs_surface<double> n(ku, kv, cp, w, 3);
    const double size = offset + scale;
    compare(s, to_occt(s, nullptr), g, trial, size, true);
    compare(n, to_occt(n, &w), g, trial, size, true);
    // the operations: insertion and elevation in both libraries, compared point for point
    Handle(Geom_BSplineSurface) o = to_occt(n, &w);
    const double t = 0.5 * (ku[static_cast<std::size_t>(p)] + ku[static_cast<std::size_t>(p) + 1]);
    o->InsertUKnot(t, 1, 0.0, true);
    o->IncreaseDegree(p + 1, q + 1);
    const auto m = n.insert_knot_u(t).elevate_u().elevate_v();
    if (m.size_u() != static_cast<std::size_t>(o->NbUPoles()) ||
        m.size_v() != static_cast<std::size_t>(o->NbVPoles())) {
      std::printf("trial %d: net %zu x %zu, OCCT %d x %d\n", trial, m.size_u(), m.size_v(),
                  o->NbUPoles(), o->NbVPoles());
      ++failures;
    }
    compare(m, o, g, trial, size, false);
    compared += 3;
  }
  std::printf("%d surfaces compared with OpenCASCADE, %d disagreements\n", compared, failures);
  return failures == 0 ? 0 : 1;
}
