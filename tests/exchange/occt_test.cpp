// SPDX-License-Identifier: MIT
// splinekit's STEP and IGES files read by OpenCASCADE (an independent implementation of both
// standards), and OpenCASCADE's own files read by both: the curves agree at 65 parameters
// each to 1e-12 of the coordinates' magnitude. The curves: degrees 1..5, 2-D and 3-D,
// B-spline and NURBS, non-uniform knots with double knots, offsets up to 3e7 from the origin.
// occt_reader (tests/exchange/occt_reader.cpp) does OpenCASCADE's side.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <splinekit/exchange.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "exchange_curves.hpp"

#ifndef SPLINEKIT_OCCT_READER
#error "SPLINEKIT_OCCT_READER (the path of occt_reader) must be defined"
#endif

namespace {

using splinekit::exchange_curve;

constexpr int samples = 64;

struct occt_curve {
  int degree = 0;
  bool rational = false;
  double lo = 0, hi = 0;
  std::vector<std::array<double, 4>> points;  // u, x, y, z
};

std::vector<occt_curve> run_reader(const std::string& mode, const std::string& file) {
  const std::string cmd = std::string("'") + SPLINEKIT_OCCT_READER + "' " + mode + " '" + file +
                          "' " + std::to_string(samples);
  FILE* p = popen(cmd.c_str(), "r");
  EXPECT_NE(p, nullptr) << cmd;
  if (p == nullptr) return {};
  std::string out;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p) != nullptr) out += buf;
  const int rc = pclose(p);
  EXPECT_EQ(rc, 0) << cmd << "\n" << out;
  std::vector<occt_curve> curves;
  std::istringstream in(out);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("curve ", 0) == 0) {
      occt_curve c;
      int k = 0, r = 0;
      EXPECT_EQ(std::sscanf(line.c_str(), "curve %d degree %d rational %d domain %lf %lf", &k,
                            &c.degree, &r, &c.lo, &c.hi),
                5)
          << line;
      c.rational = r == 1;
      curves.push_back(c);
    } else if (!curves.empty()) {
      std::array<double, 4> q{};
      if (std::sscanf(line.c_str(), "%lf %lf %lf %lf", &q[0], &q[1], &q[2], &q[3]) == 4)
        curves.back().points.push_back(q);
    }
  }
  return curves;
}

std::string temp_file(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("splinekit_occt_" + std::to_string(static_cast<long>(getpid())));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

/// The scale the evaluation rounds at: the largest coordinate magnitude (a curve 1e6 from
/// the origin has ulps of 1.2e-10 whatever its extent) or the extent, whichever is larger.
double magnitude(const exchange_curve& c) {
  double m = 0, lo = 1e300, hi = -1e300;
  for (const double x : c.control_points) {
    m = std::max(m, std::abs(x));
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  return std::max(m, hi - lo);
}

double worst_seen = 0;  // the largest difference / magnitude of a test, printed at its end

template <class Form>
double worst_relative(const exchange_curve& ours, const occt_curve& theirs, const Form& form) {
  double w = 0;
  for (const auto& q : theirs.points) {
    const auto p =
        std::visit([&](const auto& f) { return f(q[0], splinekit::boundary::clamp); }, form);
    for (std::size_t d = 0; d < 3; ++d)
      w = std::max(w, std::abs(q[1 + d] - (d < ours.dim ? p[d] : 0.0)) / magnitude(ours));
  }
  return w;
}

void report(const std::string& what) {
  std::cout << "[ measure  ] " << what
            << ": largest |OCCT - splinekit| / magnitude = " << worst_seen << "\n";
  worst_seen = 0;
}

void expect_agree(const exchange_curve& ours, const occt_curve& theirs, const std::string& what) {
  EXPECT_EQ(theirs.degree, ours.degree) << what;
  const auto form = splinekit::to_form(ours);
  const auto dom = std::visit([](const auto& f) { return f.domain(); }, form);
  EXPECT_EQ(theirs.lo, dom.lo) << what;  // both files carry the knots to the last bit
  EXPECT_EQ(theirs.hi, dom.hi) << what;
  ASSERT_EQ(theirs.points.size(), static_cast<std::size_t>(samples + 1)) << what;
  // 1e-12 of the magnitude: both sides evaluate with a few ulps of rounding (de Boor here,
  // OCCT's own algorithm there); 1e-12 is ~4500 ulps, still far below any knot or weight
  // convention error (those move points by the curve's size).
  const double tol = 1e-12 * magnitude(ours);
  worst_seen = std::max(worst_seen, worst_relative(ours, theirs, form));
  for (const auto& q : theirs.points) {
    const auto p =
        std::visit([&](const auto& f) { return f(q[0], splinekit::boundary::clamp); }, form);
    for (std::size_t d = 0; d < 3; ++d) {
      const double mine = d < ours.dim ? p[d] : 0.0;
      EXPECT_NEAR(q[1 + d], mine, tol) << what << " at u = " << q[0] << ", coordinate " << d;
    }
  }
}

std::vector<exchange_curve> test_curves() {
  // 24 curves: every degree 1..5 in 2-D and 3-D, polynomial and rational (random_curves
  // cycles through them), two seeds.
  auto a = splinekit_test::random_curves(101, 12, true);
  const auto b = splinekit_test::random_curves(202, 12, true);
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

void occt_reads(const std::string& file, const std::string& text) {
  const auto curves = test_curves();
  std::ofstream(file) << text;
  const auto theirs = run_reader("sample", file);
  ASSERT_EQ(theirs.size(), curves.size()) << file;
  bool degrees[6] = {};
  for (std::size_t k = 0; k < curves.size(); ++k) {
    degrees[curves[k].degree] = true;
    expect_agree(curves[k], theirs[k], file + " curve " + std::to_string(k));
    EXPECT_EQ(theirs[k].rational, curves[k].rational()) << k;
  }
  for (int p = 1; p <= 5; ++p) EXPECT_TRUE(degrees[p]) << "no curve of degree " << p;
  report(file);
}

TEST(exchange_occt, opencascade_reads_our_step_file) {
  const auto curves = test_curves();
  occt_reads(temp_file("ours.stp"), splinekit::write_step(curves));
}

TEST(exchange_occt, opencascade_reads_our_iges_file) {
  const auto curves = test_curves();
  occt_reads(temp_file("ours.igs"), splinekit::write_iges(curves));
}

/// OCCT writes its own curves (degrees 1..5, polynomial and rational, far from the origin);
/// OCCT and splinekit read that file. OCCT prints 13 significant digits into its files, so
/// the curves in the file are not the ones it built to 1e-12: compare the two readers.
void we_read(const std::string& file, bool step) {
  ASSERT_EQ(run_reader("write", file).size(), 10U);
  const auto theirs = run_reader("sample", file);
  ASSERT_EQ(theirs.size(), 10U);
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  const auto ours = step ? splinekit::read_step(ss.str()) : splinekit::read_iges(ss.str());
  ASSERT_EQ(ours.size(), theirs.size());
  for (std::size_t k = 0; k < ours.size(); ++k) {
    expect_agree(ours[k], theirs[k], file + " curve " + std::to_string(k));
    EXPECT_EQ(ours[k].rational(), theirs[k].rational) << k;
  }
  report(file);
}

TEST(exchange_occt, we_read_opencascades_step_file) { we_read(temp_file("occt.stp"), true); }

TEST(exchange_occt, we_read_opencascades_iges_file) { we_read(temp_file("occt.igs"), false); }

}  // namespace
