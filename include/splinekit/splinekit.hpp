// SPDX-License-Identifier: MIT
#pragma once
// The umbrella header: everything public in splinekit.

// basics
#include <splinekit/error.hpp>
#include <splinekit/interval.hpp>
#include <splinekit/isa.hpp>
#include <splinekit/knots.hpp>
#include <splinekit/memory.hpp>
#include <splinekit/point.hpp>
#include <splinekit/rational.hpp>
#include <splinekit/scalar.hpp>
#include <splinekit/version.hpp>

// forms
#include <splinekit/basis.hpp>
#include <splinekit/bezier.hpp>
#include <splinekit/bezier_piece.hpp>
#include <splinekit/bspline.hpp>
#include <splinekit/nurbs.hpp>
#include <splinekit/ppoly.hpp>
#include <splinekit/surface.hpp>
#include <splinekit/surface_batch.hpp>
#include <splinekit/surface_geometry.hpp>
#include <splinekit/surface_mesh.hpp>
#include <splinekit/surface_primitives.hpp>
#include <splinekit/uniform_cubic_spline.hpp>

// constructors and conversions
#include <splinekit/cardinal.hpp>
#include <splinekit/catmull_rom.hpp>
#include <splinekit/conics.hpp>
#include <splinekit/convert.hpp>
#include <splinekit/cubic_spline.hpp>
#include <splinekit/fit.hpp>
#include <splinekit/fit_auto.hpp>
#include <splinekit/grid_spline.hpp>
#include <splinekit/hermite.hpp>
#include <splinekit/interpolate.hpp>
#include <splinekit/kochanek_bartels.hpp>
#include <splinekit/monotone.hpp>
#include <splinekit/periodic.hpp>
#include <splinekit/segment.hpp>
#include <splinekit/smoothing.hpp>
#include <splinekit/surface_fit.hpp>

// geometry
#include <splinekit/arc_length.hpp>
#include <splinekit/bounds.hpp>
#include <splinekit/calculus.hpp>
#include <splinekit/curve_edit.hpp>
#include <splinekit/curve_form.hpp>
#include <splinekit/exchange.hpp>
#include <splinekit/flatten.hpp>
#include <splinekit/frames.hpp>
#include <splinekit/intersect.hpp>
#include <splinekit/offset.hpp>
#include <splinekit/project.hpp>
#include <splinekit/reparam.hpp>

// animation: quaternions, rotation splines, glTF samplers
#include <splinekit/gltf.hpp>
#include <splinekit/quaternion.hpp>
#include <splinekit/rotation.hpp>

// fast evaluation
#include <splinekit/batch.hpp>
