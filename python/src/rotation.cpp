// SPDX-License-Identifier: MIT
// Rotations (rotation.hpp, quaternion.hpp) and glTF animation samplers (gltf.hpp): rotation
// splines evaluated on arrays of times, quaternion helpers, the camera rig from
// rotation-minimizing frames, and the sampler <-> form conversions the Python glTF file layer
// (splinekit/_gltf.py) stands on. Quaternions cross the boundary as (n, 4) arrays (w, x, y, z).

#include <pybind11/stl.h>

#include "curve.hpp"

namespace splinekit_py {

namespace {

using rspline = sk::rotation_spline<real>;
using quat = sk::quaternion<real>;
using farray32 = py::array_t<float, py::array::c_style | py::array::forcecast>;

// 0 raise, 1 clamp, 2 extrapolate, 3 periodic (the codes the Python layer passes)
sk::boundary boundary_of(int p) {
  constexpr sk::boundary all[] = {sk::boundary::error, sk::boundary::clamp,
                                  sk::boundary::extrapolate, sk::boundary::periodic};
  if (p < 0 || p > 3) throw py::value_error("boundary code must be 0..3, got " + std::to_string(p));
  return all[p];
}

sk::rotation_frame frame_of(const std::string& f) {
  if (f == "world") return sk::rotation_frame::world;
  if (f == "body") return sk::rotation_frame::body;
  throw sk::invalid_input("frame = '" + f + "': expected 'world' or 'body'");
}

// The quaternions of an (n, 4) array.
std::vector<quat> quats_of(const farray& q, const char* name) {
  if (q.ndim() != 2 || q.shape(1) != 4)
    throw py::value_error(std::string(name) + " must be an (n, 4) array of (w, x, y, z)");
  std::vector<quat> out(static_cast<std::size_t>(q.shape(0)));
  for (std::size_t i = 0; i < out.size(); ++i) {
    const real* p = q.data() + 4 * i;
    out[i] = {p[0], p[1], p[2], p[3]};
  }
  return out;
}

py::array_t<real> quats_array(std::span<const quat> q) {
  py::array_t<real> a({q.size(), std::size_t(4)});
  real* d = a.mutable_data();
  for (std::size_t i = 0; i < q.size(); ++i) {
    d[4 * i] = q[i].w;
    d[4 * i + 1] = q[i].x;
    d[4 * i + 2] = q[i].y;
    d[4 * i + 3] = q[i].z;
  }
  return a;
}

// f(t) -> quaternion (k = 4) or 3-vector (k = 3) at every t, with the GIL released.
template <std::size_t K, class F>
py::array_t<real> map_times(const farray& t, F&& f) {
  const auto n = static_cast<std::size_t>(t.size());
  py::array_t<real> out({n, K});
  real* d = out.mutable_data();
  const real* ts = t.data();
  py::gil_scoped_release unlock;
  for (std::size_t i = 0; i < n; ++i) {
    const auto v = f(ts[i]);
    if constexpr (K == 4) {
      d[4 * i] = v.w;
      d[4 * i + 1] = v.x;
      d[4 * i + 2] = v.y;
      d[4 * i + 3] = v.z;
    } else {
      for (std::size_t j = 0; j < K; ++j) d[K * i + j] = v[j];
    }
  }
  return out;
}

rspline make_rotation(const farray& t, const farray& q, const std::string& method,
                      const farray& tension, const farray& continuity, const farray& bias) {
  if (t.ndim() != 1) throw py::value_error("times must be a 1-D array");
  quats_of(q, "quaternions");  // the shape check
  const auto m = sk::parse_rotation_method(method);
  py::gil_scoped_release unlock;
  return rspline(to_span(t), to_span(q), m, to_span(tension), to_span(continuity), to_span(bias));
}

rspline make_gltf_cubic(const farray& t, const farray& a, const farray& v, const farray& b) {
  for (const farray* x : {&a, &v, &b}) quats_of(*x, "tangents and values");
  return rspline::gltf_cubic(to_span(t), to_span(a), to_span(v), to_span(b));
}

py::array_t<real> slerp_many(const farray& a, const farray& b, const farray& h) {
  const auto qa = quats_of(a, "q0"), qb = quats_of(b, "q1");
  if (qa.size() != qb.size() || static_cast<std::size_t>(h.size()) != qa.size())
    throw py::value_error("q0, q1 and h must have the same number of rows");
  std::vector<quat> out(qa.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = sk::slerp(qa[i], qb[i], h.data()[i]);
  return quats_array(out);
}

// The position curve's rotation-minimizing frames at u as a rotation spline.
rspline rig_from_frames(const curve& c, const farray& u, const std::string& method) {
  const auto m = sk::parse_rotation_method(method);
  py::gil_scoped_release unlock;
  return std::visit(
      [&](const auto& f) { return sk::camera_rig_from_frames(f, to_span(u), m).orientation(); },
      c.form());
}

// --- glTF samplers -----------------------------------------------------------------------------

sk::gltf_interpolation interpolation_of(const std::string& s) {
  if (s == "STEP") return sk::gltf_interpolation::step;
  if (s == "LINEAR") return sk::gltf_interpolation::linear;
  if (s == "CUBICSPLINE") return sk::gltf_interpolation::cubicspline;
  throw sk::invalid_input("interpolation '" + s + "': expected STEP, LINEAR or CUBICSPLINE");
}

sk::gltf_path path_of(const std::string& s) {
  if (s == "translation") return sk::gltf_path::translation;
  if (s == "rotation") return sk::gltf_path::rotation;
  if (s == "scale") return sk::gltf_path::scale;
  if (s == "weights") return sk::gltf_path::weights;
  throw sk::invalid_input("path '" + s + "': expected translation, rotation, scale or weights");
}

sk::gltf_sampler sampler_of(const farray32& input, const farray32& output,
                            const std::string& interpolation, const std::string& path,
                            std::size_t components) {
  sk::gltf_sampler s;
  s.input.assign(input.data(), input.data() + input.size());
  s.output.assign(output.data(), output.data() + output.size());
  s.interpolation = interpolation_of(interpolation);
  s.path = path_of(path);
  s.components = components;
  return s;
}

// A sampler as (curve or rotation spline): translation, scale, weights -> a ppoly curve (the
// Hermite data's ppoly for CUBICSPLINE), rotation -> a rotation spline.
py::object sampler_to_form(const farray32& input, const farray32& output,
                           const std::string& interpolation, const std::string& path,
                           std::size_t components) {
  const auto s = sampler_of(input, output, interpolation, path, components);
  if (s.path == sk::gltf_path::rotation) return py::cast(sk::to_rotation(s));
  auto cv = sk::to_curve(s);
  if (auto* h = std::get_if<sk::hermite_spline<real>>(&cv)) return py::cast(curve(to_ppoly(*h)));
  return py::cast(curve(std::get<ppoly_t>(std::move(cv))));
}

py::tuple written(const sk::gltf_written& w) {
  auto f32 = [](const std::vector<float>& v) {
    py::array_t<float> a(static_cast<py::ssize_t>(v.size()));
    std::copy(v.begin(), v.end(), a.mutable_data());
    return a;
  };
  return py::make_tuple(f32(w.sampler.input), f32(w.sampler.output),
                        sk::to_string(w.sampler.interpolation), w.sampler.components, w.exact,
                        w.max_error);
}

py::tuple curve_to_sampler(const curve& c, const std::string& path, real tolerance) {
  const auto p = path_of(path);
  sk::gltf_written w;
  {
    py::gil_scoped_release unlock;
    w = std::visit([&](const auto& f) { return sk::to_gltf_sampler(f, p, tolerance); }, c.form());
  }
  return written(w);
}

py::tuple rotation_to_sampler(const rspline& r, real tolerance) {
  sk::gltf_written w;
  {
    py::gil_scoped_release unlock;
    w = sk::to_gltf_sampler(r, tolerance);
  }
  return written(w);
}

}  // namespace

void bind_rotation(py::module_& m) {
  py::class_<rspline>(m, "RotationSpline")
      .def(py::init(&make_rotation), py::arg("times"), py::arg("quaternions"), py::arg("method"),
           py::arg("tension"), py::arg("continuity"), py::arg("bias"))
      .def_static("gltf_cubic", &make_gltf_cubic, py::arg("times"), py::arg("in_tangents"),
                  py::arg("values"), py::arg("out_tangents"))
      .def(
          "eval",
          [](const rspline& r, const farray& t, int b) {
            const auto bc = boundary_of(b);
            return map_times<4>(t, [&](real x) { return r(x, bc); });
          },
          py::arg("t"), py::arg("boundary"))
      .def(
          "derivative",
          [](const rspline& r, const farray& t, int k, int b) {
            const auto bc = boundary_of(b);
            if (k < 0 || k > 2)
              throw sk::invalid_input("derivative order nu = " + std::to_string(k) +
                                      " must be 0, 1 or 2");
            return map_times<4>(t, [&](real x) { return r.derivative(x, k, bc); });
          },
          py::arg("t"), py::arg("nu"), py::arg("boundary"))
      .def(
          "angular_velocity",
          [](const rspline& r, const farray& t, const std::string& f, int b) {
            const auto fr = frame_of(f);
            const auto bc = boundary_of(b);
            return map_times<3>(t, [&](real x) { return r.angular_velocity(x, fr, bc); });
          },
          py::arg("t"), py::arg("frame"), py::arg("boundary"))
      .def(
          "angular_acceleration",
          [](const rspline& r, const farray& t, const std::string& f, int b) {
            const auto fr = frame_of(f);
            const auto bc = boundary_of(b);
            return map_times<3>(t, [&](real x) { return r.angular_acceleration(x, fr, bc); });
          },
          py::arg("t"), py::arg("frame"), py::arg("boundary"))
      .def_property_readonly(
          "domain", [](const rspline& r) { return py::make_tuple(r.domain().lo, r.domain().hi); })
      .def_property_readonly(
          "method", [](const rspline& r) { return std::string(sk::to_string(r.method())); })
      .def("times", [](const rspline& r) { return to_array(r.times()); })
      .def("keys", [](const rspline& r) { return quats_array(r.keys()); })
      .def("input_keys", [](const rspline& r) { return quats_array(r.input_keys()); })
      .def("tension", [](const rspline& r) { return to_array(r.tension()); })
      .def("continuity", [](const rspline& r) { return to_array(r.continuity()); })
      .def("bias", [](const rspline& r) { return to_array(r.bias()); })
      .def("in_tangents", [](const rspline& r) { return quats_array(r.in_tangents()); })
      .def("out_tangents", [](const rspline& r) { return quats_array(r.out_tangents()); });

  m.def("quat_slerp", &slerp_many, py::arg("q0"), py::arg("q1"), py::arg("h"));
  m.def(
      "quat_from_axis_angle",
      [](const farray& axis, const farray& angle) {
        if (axis.ndim() != 2 || axis.shape(1) != 3)
          throw py::value_error("axis must be an (n, 3) array");
        if (angle.size() != axis.shape(0))
          throw py::value_error("axis and angle must have the same number of rows");
        std::vector<quat> out(static_cast<std::size_t>(angle.size()));
        for (std::size_t i = 0; i < out.size(); ++i) {
          const real* a = axis.data() + 3 * i;
          out[i] = sk::from_axis_angle(std::array<real, 3>{a[0], a[1], a[2]}, angle.data()[i]);
        }
        return quats_array(out);
      },
      py::arg("axis"), py::arg("angle"));
  m.def(
      "quat_to_matrix",
      [](const farray& q) {
        const auto qs = quats_of(q, "q");
        py::array_t<real> out({qs.size(), std::size_t(3), std::size_t(3)});
        for (std::size_t i = 0; i < qs.size(); ++i) {
          const auto r = sk::to_matrix(qs[i]);
          std::copy(r.begin(), r.end(), out.mutable_data() + 9 * i);
        }
        return out;
      },
      py::arg("q"));
  m.def(
      "quat_from_matrix",
      [](const farray& mats) {
        if (mats.ndim() != 3 || mats.shape(1) != 3 || mats.shape(2) != 3)
          throw py::value_error("matrices must be an (n, 3, 3) array");
        std::vector<quat> out(static_cast<std::size_t>(mats.shape(0)));
        for (std::size_t i = 0; i < out.size(); ++i) {
          std::array<real, 9> r{};
          std::copy(mats.data() + 9 * i, mats.data() + 9 * i + 9, r.begin());
          out[i] = sk::from_matrix(r);
        }
        return quats_array(out);
      },
      py::arg("matrices"));
  m.def("rotation_from_frames", &rig_from_frames, py::arg("curve"), py::arg("u"),
        py::arg("method"));

  m.def("gltf_sampler_to_form", &sampler_to_form, py::arg("input"), py::arg("output"),
        py::arg("interpolation"), py::arg("path"), py::arg("components"));
  m.def("gltf_sampler_of_curve", &curve_to_sampler, py::arg("curve"), py::arg("path"),
        py::arg("tolerance"));
  m.def("gltf_sampler_of_rotation", &rotation_to_sampler, py::arg("rotation"),
        py::arg("tolerance"));
}

}  // namespace splinekit_py
