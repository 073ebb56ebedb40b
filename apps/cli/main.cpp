// SPDX-License-Identifier: MIT
// splinekit: the command-line tool. Each subcommand is registered by one call below and lives
// in its own cmd_xxx.cpp. Every error becomes one line "splinekit: error: ..." on stderr with
// exit code 1 (bad data) or 2 (bad usage); nothing else ever escapes main.

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>
#include <new>
#include <splinekit/error.hpp>
#include <splinekit/version.hpp>
#include <string>

#include "commands.hpp"
#include "io/errors.hpp"

namespace {

/// Length of the well-formed UTF-8 sequence at s[i] (2..4), or 0: truncated, overlong, a
/// surrogate, above U+10FFFF, or a C1 control character (U+0080..U+009F, which terminals may
/// obey like ESC).
std::size_t utf8_length(const std::string& s, std::size_t i) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[i + k]); };
  const unsigned char c = b(0);
  std::size_t n = 0;
  unsigned lo = 0x80, hi = 0xBF;  // the allowed range of the second byte
  if (c >= 0xC2 && c <= 0xDF) {
    n = 2;
  } else if (c >= 0xE0 && c <= 0xEF) {
    n = 3;
    if (c == 0xE0) lo = 0xA0;
    if (c == 0xED) hi = 0x9F;
  } else if (c >= 0xF0 && c <= 0xF4) {
    n = 4;
    if (c == 0xF0) lo = 0x90;
    if (c == 0xF4) hi = 0x8F;
  } else {
    return 0;
  }
  if (i + n > s.size() || b(1) < lo || b(1) > hi) return 0;
  for (std::size_t k = 2; k < n; ++k)
    if (b(k) < 0x80 || b(k) > 0xBF) return 0;
  if (c == 0xC2 && b(1) <= 0x9F) return 0;  // C1 controls
  return n;
}

/// The message as one safe line: bytes below 0x20, DEL, C1 controls and invalid UTF-8 become
/// \xHH (so hostile input cannot move the cursor, recolour or split the line); trailing
/// blanks and line ends are dropped.
std::string sanitize(const std::string& message) {
  std::string in = message;
  while (!in.empty() && (in.back() == '\n' || in.back() == '\r' || in.back() == ' ')) in.pop_back();
  std::string out;
  out.reserve(in.size());
  static const char* hex = "0123456789abcdef";
  for (std::size_t i = 0; i < in.size();) {
    const auto c = static_cast<unsigned char>(in[i]);
    if (c >= 0x20 && c < 0x7F) {
      out += static_cast<char>(c);
      ++i;
      continue;
    }
    if (c >= 0x80) {
      if (const std::size_t n = utf8_length(in, i)) {
        out.append(in, i, n);
        i += n;
        continue;
      }
    }
    out += "\\x";
    out += hex[c >> 4];
    out += hex[c & 15];
    ++i;
  }
  return out;
}

int fail(const std::string& message, int code) {
  std::cerr << "splinekit: error: " << sanitize(message) << '\n';
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  namespace cli = splinekit::cli;
  CLI::App app{
      "splinekit: B-splines, NURBS and interpolating splines from the shell.\n"
      "Run 'splinekit COMMAND --help' for a command's options; docs/cli.md has "
      "examples.",
      "splinekit"};
  try {
    app.require_subcommand(1);
    app.set_version_flag("--version", std::string("splinekit ") + splinekit::version_string);
    cli::register_basis_command(app);
    cli::register_segment_command(app);
    cli::register_interpolate_command(app);
    cli::register_fit_command(app);
    cli::register_smooth_command(app);
    cli::register_eval_command(app);
    cli::register_sample_command(app);
    cli::register_convert_command(app);
    cli::register_length_command(app);
    cli::register_closest_command(app);
    cli::register_flatten_command(app);
    cli::register_bounds_command(app);
    cli::register_insert_knot_command(app);
    cli::register_split_command(app);
    cli::register_elevate_command(app);
    cli::register_reduce_command(app);
    cli::register_plot_command(app);
    cli::register_gallery_command(app);
    cli::register_integrate_command(app);
    cli::register_antiderivative_command(app);
    cli::register_solve_command(app);
    cli::register_extrema_command(app);
    cli::register_surface_command(app);
    cli::register_rotation_command(app);
    cli::register_gltf_command(app);
    cli::register_export_command(app);
    cli::register_import_command(app);
    cli::register_reverse_command(app);
    cli::register_subcurve_command(app);
    cli::register_join_command(app);
    cli::register_transform_command(app);
    cli::register_offset_command(app);
    cli::register_extend_command(app);
    cli::register_continuity_command(app);
    cli::register_reduce_degree_command(app);
    cli::register_arc_command(app);
    cli::register_ellipse_command(app);
    register_bench_command(app);
    // CLI11 reports an unknown command only as a missing one; name it.
    if (argc > 1 && argv[1][0] != '-') {
      bool known = false;
      for (const auto* sub : app.get_subcommands({})) known = known || sub->check_name(argv[1]);
      if (!known)
        return fail(
            std::string("unknown command '") + argv[1] + "' (run 'splinekit --help' for the list)",
            2);
    }
    app.parse(argc, argv);
    return 0;
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return 0;
  } catch (const CLI::CallForAllHelp&) {
    std::cout << app.help("", CLI::AppFormatMode::All);
    return 0;
  } catch (const CLI::CallForVersion& e) {
    std::cout << e.what() << '\n';
    return 0;
  } catch (const CLI::ParseError& e) {
    return fail(e.what(), 2);
  } catch (const cli::usage_error& e) {
    return fail(e.what(), 2);
  } catch (const cli::data_error& e) {
    return fail(e.what(), 1);
  } catch (const splinekit::invalid_input& e) {
    return fail(e.what(), 1);
  } catch (const splinekit::out_of_domain& e) {
    return fail(e.what(), 1);
  } catch (const splinekit::numerical_error& e) {
    return fail(e.what(), 1);
  } catch (const std::bad_alloc&) {
    return fail("out of memory", 1);
  } catch (const std::exception& e) {
    return fail(e.what(), 1);
  } catch (...) {
    return fail("unexpected internal error", 1);
  }
}
