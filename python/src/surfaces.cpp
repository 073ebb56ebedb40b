// SPDX-License-Identifier: MIT
// Surfaces (surface.hpp, surface_batch.hpp, surface_geometry.hpp, surface_mesh.hpp,
// surface_primitives.hpp, surface_fit.hpp): B-spline and NURBS surfaces built from their
// numbers, evaluated at scattered (u, v) and on grids, their differential geometry, the knot
// operations, tessellation and the mesh writers, the primitives and the constructions from
// curves, interpolation and fitting of grids of points.

#include <pybind11/stl.h>

#include <sstream>

#include "surface.hpp"

namespace splinekit_py {

namespace {

template <class F>
auto visit(const surface& s, F&& f) {
  return std::visit(std::forward<F>(f), s.form);
}

std::size_t rank3(const farray& c, const char* name) {
  if (c.ndim() != 3)
    throw py::value_error(std::string(name) + " must be a 3-D array (nu, nv, dim), got " +
                          std::to_string(c.ndim()) + " dimensions");
  return static_cast<std::size_t>(c.shape(2));
}

surface make_surface(const farray& tu, const farray& tv, const farray& c, int ku, int kv,
                     std::optional<farray> w) {
  if (tu.ndim() != 1 || tv.ndim() != 1) throw py::value_error("knots tu and tv must be 1-D arrays");
  const std::size_t dim = rank3(c, "control points c");
  if (ku < 0 || kv < 0)
    throw sk::invalid_input("degrees ku = " + std::to_string(ku) + ", kv = " + std::to_string(kv) +
                            " must be >= 0");
  auto U = to_vector(tu), V = to_vector(tv), cp = to_vector(c);
  const auto nu = static_cast<std::size_t>(c.shape(0)), nv = static_cast<std::size_t>(c.shape(1));
  std::optional<std::vector<real>> wv;
  if (w) {
    if (w->ndim() != 2 || static_cast<std::size_t>(w->shape(0)) != nu ||
        static_cast<std::size_t>(w->shape(1)) != nv)
      throw sk::invalid_input("weights must have the net's shape (" + std::to_string(nu) + ", " +
                              std::to_string(nv) + ")");
    wv = to_vector(*w);
  }
  py::gil_scoped_release unlock;
  sk::knot_vector<real> ku_(std::move(U), ku), kv_(std::move(V), kv);
  if (ku_.count() != nu || kv_.count() != nv)
    throw sk::invalid_input(std::to_string(ku_.size()) + " knots of degree " + std::to_string(ku) +
                            " along u and " + std::to_string(kv_.size()) + " of degree " +
                            std::to_string(kv) + " along v fit a " + std::to_string(ku_.count()) +
                            " x " + std::to_string(kv_.count()) + " net, but c is " +
                            std::to_string(nu) + " x " + std::to_string(nv));
  if (wv)
    return surface{nsurface_t(std::move(ku_), std::move(kv_), std::move(cp), std::move(*wv), dim)};
  return surface{bsurface_t(std::move(ku_), std::move(kv_), std::move(cp), dim)};
}

// uv: an (n, 2) array of (u, v) pairs.
std::span<const real> pairs_of(const farray& uv) {
  if (uv.ndim() != 2 || uv.shape(1) != 2)
    throw py::value_error("uv must be an (n, 2) array of (u, v) pairs");
  return to_span(uv);
}

py::array_t<real> eval_scattered(const surface& s, const farray& uv, int ku, int kv,
                                 const std::string& policy, unsigned threads) {
  const auto p = pairs_of(uv);
  if (threads == 0) throw py::value_error("threads must be >= 1");
  const std::size_t n = p.size() / 2, d = visit(s, [](const auto&f) { return f.dim(); });
  py::array_t<real> out({n, d});
  const std::span<real> dst(out.mutable_data(), n * d);
  const sk::batch_options o{.policy = boundary_named(policy), .threads = threads};
  py::gil_scoped_release unlock;
  visit(s, [&](const auto& f) { sk::eval_batch(f, p, dst, ku, kv, o); });
  return out;
}

py::array_t<real> eval_on_grid(const surface& s, const farray& us, const farray& vs, int ku, int kv,
                               const std::string& policy, unsigned threads) {
  if (us.ndim() != 1 || vs.ndim() != 1) throw py::value_error("u and v must be 1-D arrays");
  if (threads == 0) throw py::value_error("threads must be >= 1");
  const auto nu = static_cast<std::size_t>(us.size()), nv = static_cast<std::size_t>(vs.size());
  const std::size_t d = visit(s, [](const auto& f) { return f.dim(); });
  py::array_t<real> out({nu, nv, d});
  const std::span<real> dst(out.mutable_data(), nu * nv * d);
  const sk::batch_options o{.policy = boundary_named(policy), .threads = threads};
  py::gil_scoped_release unlock;
  visit(s, [&](const auto& f) { sk::eval_grid(f, to_span(us), to_span(vs), dst, ku, kv, o); });
  return out;
}

// The differential geometry at every pair: "normal" (n, 3), "forms" (n, 6: E F G L M N) or
// "curvature" (n, 13: K, H, k1, k2, d1, d2, normal).
py::array_t<real> differential(const surface& s, const farray& uv, const std::string& what,
                               const std::string& policy) {
  const auto p = pairs_of(uv);
  const std::size_t n = p.size() / 2;
  const std::size_t w = what == "normal" ? 3 : what == "forms" ? 6 : what == "curvature" ? 13 : 0;
  if (w == 0) throw py::value_error("unknown quantity '" + what + "'");
  const auto b = boundary_named(policy);
  py::array_t<real> out({n, w});
  real* o = out.mutable_data();
  py::gil_scoped_release unlock;
  visit(s, [&](const auto& f) {
    for (std::size_t i = 0; i < n; ++i) {
      const real u = p[2 * i], v = p[2 * i + 1];
      real* r = o + i * w;
      if (w == 3) {
        const auto nn = f.normal(u, v, b);
        std::copy(nn.begin(), nn.end(), r);
      } else if (w == 6) {
        const auto ff = f.fundamental_forms(u, v, b);
        const real vals[6] = {ff.E, ff.F, ff.G, ff.L, ff.M, ff.N};
        std::copy(vals, vals + 6, r);
      } else {
        const auto c = f.curvature(u, v, b);
        r[0] = c.gaussian;
        r[1] = c.mean;
        r[2] = c.k1;
        r[3] = c.k2;
        std::copy(c.d1.begin(), c.d1.end(), r + 4);
        std::copy(c.d2.begin(), c.d2.end(), r + 7);
        std::copy(c.normal.begin(), c.normal.end(), r + 10);
      }
    }
  });
  return out;
}

// A surface operation that gives one surface, run without the GIL.
template <class F>
surface map_surface(const surface& s, F&& f) {
  py::gil_scoped_release unlock;
  return visit(s, [&](const auto& x) { return surface{f(x)}; });
}
template <class F>
py::tuple split_surface(const surface& s, F&& f) {
  std::optional<surface> a, b;
  {
    py::gil_scoped_release unlock;
    visit(s, [&](const auto& x) {
      auto [l, r] = f(x);
      a.emplace(surface{std::move(l)});
      b.emplace(surface{std::move(r)});
    });
  }
  return py::make_tuple(*a, *b);
}
template <class F>
curve iso_curve(const surface& s, F&& f) {
  py::gil_scoped_release unlock;
  return visit(s, [&](const auto& x) { return curve(form_t(f(x))); });
}

py::tuple closest(const surface& s, const farray& q, int samples) {
  const std::size_t d = visit(s, [](const auto& f) { return f.dim(); });
  if (columns_of(q, "query points") != d)
    throw sk::invalid_input("query points have " + std::to_string(q.shape(1)) +
                            " coordinates; the surface has " + std::to_string(d));
  const auto m = static_cast<std::size_t>(q.shape(0));
  std::vector<sk::surface_hit<real>> hits;
  {
    py::gil_scoped_release unlock;
    visit(s, [&](const auto& f) {
      for (std::size_t i = 0; i < m; ++i)
        hits.push_back(sk::closest_point(f, to_span(q).subspan(i * d, d), samples));
    });
  }
  py::array_t<real> uv({m, std::size_t{2}}), pts({m, d}), dist(static_cast<py::ssize_t>(m));
  for (std::size_t i = 0; i < m; ++i) {
    uv.mutable_data()[2 * i] = hits[i].u;
    uv.mutable_data()[2 * i + 1] = hits[i].v;
    std::copy(hits[i].point.begin(), hits[i].point.end(), pts.mutable_data() + i * d);
    dist.mutable_data()[i] = hits[i].distance;
  }
  return py::make_tuple(uv, pts, dist);
}

py::tuple line_hits(const surface& s, const std::array<real, 3>& origin,
                    const std::array<real, 3>& direction) {
  std::vector<sk::surface_hit<real>> hits;
  {
    py::gil_scoped_release unlock;
    hits = visit(s, [&](const auto& f) { return sk::intersect_line(f, origin, direction); });
  }
  const std::size_t n = hits.size();
  py::array_t<real> uv({n, std::size_t{2}}), pts({n, std::size_t{3}}),
      t(static_cast<py::ssize_t>(n));
  for (std::size_t i = 0; i < n; ++i) {
    uv.mutable_data()[2 * i] = hits[i].u;
    uv.mutable_data()[2 * i + 1] = hits[i].v;
    std::copy(hits[i].point.begin(), hits[i].point.end(), pts.mutable_data() + i * 3);
    t.mutable_data()[i] = hits[i].t;
  }
  return py::make_tuple(uv, pts, t);
}

py::list plane_cuts(const surface& s, const std::array<real, 3>& point,
                    const std::array<real, 3>& normal, real tolerance) {
  std::vector<sk::surface_polyline<real>> lines;
  {
    py::gil_scoped_release unlock;
    lines =
        visit(s, [&](const auto& f) { return sk::intersect_plane(f, point, normal, tolerance); });
  }
  py::list out;
  for (const auto& l : lines) {
    const std::size_t n = l.points.size();
    py::array_t<real> uv({n, std::size_t{2}}), pts({n, std::size_t{3}});
    for (std::size_t i = 0; i < n; ++i) {
      std::copy(l.parameters[i].begin(), l.parameters[i].end(), uv.mutable_data() + 2 * i);
      std::copy(l.points[i].begin(), l.points[i].end(), pts.mutable_data() + 3 * i);
    }
    out.append(py::make_tuple(uv, pts, l.closed));
  }
  return out;
}

template <class T, std::size_t N>
py::array_t<T> rows_of(const std::vector<std::array<T, N>>& v) {
  py::array_t<T> a({v.size(), N});
  for (std::size_t i = 0; i < v.size(); ++i)
    std::copy(v[i].begin(), v[i].end(), a.mutable_data() + i * N);
  return a;
}

// (vertices (n, 3), triangles (m, 3) uint32, normals (n, 3) or (0, 3), parameters (n, 2)).
py::tuple tessellate(const surface& s, real tolerance, bool normals, bool weld,
                     std::size_t max_vertices) {
  sk::triangle_mesh<real> mesh;
  {
    py::gil_scoped_release unlock;
    const sk::tessellation_options o{
        .normals = normals, .weld = weld, .max_vertices = max_vertices};
    mesh = visit(s, [&](const auto& f) { return sk::tessellate(f, tolerance, o); });
  }
  return py::make_tuple(rows_of(mesh.vertices), rows_of(mesh.triangles), rows_of(mesh.normals),
                        rows_of(mesh.parameters));
}

// The mesh file ("obj", "stl" or "ply") of vertices (n, 3), triangles (m, 3) and optional
// normals (n, 3), as bytes.
py::bytes mesh_file(const std::string& format, const farray& vertices,
                    const py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>& tri,
                    std::optional<farray> normals) {
  if (columns_of(vertices, "vertices") != 3) throw py::value_error("vertices must be (n, 3)");
  if (tri.ndim() != 2 || tri.shape(1) != 3) throw py::value_error("triangles must be (m, 3)");
  sk::triangle_mesh<real> mesh;
  const auto nv = static_cast<std::size_t>(vertices.shape(0));
  for (std::size_t i = 0; i < nv; ++i)
    mesh.vertices.push_back(
        {vertices.data()[3 * i], vertices.data()[3 * i + 1], vertices.data()[3 * i + 2]});
  if (normals && normals->size() > 0) {
    if (normals->ndim() != 2 || static_cast<std::size_t>(normals->shape(0)) != nv ||
        normals->shape(1) != 3)
      throw py::value_error("normals must be (n, 3), one per vertex");
    for (std::size_t i = 0; i < nv; ++i)
      mesh.normals.push_back(
          {normals->data()[3 * i], normals->data()[3 * i + 1], normals->data()[3 * i + 2]});
  }
  for (py::ssize_t i = 0; i < tri.shape(0); ++i) {
    std::array<std::uint32_t, 3> t{};
    for (int k = 0; k < 3; ++k) {
      const std::int64_t x = tri.data()[3 * i + k];
      if (x < 0 || static_cast<std::size_t>(x) >= nv)
        throw sk::invalid_input("triangles[" + std::to_string(i) + "][" + std::to_string(k) +
                                "] = " + std::to_string(x) + " is not a vertex index (0.." +
                                std::to_string(nv) + ")");
      t[static_cast<std::size_t>(k)] = static_cast<std::uint32_t>(x);
    }
    mesh.triangles.push_back(t);
  }
  std::ostringstream os(std::ios::binary);
  if (format == "obj")
    sk::write_obj(os, mesh);
  else if (format == "stl")
    sk::write_stl(os, mesh);
  else if (format == "ply")
    sk::write_ply(os, mesh);
  else
    throw py::value_error("unknown mesh format '" + format + "' (obj, stl or ply)");
  return py::bytes(os.str());
}

// A curve of the package as a NURBS curve (what the constructions take).
nurbs_t nurbs_of(const curve& c) {
  return std::visit([](const auto& f) { return sk::detail::as_nurbs(f); }, c.form());
}

sk::surface_frame<real> frame_of(const std::array<real, 3>& center, const std::array<real, 3>& axis,
                                 const std::array<real, 3>& reference) {
  return {center, axis, reference};
}

sk::parameterization parameterization_named(const std::string& kind) {
  if (kind == "uniform") return sk::parameterization::uniform;
  if (kind == "chord_length" || kind == "chord") return sk::parameterization::chord_length;
  if (kind == "centripetal") return sk::parameterization::centripetal;
  throw py::value_error("parameterization = '" + kind +
                        "': expected 'uniform', 'chord_length' or 'centripetal'");
}

// points: (rows, cols, dim).
struct grid_points {
  std::span<const real> flat;
  std::size_t rows, cols, dim;
};
grid_points grid_of(const farray& points) {
  const std::size_t d = rank3(points, "points");
  return {to_span(points), static_cast<std::size_t>(points.shape(0)),
          static_cast<std::size_t>(points.shape(1)), d};
}

surface interpolate(const farray& points, int ku, int kv, const std::string& kind,
                    std::optional<farray> u, std::optional<farray> v) {
  const auto g = grid_of(points);
  const auto pk = parameterization_named(kind);
  if (u.has_value() != v.has_value()) throw py::value_error("give both u and v, or neither");
  py::gil_scoped_release unlock;
  if (u)
    return surface{sk::interpolate_surface<real>(g.flat, g.rows, g.cols, g.dim, to_span(*u),
                                                 to_span(*v), ku, kv)};
  return surface{sk::interpolate_surface<real>(g.flat, g.rows, g.cols, g.dim, ku, kv, pk)};
}

surface fit(const farray& points, std::size_t count_u, std::size_t count_v, int ku, int kv,
            const std::string& kind, std::optional<farray> wu, std::optional<farray> wv) {
  const auto g = grid_of(points);
  const auto pk = parameterization_named(kind);
  const std::span<const real> a = wu ? to_span(*wu) : std::span<const real>{};
  const std::span<const real> b = wv ? to_span(*wv) : std::span<const real>{};
  py::gil_scoped_release unlock;
  return surface{
      sk::fit_surface<real>(g.flat, g.rows, g.cols, g.dim, count_u, count_v, ku, kv, pk, a, b)};
}

py::tuple parameters(const farray& points, const std::string& kind) {
  const auto g = grid_of(points);
  const auto uv =
      sk::surface_parameters<real>(g.flat, g.rows, g.cols, g.dim, parameterization_named(kind));
  return py::make_tuple(to_array(uv.u), to_array(uv.v));
}

}  // namespace

void bind_surfaces(py::module_& m) {
  using V3 = std::array<real, 3>;
  py::class_<surface>(m, "Surface", "A B-spline or NURBS surface (internal; use BSplineSurface).")
      .def_static("from_net", &make_surface, py::arg("tu"), py::arg("tv"), py::arg("c"),
                  py::arg("ku"), py::arg("kv"), py::arg("weights") = py::none())
      .def_property_readonly(
          "kind",
          [](const surface& s) { return std::string(s.form.index() == 0 ? "bspline" : "nurbs"); })
      .def_property_readonly(
          "dim", [](const surface& s) { return visit(s, [](const auto& f) { return f.dim(); }); })
      .def_property_readonly(
          "degree_u",
          [](const surface& s) { return visit(s, [](const auto& f) { return f.degree_u(); }); })
      .def_property_readonly(
          "degree_v",
          [](const surface& s) { return visit(s, [](const auto& f) { return f.degree_v(); }); })
      .def_property_readonly("domain_u",
                             [](const surface& s) {
                               const auto d = visit(s, [](const auto& f) { return f.domain_u(); });
                               return py::make_tuple(d.lo, d.hi);
                             })
      .def_property_readonly("domain_v",
                             [](const surface& s) {
                               const auto d = visit(s, [](const auto& f) { return f.domain_v(); });
                               return py::make_tuple(d.lo, d.hi);
                             })
      .def("knots_u",
           [](const surface& s) {
             return visit(s, [](const auto& f) { return to_array(f.knots_u().values()); });
           })
      .def("knots_v",
           [](const surface& s) {
             return visit(s, [](const auto& f) { return to_array(f.knots_v().values()); });
           })
      .def("control_points",
           [](const surface& s) {
             return visit(s, [](const auto& f) {
               return shaped(f.control_points(), {static_cast<py::ssize_t>(f.size_u()),
                                                  static_cast<py::ssize_t>(f.size_v()),
                                                  static_cast<py::ssize_t>(f.dim())});
             });
           })
      .def("weights",
           [](const surface& s) -> py::object {
             const auto* n = std::get_if<nsurface_t>(&s.form);
             if (!n) return py::none();
             return shaped(n->weights(), {static_cast<py::ssize_t>(n->size_u()),
                                          static_cast<py::ssize_t>(n->size_v())});
           })
      .def("eval", &eval_scattered, py::arg("uv"), py::arg("ku") = 0, py::arg("kv") = 0,
           py::arg("policy") = "raise", py::arg("threads") = 1u)
      .def("grid", &eval_on_grid, py::arg("u"), py::arg("v"), py::arg("ku") = 0, py::arg("kv") = 0,
           py::arg("policy") = "raise", py::arg("threads") = 1u)
      .def("differential", &differential, py::arg("uv"), py::arg("what"),
           py::arg("policy") = "raise")
      .def("insert_knot_u",
           [](const surface& s, real u, std::size_t times) {
             return map_surface(s, [&](const auto& f) { return f.insert_knot_u(u, times); });
           })
      .def("insert_knot_v",
           [](const surface& s, real v, std::size_t times) {
             return map_surface(s, [&](const auto& f) { return f.insert_knot_v(v, times); });
           })
      .def("refine_u",
           [](const surface& s, const farray& k) {
             auto kk = to_vector(k);
             return map_surface(s, [&](const auto& f) { return f.refine_u(kk); });
           })
      .def("refine_v",
           [](const surface& s, const farray& k) {
             auto kk = to_vector(k);
             return map_surface(s, [&](const auto& f) { return f.refine_v(kk); });
           })
      .def("elevate_u",
           [](const surface& s, std::size_t times) {
             return map_surface(s, [&](const auto& f) { return f.elevate_u(times); });
           })
      .def("elevate_v",
           [](const surface& s, std::size_t times) {
             return map_surface(s, [&](const auto& f) { return f.elevate_v(times); });
           })
      .def("split_u",
           [](const surface& s, real u) {
             return split_surface(s, [&](const auto& f) { return f.split_u(u); });
           })
      .def("split_v",
           [](const surface& s, real v) {
             return split_surface(s, [&](const auto& f) { return f.split_v(v); });
           })
      .def("iso_u",
           [](const surface& s, real u, const std::string& policy) {
             const auto b = boundary_named(policy);
             return iso_curve(s, [&](const auto& f) { return f.iso_u(u, b); });
           })
      .def("iso_v",
           [](const surface& s, real v, const std::string& policy) {
             const auto b = boundary_named(policy);
             return iso_curve(s, [&](const auto& f) { return f.iso_v(v, b); });
           })
      .def("bezier_patches",
           [](const surface& s) {
             std::vector<surface> out;
             py::gil_scoped_release unlock;
             visit(s, [&](const auto& f) {
               for (auto& p : f.bezier_patches()) out.push_back(surface{std::move(p)});
             });
             return out;
           })
      .def("closest_point", &closest, py::arg("points"), py::arg("samples") = 8)
      .def("intersect_line", &line_hits, py::arg("origin"), py::arg("direction"))
      .def("intersect_plane", &plane_cuts, py::arg("point"), py::arg("normal"),
           py::arg("tolerance"))
      .def("tessellate", &tessellate, py::arg("tolerance"), py::arg("normals") = true,
           py::arg("weld") = true, py::arg("max_vertices") = std::size_t{4'000'000});

  m.def("mesh_file", &mesh_file, py::arg("format"), py::arg("vertices"), py::arg("triangles"),
        py::arg("normals") = py::none());

  // Primitives and constructions (surface_primitives.hpp): NURBS surfaces in 3-D.
  m.def("plane_surface", [](const V3& o, const V3& eu, const V3& ev) {
    return surface{sk::plane_surface<real>(o, eu, ev)};
  });
  m.def("cylinder_surface", [](real r, real h, const V3& c, const V3& a, const V3& x, real angle) {
    return surface{sk::cylinder_surface<real>(r, h, frame_of(c, a, x), angle)};
  });
  m.def("cone_surface",
        [](real r, real h, const V3& c, const V3& a, const V3& x, real angle, real top) {
          return surface{sk::cone_surface<real>(r, h, frame_of(c, a, x), angle, top)};
        });
  m.def("sphere_surface", [](real r, const V3& c, const V3& a, const V3& x, real angle) {
    return surface{sk::sphere_surface<real>(r, frame_of(c, a, x), angle)};
  });
  m.def("torus_surface", [](real R, real r, const V3& c, const V3& a, const V3& x, real angle) {
    return surface{sk::torus_surface<real>(R, r, frame_of(c, a, x), angle)};
  });
  m.def("revolve", [](const curve& profile, const V3& p, const V3& a, real angle) {
    const auto n = nurbs_of(profile);
    py::gil_scoped_release unlock;
    return surface{sk::revolve<real>(n, p, a, angle)};
  });
  m.def("extrude",
        [](const curve& c, const V3& d) { return surface{sk::extrude<real>(nurbs_of(c), d)}; });
  m.def("ruled_surface", [](const curve& a, const curve& b) {
    return surface{sk::ruled_surface<real>(nurbs_of(a), nurbs_of(b))};
  });
  m.def("loft", [](const std::vector<curve>& sections, int degree_v, const std::string& kind) {
    std::vector<nurbs_t> s;
    for (const auto& c : sections) s.push_back(nurbs_of(c));
    const auto pk = parameterization_named(kind);
    std::vector<real> params;
    std::optional<surface> out;
    {
      py::gil_scoped_release unlock;
      out.emplace(surface{sk::loft<real>(s, degree_v, pk, &params)});
    }
    return py::make_tuple(*out, to_array(params));
  });

  // Grids of points (surface_fit.hpp).
  m.def("interpolate_surface", &interpolate, py::arg("points"), py::arg("ku"), py::arg("kv"),
        py::arg("parameterization"), py::arg("u") = py::none(), py::arg("v") = py::none());
  m.def("fit_surface", &fit, py::arg("points"), py::arg("count_u"), py::arg("count_v"),
        py::arg("ku"), py::arg("kv"), py::arg("parameterization"),
        py::arg("weights_u") = py::none(), py::arg("weights_v") = py::none());
  m.def("surface_parameters", &parameters, py::arg("points"), py::arg("parameterization"));
}

}  // namespace splinekit_py
