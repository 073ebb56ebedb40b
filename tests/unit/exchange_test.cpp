// SPDX-License-Identifier: MIT
// exchange: STEP / IGES / DXF write-read round trips (bit for bit, random curves of degrees
// 1..5, 2-D and 3-D, rational and not, far from the origin and badly scaled), the Part 21
// tokenizer on hand-written files, SVG path data against the closed forms of the SVG
// specification's endpoint-to-centre conversion, and the readers' error messages.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <splinekit/exchange.hpp>
#include <string>
#include <vector>

#include "exchange_curves.hpp"

namespace {

using splinekit::exchange_curve;
using splinekit_test::lifted;
using splinekit_test::random_curves;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

void expect_same(const exchange_curve& a, const exchange_curve& b, const std::string& what) {
  EXPECT_EQ(a.degree, b.degree) << what;
  EXPECT_EQ(a.dim, b.dim) << what;
  EXPECT_EQ(a.knots, b.knots) << what;  // bit for bit: the writers print round-trip digits
  EXPECT_EQ(a.control_points, b.control_points) << what;
  EXPECT_EQ(a.weights, b.weights) << what;
}

TEST(exchange_round_trip, step_iges_dxf_are_bit_for_bit_on_random_curves) {
  for (unsigned seed = 1; seed <= 25; ++seed) {
    const auto curves = random_curves(seed, 12);
    const auto s = splinekit::read_step(splinekit::write_step(curves));
    const auto i = splinekit::read_iges(splinekit::write_iges(curves));
    const auto d = splinekit::read_dxf(splinekit::write_dxf(curves));
    ASSERT_EQ(s.size(), curves.size());
    ASSERT_EQ(i.size(), curves.size());
    ASSERT_EQ(d.size(), curves.size());
    for (std::size_t k = 0; k < curves.size(); ++k) {
      const std::string what = "seed " + std::to_string(seed) + ", curve " + std::to_string(k);
      expect_same(s[k], lifted(curves[k]), "STEP " + what);  // 2-D is written with z = 0
      expect_same(i[k], curves[k], "IGES " + what);
      expect_same(d[k], curves[k], "DXF " + what);
      EXPECT_EQ(s[k].closed, curves[k].closed) << what;
      EXPECT_EQ(i[k].closed, curves[k].closed) << what;
      EXPECT_EQ(d[k].closed, curves[k].closed) << what;
    }
  }
}

TEST(exchange_round_trip, forms_convert_exactly_and_keep_their_values) {
  const splinekit::bspline<double> b(3, {0, 0, 0, 0, 0.3, 0.7, 1, 1, 1, 1},
                                     {0, 0, 1, 2, 2, 3, 3, 1, 4, 0, 5, 2}, 2);
  const auto q = splinekit::nurbs<double>::circle({1e6, -2e6}, 3.5);
  const std::vector<exchange_curve> cs{splinekit::to_exchange(b), splinekit::to_exchange(q)};
  const auto back = splinekit::read_iges(splinekit::write_iges(cs));  // IGES keeps 2-D
  const auto fb = std::get<splinekit::bspline<double>>(splinekit::to_form(back[0]));
  const auto fq = std::get<splinekit::nurbs<double>>(splinekit::to_form(back[1]));
  for (double u = 0; u <= 1; u += 1.0 / 64) {
    EXPECT_EQ(fb(u), b(u));  // the same knots and points: the same bits
    EXPECT_EQ(fq(u), q(u));
  }
}

TEST(exchange_round_trip, names_survive_step_and_iges_labels) {
  auto c = random_curves(7, 1);
  c[0].name = "it's a \\ name";
  EXPECT_EQ(splinekit::read_step(splinekit::write_step(c))[0].name, "it's a \\ name");
  c[0].name = "SPLINE1";
  EXPECT_EQ(splinekit::read_iges(splinekit::write_iges(c))[0].name, "SPLINE1");
  c[0].name = "curves";
  EXPECT_EQ(splinekit::read_dxf(splinekit::write_dxf(c))[0].name, "curves");
}

// --- STEP parser --------------------------------------------------------------------------------

const char* step_head =
    "ISO-10303-21;\nHEADER;/* a comment; with ( and ' */\nFILE_DESCRIPTION(('x'),'2;1');\n"
    "FILE_NAME('a ''quoted'' DATA; name','',(''),(''),'','','');\nFILE_SCHEMA(('X'));\n"
    "ENDSEC;\nDATA;\n";

TEST(exchange_step, tokenizer_reads_comments_escapes_typed_values_and_forward_references) {
  const std::string text = std::string(step_head) +
                           "#10 = B_SPLINE_CURVE_WITH_KNOTS ( 'it''s' , 2 , ( #3 , #1,#2 ) ,\n"
                           "  .UNSPECIFIED. , .F. , .U. , ( 3 , 3 ) , ( 0. , 2.5E0 ) , "
                           ".QUASI_UNIFORM_KNOTS. ) ;\n"
                           "#1=CARTESIAN_POINT('',(1.,2.5E-1,-3.));/* between */\n"
                           "#2 = CARTESIAN_POINT ( $ , ( +4.0 , 5 , 6.E+1 ) ) ;\n"
                           "#3=CARTESIAN_POINT('',(0.,0.,0.));\n"
                           "#4=MEASURE_REPRESENTATION_ITEM('',LENGTH_MEASURE(1.E-7),*);\n"
                           "ENDSEC;\nEND-ISO-10303-21;\n";
  const auto c = splinekit::read_step(text);
  ASSERT_EQ(c.size(), 1U);
  EXPECT_EQ(c[0].name, "it's");
  EXPECT_EQ(c[0].degree, 2);
  EXPECT_EQ(c[0].dim, 3U);
  EXPECT_EQ(c[0].knots, (std::vector<double>{0, 0, 0, 2.5, 2.5, 2.5}));
  EXPECT_EQ(splinekit::write_step(c).find("(0.,0.,0.)") != std::string::npos, true);
  EXPECT_EQ(c[0].control_points, (std::vector<double>{0, 0, 0, 1, 0.25, -3, 4, 5, 60}));
  EXPECT_FALSE(c[0].rational());
}

TEST(exchange_step, reads_the_rational_complex_instance_in_any_record_order) {
  const std::string text =
      std::string(step_head) +
      "#5=(BOUNDED_CURVE() B_SPLINE_CURVE(2,(#1,#2,#3),.CIRCULAR_ARC.,.F.,.F.)\n"
      "B_SPLINE_CURVE_WITH_KNOTS((3,3),(0.,1.),.PIECEWISE_BEZIER_KNOTS.) CURVE()\n"
      "GEOMETRIC_REPRESENTATION_ITEM() RATIONAL_B_SPLINE_CURVE((1.,0.7071067811865476,1.))\n"
      "REPRESENTATION_ITEM('arc'));\n"
      "#1=CARTESIAN_POINT('',(1.,0.));#2=CARTESIAN_POINT('',(1.,1.));"
      "#3=CARTESIAN_POINT('',(0.,1.));\nENDSEC;\nEND-ISO-10303-21;\n";
  const auto c = splinekit::read_step(text);
  ASSERT_EQ(c.size(), 1U);
  EXPECT_EQ(c[0].name, "arc");
  EXPECT_EQ(c[0].dim, 2U);
  EXPECT_EQ(c[0].weights, (std::vector<double>{1, 0.7071067811865476, 1}));
  // The quarter circle: its midpoint at (sqrt(2)/2, sqrt(2)/2) to a few ulps.
  const auto f = std::get<splinekit::nurbs<double>>(splinekit::to_form(c[0]));
  const auto m = f(0.5);
  EXPECT_NEAR(m[0], std::numbers::sqrt2 / 2, 4e-16);  // 2 ulp of 0.7
  EXPECT_NEAR(m[1], std::numbers::sqrt2 / 2, 4e-16);
}

std::string step_with(const std::string& data) {
  return std::string(step_head) + data + "ENDSEC;\nEND-ISO-10303-21;\n";
}

TEST(exchange_step, a_trimmed_curve_of_the_whole_domain_reads_as_its_basis_any_other_does_not) {
  // What OpenCASCADE writes around every edge: TRIMMED_CURVE(name, basis, (PARAMETER_VALUE(a)),
  // (PARAMETER_VALUE(b)), .T., .PARAMETER.).
  const std::string curve =
      "#2=B_SPLINE_CURVE_WITH_KNOTS('',1,(#3,#4),.UNSPECIFIED.,.F.,.F.,(2,2),(0.5,2.),"
      ".UNSPECIFIED.);#3=CARTESIAN_POINT('',(0.,0.,0.));#4=CARTESIAN_POINT('',(1.,0.,0.));\n";
  const auto whole = splinekit::read_step(
      step_with("#1=TRIMMED_CURVE('',#2,(#3,PARAMETER_VALUE(0.5)),(PARAMETER_VALUE(2.)),.T.,"
                ".PARAMETER.);\n" +
                curve));
  ASSERT_EQ(whole.size(), 1U);
  EXPECT_EQ(whole[0].knots, (std::vector<double>{0.5, 0.5, 2, 2}));
  EXPECT_THAT(
      [&] {
        (void)splinekit::read_step(
            step_with("#1=TRIMMED_CURVE('',#2,(PARAMETER_VALUE(0.7)),(PARAMETER_VALUE(2.)),.T.,"
                      ".PARAMETER.);\n" +
                      curve));
      },
      ThrowsMessage<splinekit::invalid_input>(HasSubstr("are read): #1 TRIMMED_CURVE")));
  EXPECT_THAT(
      [&] {
        (void)splinekit::read_step(
            step_with("#1=TRIMMED_CURVE('',#2,(PARAMETER_VALUE(0.5)),(PARAMETER_VALUE(2.)),.F.,"
                      ".PARAMETER.);\n" +
                      curve));
      },
      ThrowsMessage<splinekit::invalid_input>(HasSubstr("#1 TRIMMED_CURVE")));
}

TEST(exchange_step, errors_name_the_line_column_entity_and_unsupported_types) {
  using splinekit::invalid_input;
  using splinekit::read_step;
  EXPECT_THAT([] { (void)read_step("ISO-10303-22;"); },
              ThrowsMessage<invalid_input>(HasSubstr("does not start with ISO-10303-21")));
  EXPECT_THAT([] { (void)read_step(step_with("#1=CARTESIAN_POINT('',(1.,2.);\n")); },
              ThrowsMessage<invalid_input>(HasSubstr("line 8, column 30: expected ',' or ')'")));
  EXPECT_THAT([] { (void)read_step(step_with("#1=CARTESIAN_POINT('abc,(1.,2.));\n")); },
              ThrowsMessage<invalid_input>(HasSubstr("line 8, column 20: unterminated string")));
  EXPECT_THAT(
      [] {
        (void)read_step(step_with(
            "#1=B_SPLINE_CURVE_WITH_KNOTS('',1,(#2,#9),.UNSPECIFIED.,.F.,.F.,(2,2),(0.,1.),"
            ".UNSPECIFIED.);\n#2=CARTESIAN_POINT('',(0.,0.));\n"));
      },
      ThrowsMessage<invalid_input>(
          HasSubstr("#1: control point 1 refers to #9, which is not defined")));
  EXPECT_THAT(
      [] {
        (void)read_step(step_with(
            "#1=B_SPLINE_CURVE_WITH_KNOTS('',1,(#2,#2),.UNSPECIFIED.,.F.,.F.,(2,1),(0.,1.),"
            ".UNSPECIFIED.);\n#2=CARTESIAN_POINT('',(0.,0.));\n"));
      },
      ThrowsMessage<invalid_input>(HasSubstr("#1: 3 knots, but 2 control points")));
  EXPECT_THAT(
      [] {
        (void)read_step(
            step_with("#1=LINE('',#2,#3);#4=CIRCLE('',#5,2.);\n"
                      "#6=B_SPLINE_CURVE_WITH_KNOTS('',1,(#7,#7),.UNSPECIFIED.,.F.,"
                      ".F.,(2,2),(0.,1.),.UNSPECIFIED.);#7=CARTESIAN_POINT('',(0.,0.));"));
      },
      ThrowsMessage<invalid_input>(HasSubstr("are read): #1 LINE, #4 CIRCLE")));
  EXPECT_THAT([] { (void)read_step(step_with("#1=CARTESIAN_POINT('',(0.,0.));\n")); },
              ThrowsMessage<invalid_input>(HasSubstr("no B_SPLINE_CURVE_WITH_KNOTS")));
  EXPECT_THAT([] { (void)read_step(step_with("#1=CARTESIAN_POINT('',(0.,0.));#1=X();")); },
              ThrowsMessage<invalid_input>(HasSubstr("#1 is defined twice")));
  EXPECT_THAT([] { (void)read_step(step_with("#1=CARTESIAN_POINT('',(1.E999,0.));")); },
              ThrowsMessage<invalid_input>(HasSubstr("malformed or non-finite real '1.E999'")));
}

// --- IGES -------------------------------------------------------------------------------------

TEST(exchange_iges, records_are_80_columns_with_sequence_numbers_and_a_matching_terminator) {
  const auto text = splinekit::write_iges(random_curves(3, 4));
  std::size_t s = 0, g = 0, d = 0, p = 0, start = 0;
  while (start < text.size()) {
    const auto e = text.find('\n', start);
    const std::string line = text.substr(start, e - start);
    start = e + 1;
    ASSERT_EQ(line.size(), 80U) << line;
    const char sec = line[72];
    std::size_t* counter = sec == 'S' ? &s : sec == 'G' ? &g : sec == 'D' ? &d : &p;
    if (sec == 'T') {
      EXPECT_EQ(line.substr(0, 32),
                "S      1G      " + std::to_string(g) + "D      " + std::to_string(d) + "P" +
                    std::string(7 - std::to_string(p).size(), ' ') + std::to_string(p));
      continue;
    }
    ++*counter;
    EXPECT_EQ(std::stoul(line.substr(73)), *counter) << line;
  }
  EXPECT_EQ(d, 8U);  // two D lines per entity
}

TEST(exchange_iges, errors_name_the_record_and_list_unsupported_entities) {
  using splinekit::invalid_input;
  using splinekit::read_iges;
  const auto good = splinekit::write_iges(random_curves(3, 2));
  // A line entity (110) in the directory: listed, not skipped.
  std::string with_line = good;
  const auto d1 = with_line.find("     126       1");
  with_line.replace(d1, 8, "     110");
  const auto d2 = with_line.find("     126", d1 + 80);
  with_line.replace(d2, 8, "     110");
  EXPECT_THAT([&] { (void)read_iges(with_line); },
              ThrowsMessage<invalid_input>(
                  HasSubstr("unsupported entities (only entity 126 is read): entity 110 (D 1)")));
  std::string short_line = good;
  short_line.erase(10, 20);
  EXPECT_THAT([&] { (void)read_iges(short_line); },
              ThrowsMessage<invalid_input>(HasSubstr("line 1: 60 columns")));
  std::string bad_pointer = good;
  const auto p1 = bad_pointer.find("P      1");
  bad_pointer.replace(p1 - 8, 8, "       9");
  EXPECT_THAT([&] { (void)read_iges(bad_pointer); },
              ThrowsMessage<invalid_input>(HasSubstr("P record 1 (line ")));
  std::string bad_number = good;
  const auto p2 = bad_number.find("126,");
  bad_number.replace(p2, 6, "126,x,");
  EXPECT_THAT(
      [&] { (void)read_iges(bad_number); },
      ThrowsMessage<invalid_input>(HasSubstr("K (upper index of the control points) = 'x'")));
  EXPECT_THAT([] { (void)read_iges("no\n"); },
              ThrowsMessage<invalid_input>(HasSubstr("line 1: 2 columns")));
}

// --- DXF --------------------------------------------------------------------------------------

TEST(exchange_dxf, errors_name_the_line_and_list_unsupported_entities) {
  using splinekit::invalid_input;
  using splinekit::read_dxf;
  const std::string head = "  0\nSECTION\n  2\nENTITIES\n";
  const std::string tail = "  0\nENDSEC\n  0\nEOF\n";
  EXPECT_THAT([&] { (void)read_dxf(head + "  0\nLINE\n 10\n0\n  0\nCIRCLE\n" + tail); },
              ThrowsMessage<invalid_input>(
                  HasSubstr("unsupported entities (only SPLINE is read): CIRCLE, LINE")));
  EXPECT_THAT(
      [&] { (void)read_dxf(head + "  0\nSPLINE\n 71\n3\n 72\n8\n 73\n0\n 74\n4\n" + tail); },
      ThrowsMessage<invalid_input>(HasSubstr("SPLINE at line 5: a spline given only by 4 "
                                             "fit points is not supported")));
  EXPECT_THAT(
      [&] { (void)read_dxf(head + "  0\nSPLINE\n 71\n1\n 72\n4\n 40\n0\n 40\nzz\n" + tail); },
      ThrowsMessage<invalid_input>(HasSubstr("line 14: group 40 value 'zz'")));
  EXPECT_THAT([&] { (void)read_dxf(head + "abc\nSPLINE\n" + tail); },
              ThrowsMessage<invalid_input>(HasSubstr("line 5: group code 'abc'")));
  EXPECT_THAT([&] { (void)read_dxf(head); },
              ThrowsMessage<invalid_input>(HasSubstr("ENTITIES section has no ENDSEC")));
}

// --- SVG path data ----------------------------------------------------------------------------

std::vector<double> eval(const exchange_curve& c, double u) {
  return std::visit([&](const auto& f) { return f(u); }, splinekit::to_form(c));
}

TEST(exchange_svg, a_full_circle_from_two_arcs_has_radius_error_below_1e_15) {
  const double r = 2.5, cx = -1, cy = 3;
  const auto c = splinekit::read_svg_path("M 1.5 3 A 2.5 2.5 0 1 1 -3.5 3 A 2.5 2.5 0 1 1 1.5 3 Z");
  ASSERT_EQ(c.size(), 1U);
  EXPECT_TRUE(c[0].closed);
  EXPECT_EQ(c[0].degree, 2);
  EXPECT_EQ(c[0].size(), 9U);  // four 90-degree pieces
  const double hi = c[0].knots.back();
  double worst = 0;
  for (int i = 0; i <= 4096; ++i) {
    const auto p = eval(c[0], hi * i / 4096.0);
    worst = std::max(worst, std::abs(std::hypot(p[0] - cx, p[1] - cy) - r) / r);
  }
  EXPECT_LE(worst, 1e-15);  // exact representation; cos(pi/4) and the evaluation round
}

TEST(exchange_svg, arc_centres_follow_the_endpoint_to_centre_conversion) {
  // From (0,0) to (10,0) with r = 5: the centre is the midpoint, a half circle, two pieces;
  // sweep 1 (positive angle, y down: below the x axis in SVG's picture, y < 0 here).
  const auto up = splinekit::read_svg_path("M0,0A5,5,0,0,1,10,0");
  ASSERT_EQ(up[0].size(), 5U);
  EXPECT_NEAR(eval(up[0], 1)[0], 5, 1e-14);  // the middle point (5, -5): 2 ulp of 5
  EXPECT_NEAR(eval(up[0], 1)[1], -5, 1e-14);
  // Radii too small are scaled up (F.6.6): r = 1 becomes 5, the same arc.
  const auto scaled = splinekit::read_svg_path("M0,0A1,1,0,0,1,10,0");
  EXPECT_NEAR(eval(scaled[0], 1)[1], -5, 1e-14);
  // From (0,0) to (6,0) with r = 5: centre (3, 4) for fA != fS, (3, -4) otherwise (F.6.5.2
  // with x1' = -3, y1' = 0: coef = +-sqrt((625 - 225) / 225) = +-4/3, cy' = -coef * 5 * -3 / 5).
  for (const auto& [flags, cy] : std::vector<std::pair<std::string, double>>{
           {"0 1", 4}, {"1 0", 4}, {"1 1", -4}, {"0 0", -4}}) {
    const auto c = splinekit::read_svg_path("M 0 0 A 5 5 0 " + flags + " 6 0");
    const double hi = c[0].knots.back();
    for (int i = 0; i <= 64; ++i) {
      const auto p = eval(c[0], hi * i / 64);
      EXPECT_NEAR(std::hypot(p[0] - 3, p[1] - cy), 5, 1e-14) << flags;  // 2 ulp of 5
    }
    // large arc: more than 180 degrees, three or four pieces; small: two pieces at most
    const bool large = flags[0] == '1';
    EXPECT_EQ(c[0].size() > 5, large) << flags;
  }
}

TEST(exchange_svg, rotated_ellipse_points_satisfy_its_equation) {
  // rx = 4, ry = 2 rotated 30 degrees about the centre (1e6, 1e6): from the end of the major
  // axis to the end of the minor axis, on to the other end of the major axis (two quarter
  // arcs: a half ellipse in one arc has a centre ill-conditioned in its endpoints, F.6.5's
  // square root of a near-zero radicand, so the test avoids it).
  const double phi = std::numbers::pi / 6, cx = 1e6, cy = 1e6;
  const double x1 = cx + 4 * std::cos(phi), y1 = cy + 4 * std::sin(phi);
  const double xm = cx - 2 * std::sin(phi), ym = cy + 2 * std::cos(phi);
  const double x2 = cx - 4 * std::cos(phi), y2 = cy - 4 * std::sin(phi);
  char d[256];
  std::snprintf(d, sizeof d, "M %.17g %.17g A 4 2 30 0 1 %.17g %.17g A 4 2 30 0 1 %.17g %.17g", x1,
                y1, xm, ym, x2, y2);
  const auto c = splinekit::read_svg_path(d);
  ASSERT_EQ(c[0].size(), 5U);
  const double hi = c[0].knots.back();
  for (int i = 0; i <= 256; ++i) {
    const auto p = eval(c[0], hi * i / 256);
    const double dx = p[0] - cx, dy = p[1] - cy;
    const double a = std::cos(phi) * dx + std::sin(phi) * dy;
    const double b = -std::sin(phi) * dx + std::cos(phi) * dy;
    // ~1e6 * eps = 1.2e-10 absolute error in the coordinates, relative to the radii 2..4,
    // amplified by the centre's conditioning: 1e-9.
    EXPECT_NEAR(a * a / 16 + b * b / 4, 1, 1e-9) << i;
  }
}

TEST(exchange_svg, arcs_scale_exactly_up_to_the_top_of_the_double_range) {
  // Scaling every coordinate and radius by a power of two scales the control points by it,
  // bit for bit: the arc's construction works in units of its radii (a fuzzer found an arc at
  // x = 1e211 that overflowed F.6.5's squares into a NaN control point).
  std::mt19937_64 rng(20261222);
  std::uniform_real_distribution<double> coord(-10, 10), radius(0.1, 20), angle(-180, 180);
  for (int trial = 0; trial < 200; ++trial) {
    const double x1 = coord(rng), y1 = coord(rng), x2 = coord(rng), y2 = coord(rng);
    const double rx = radius(rng), ry = radius(rng), phi = angle(rng);
    const int large = trial % 2, sweep = (trial / 2) % 2;
    const auto path = [&](int e) {
      char d[512];
      std::snprintf(d, sizeof d, "M %.17g %.17g A %.17g %.17g %.17g %d %d %.17g %.17g",
                    std::ldexp(x1, e), std::ldexp(y1, e), std::ldexp(rx, e), std::ldexp(ry, e), phi,
                    large, sweep, std::ldexp(x2, e), std::ldexp(y2, e));
      return splinekit::read_svg_path(d);
    };
    const auto unit = path(0);
    for (const int e : {-900, -40, 40, 1015}) {
      const auto big = path(e);
      ASSERT_EQ(big.size(), 1U);
      ASSERT_EQ(big[0].control_points.size(), unit[0].control_points.size()) << trial << " " << e;
      EXPECT_EQ(big[0].weights, unit[0].weights) << trial << " " << e;
      for (std::size_t k = 0; k < unit[0].control_points.size(); ++k)
        ASSERT_EQ(big[0].control_points[k], std::ldexp(unit[0].control_points[k], e))
            << trial << " " << e << " " << k;
    }
  }
}

TEST(exchange_svg, radii_negligible_against_the_chord_give_the_half_ellipse_through_both_ends) {
  // rx / chord below the double range (1e-300 / 1e10): F.6.6 scales the radii up to fit.
  const auto c = splinekit::read_svg_path("M 0 0 A 1e-300 1e-300 0 0 1 1e10 0");
  ASSERT_EQ(c[0].size(), 5U);  // a half circle of radius 5e9 about (5e9, 0): two pieces
  const double hi = c[0].knots.back();
  for (int i = 0; i <= 64; ++i) {
    const auto p = eval(c[0], hi * i / 64);
    EXPECT_NEAR(std::hypot(p[0] - 5e9, p[1]), 5e9, 5e9 * 1e-15) << i;  // as the circle above
  }
  // An ellipse of axis ratio 1e600 through points 1 apart reaches x = 5e599: rejected.
  EXPECT_THAT([] { (void)splinekit::read_svg_path("M 0 0 A 1e300 1e-300 0 0 1 1e-10 1"); },
              ThrowsMessage<splinekit::invalid_input>(HasSubstr("command 'A' gives a point")));
}

TEST(exchange_svg, coordinates_that_overflow_are_rejected_naming_the_command) {
  using splinekit::invalid_input;
  EXPECT_THAT([] { (void)splinekit::read_svg_path("M 1e308 0 l 1e308 0"); },
              ThrowsMessage<invalid_input>(HasSubstr("command 'l' gives a point with a "
                                                     "coordinate beyond the double range")));
  // A half circle of radius 1.7e308 fits (its corner control points are at +-1.7e308).
  const auto top = splinekit::read_svg_path("M 1.7e308 0 A 1 1 0 0 1 -1.7e308 0");
  EXPECT_NEAR(eval(top[0], 1)[0], 0, 1e293);
  EXPECT_NEAR(std::abs(eval(top[0], 1)[1]), 1.7e308, 1.7e308 * 4e-16);
}

TEST(exchange_svg, every_command_relative_and_absolute_with_implicit_repeats) {
  // The same square written four ways.
  const char* ds[] = {"M0 0 L10 0 L10 10 L0 10 Z", "M0,0 10,0 10,10 0,10z", "m0 0h10v10h-10z",
                      "M0 0 H10 V10 H0 V0"};
  for (const char* d : ds) {
    const auto c = splinekit::read_svg_path(d);
    ASSERT_EQ(c.size(), 1U) << d;
    EXPECT_EQ(c[0].degree, 1) << d;
    EXPECT_EQ(c[0].control_points, (std::vector<double>{0, 0, 10, 0, 10, 10, 0, 10, 0, 0})) << d;
  }
  // Numbers glued together: "1e-3-.5" is 0.001 and -0.5; "0.5.5" is 0.5 and 0.5; arc flags
  // need no separator.
  const auto glued = splinekit::read_svg_path("M1e-3-.5L.5.5");
  EXPECT_EQ(glued[0].control_points, (std::vector<double>{1e-3, -0.5, 0.5, 0.5}));
  const auto flags = splinekit::read_svg_path("M0 0a5 5 0 0110 0");
  EXPECT_EQ(flags[0].control_points.back(), 0);
  EXPECT_EQ(flags[0].control_points[flags[0].control_points.size() - 2], 10);
  // S reflects the previous cubic's second control point; T the previous quadratic's.
  const auto s = splinekit::read_svg_path("M0 0 C1 2 3 2 4 0 S7 -2 8 0");
  EXPECT_EQ(s[0].control_points, (std::vector<double>{0, 0, 1, 2, 3, 2, 4, 0, 5, -2, 7, -2, 8, 0}));
  const auto t = splinekit::read_svg_path("M0 0 Q1 1 2 0 T4 0");
  EXPECT_EQ(t[0].control_points, (std::vector<double>{0, 0, 1, 1, 2, 0, 3, -1, 4, 0}));
  // Relative cubic, then a line raised to degree 3 (its points at thirds).
  const auto mixed = splinekit::read_svg_path("M1 1 c1 2 3 2 4 0 l3 0");
  EXPECT_EQ(mixed[0].degree, 3);
  ASSERT_EQ(mixed[0].size(), 7U);
  EXPECT_NEAR(mixed[0].control_points[8], 6, 1e-15);
  EXPECT_NEAR(mixed[0].control_points[10], 7, 1e-15);
  EXPECT_EQ(mixed[0].control_points[12], 8);
  // Two subpaths: two curves; after z the next segment starts at the subpath's start.
  const auto two = splinekit::read_svg_path("M0 0 L1 0 L1 1 z l0 5 M9 9 L8 8");
  ASSERT_EQ(two.size(), 3U);
  EXPECT_EQ(two[1].control_points, (std::vector<double>{0, 0, 0, 5}));
}

TEST(exchange_svg, a_cubic_piece_evaluates_to_its_bernstein_form) {
  const auto c =
      splinekit::read_svg_path("M 1e6 -1e6 C 1000001 -999998 1000003 -999998 1000004 -1e6");
  for (int i = 0; i <= 16; ++i) {
    const double u = i / 16.0, v = 1 - u;
    const auto p = eval(c[0], u);
    const double x =
        v * v * v * 1e6 + 3 * v * v * u * 1000001 + 3 * v * u * u * 1000003 + u * u * u * 1000004;
    EXPECT_NEAR(p[0], x, 1e-9);  // a few ulp of 1e6 (1.2e-10 each)
  }
}

TEST(exchange_svg, errors_name_the_column_and_command) {
  using splinekit::invalid_input;
  using splinekit::read_svg_path;
  EXPECT_THAT([] { (void)read_svg_path("L 1 2"); },
              ThrowsMessage<invalid_input>(HasSubstr("column 1: path data must start with M")));
  EXPECT_THAT([] { (void)read_svg_path("M 1 2 L 3"); },
              ThrowsMessage<invalid_input>(HasSubstr("column 10: command 'L' expects a number")));
  EXPECT_THAT([] { (void)read_svg_path("M 0 0 A 1 1 0 2 1 3 3"); },
              ThrowsMessage<invalid_input>(HasSubstr("column 15: command 'A' expects a flag")));
  EXPECT_THAT([] { (void)read_svg_path("M 0 0 X 1"); },
              ThrowsMessage<invalid_input>(HasSubstr("column 7: unknown command 'X'")));
  EXPECT_THAT([] { (void)read_svg_path("M 0 0 L 1e999 0"); },
              ThrowsMessage<invalid_input>(HasSubstr("column 9: number '1e999' is not finite")));
  EXPECT_THAT(
      [] { (void)splinekit::read_svg("<svg><path d='M0 0 L1 1' transform='scale(2)'/></svg>"); },
      ThrowsMessage<invalid_input>(HasSubstr("transform attributes are not supported")));
  EXPECT_THAT([] { (void)splinekit::read_svg("<svg>\n<path d='M0 0 Lx'/></svg>"); },
              ThrowsMessage<invalid_input>(HasSubstr("SVG: line 2: SVG path: column 7")));
}

TEST(exchange_svg, reads_every_path_element_of_a_file) {
  const auto c = splinekit::read_svg(
      "<?xml version='1.0'?>\n<svg xmlns='http://www.w3.org/2000/svg'>\n<!-- <path d='M9 9'/> "
      "-->\n<path id=\"a\" d=\"M0 0 L1 1\"/>\n<g><path\n d='M0 0 Q1 1 2 0'></path></g></svg>");
  ASSERT_EQ(c.size(), 2U);
  EXPECT_EQ(c[0].degree, 1);
  EXPECT_EQ(c[1].degree, 2);
}

TEST(exchange_writers, reject_invalid_records_naming_the_curve) {
  using splinekit::invalid_input;
  auto c = random_curves(5, 2);
  c[1].weights = {1, -1};
  EXPECT_THAT([&] { (void)splinekit::write_step(c); },
              ThrowsMessage<invalid_input>(HasSubstr("write_step: curves[1]")));
  c[1] = c[0];
  c[1].knots.pop_back();
  EXPECT_THAT([&] { (void)splinekit::write_dxf(c); },
              ThrowsMessage<invalid_input>(HasSubstr("write_dxf: curves[1]")));
}

}  // namespace
