// SPDX-License-Identifier: MIT
#pragma once
// Emscripten 3.1.6 ships a libc++ without the floating-point std::to_chars / std::from_chars
// (declared in <charconv>'s synopsis only). The library's messages and the CLI's number
// reader use them, so this header, force-included into the wasm build only, supplies them:
// to_chars prints the shortest round-trip form (fmt's algorithm, as the CLI prints numbers),
// from_chars reads with strtod under the rules of std::chars_format::general (no leading
// blanks, no '+', no hexadecimal). Also std::jthread (only constructed for batches on more
// than one thread, which the page never asks for) and std::make_unique_for_overwrite.
#include <fmt/format.h>

#include <cerrno>
#include <charconv>
#include <cstdlib>
#include <memory>
#include <string>
#include <system_error>
#include <thread>
#include <type_traits>
#include <utility>

namespace std {

inline to_chars_result to_chars(char* first, char* last, double value) {
  const auto r = fmt::format_to_n(first, static_cast<size_t>(last - first), "{}", value);
  if (r.size > static_cast<size_t>(last - first)) return {last, errc::value_too_large};
  return {r.out, errc{}};
}
inline to_chars_result to_chars(char* first, char* last, float value) {
  return to_chars(first, last, static_cast<double>(value));
}
inline to_chars_result to_chars(char* first, char* last, long double value) {
  const auto r = fmt::format_to_n(first, static_cast<size_t>(last - first), "{}", value);
  if (r.size > static_cast<size_t>(last - first)) return {last, errc::value_too_large};
  return {r.out, errc{}};
}

inline from_chars_result from_chars(const char* first, const char* last, double& value) {
  const string text(first, last);
  if (text.empty() || text[0] == ' ' || text[0] == '\t' || text[0] == '\n' || text[0] == '+' ||
      text.find_first_of("xX") != string::npos)
    return {first, errc::invalid_argument};
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str()) return {first, errc::invalid_argument};
  const char* ptr = first + (end - text.c_str());
  if (errno == ERANGE) return {ptr, errc::result_out_of_range};
  value = v;
  return {ptr, errc{}};
}

#if !defined(__cpp_lib_jthread)
/// std::thread that joins when destroyed (no stop token: the library does not use one).
class jthread {
 public:
  template <class F>
  explicit jthread(F&& f) : t_(std::forward<F>(f)) {}
  jthread(jthread&&) noexcept = default;
  jthread& operator=(jthread&&) noexcept = default;
  ~jthread() {
    if (t_.joinable()) t_.join();
  }
  void join() { t_.join(); }
  [[nodiscard]] bool joinable() const noexcept { return t_.joinable(); }

 private:
  thread t_;
};
#endif

#if !defined(__cpp_lib_smart_ptr_for_overwrite)
template <class T>
requires is_unbounded_array_v<T> unique_ptr<T> make_unique_for_overwrite(size_t n) {
  return unique_ptr<T>(new remove_extent_t<T>[n]);
}
#endif

}  // namespace std
