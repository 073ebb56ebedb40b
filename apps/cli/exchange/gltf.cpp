// SPDX-License-Identifier: MIT
// glTF 2.0 animation files: writer and reader (exchange/gltf.hpp).

#include "gltf.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <map>

#include "../common.hpp"
#include "../io/errors.hpp"
#include "../io/numbers.hpp"

namespace splinekit::cli {

namespace {

constexpr char b64[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
constexpr const char* data_uri = "data:application/octet-stream;base64,";

std::string base64_encode(const std::string& in) {
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < in.size(); i += 3) {
    std::uint32_t v = static_cast<std::uint32_t>(static_cast<std::uint8_t>(in[i])) << 16;
    if (i + 1 < in.size())
      v |= static_cast<std::uint32_t>(static_cast<std::uint8_t>(in[i + 1])) << 8;
    if (i + 2 < in.size()) v |= static_cast<std::uint8_t>(in[i + 2]);
    out += b64[(v >> 18) & 63];
    out += b64[(v >> 12) & 63];
    out += i + 1 < in.size() ? b64[(v >> 6) & 63] : '=';
    out += i + 2 < in.size() ? b64[v & 63] : '=';
  }
  return out;
}

bool base64_decode(std::string_view in, std::string& out) {
  out.clear();
  std::uint32_t acc = 0;
  int bits = 0;
  std::size_t pad = 0;
  for (const char ch : in) {
    if (ch == '=') {
      ++pad;
      continue;
    }
    if (pad > 0) return false;  // data after padding
    const char* p = std::strchr(b64, ch);
    if (ch == '\0' || p == nullptr) return false;
    acc = (acc << 6) | static_cast<std::uint32_t>(p - b64);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out += static_cast<char>((acc >> bits) & 0xFF);
    }
  }
  return pad <= 2;
}

void put_u32(std::string& s, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) s += static_cast<char>((v >> (8 * i)) & 0xFF);
}
std::uint32_t get_u32(const std::string& s, std::size_t at) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i)
    v |= static_cast<std::uint32_t>(static_cast<std::uint8_t>(s[at + static_cast<std::size_t>(i)]))
         << (8 * i);
  return v;
}

const char* accessor_type(std::size_t comps) {
  return comps == 1 ? "SCALAR" : comps == 3 ? "VEC3" : "VEC4";
}

// appends floats to the buffer and returns the accessor index
std::size_t add_accessor(json_t& gltf, std::string& bin, const std::vector<float>& v,
                         std::size_t comps, bool minmax) {
  const std::size_t offset = bin.size();
  for (const float x : v) {
    std::uint32_t u;
    std::memcpy(&u, &x, 4);
    put_u32(bin, u);
  }
  json_t view;
  view["buffer"] = 0;
  view["byteOffset"] = offset;
  view["byteLength"] = v.size() * 4;
  gltf["bufferViews"].push_back(view);
  json_t acc;
  acc["bufferView"] = gltf["bufferViews"].size() - 1;
  acc["componentType"] = 5126;  // FLOAT
  acc["count"] = v.size() / comps;
  acc["type"] = accessor_type(comps);
  if (minmax) {
    // the input accessor needs min and max (glTF 2.0, 3.11)
    acc["min"] = json_t::array({*std::min_element(v.begin(), v.end())});
    acc["max"] = json_t::array({*std::max_element(v.begin(), v.end())});
  }
  gltf["accessors"].push_back(acc);
  return gltf["accessors"].size() - 1;
}

gltf_written write_channel(const animation_channel& c) {
  if (c.path == gltf_path::weights)
    throw data_error(
        "weights channels need a mesh with morph targets, which this tool does not "
        "write; write translation, rotation or scale");
  if (const auto* r = std::get_if<rotation_spline<double>>(&c.value)) {
    if (c.path != gltf_path::rotation)
      throw data_error(
          fmt::format("node '{}': a rotation spline can only be a rotation channel", c.node));
    return to_gltf_sampler(*r, c.tolerance);
  }
  if (c.path == gltf_path::rotation)
    throw data_error(
        fmt::format("node '{}': a rotation channel needs a rotation document", c.node));
  const auto& cv = std::get<curve>(c.value);
  if (curve_dim(cv) != 3)
    throw data_error(fmt::format("node '{}': a {} channel needs a 3-D curve, got dim = {}", c.node,
                                 to_string(c.path), curve_dim(cv)));
  return std::visit([&](const auto& f) { return to_gltf_sampler(f, c.path, c.tolerance); }, cv);
}

}  // namespace

std::string gltf_bytes(std::vector<animation_channel>& channels, bool glb) {
  if (channels.empty()) throw data_error("no animation channels to write");
  json_t gltf;
  gltf["asset"] = {{"version", "2.0"}, {"generator", "splinekit"}};
  gltf["scene"] = 0;
  gltf["scenes"] = json_t::array({json_t::object()});
  gltf["nodes"] = json_t::array();
  gltf["bufferViews"] = json_t::array();
  gltf["accessors"] = json_t::array();
  std::map<std::string, std::size_t> node_of;
  std::string bin;
  json_t anim;
  anim["samplers"] = json_t::array();
  anim["channels"] = json_t::array();
  for (auto& c : channels) {
    if (!node_of.count(c.node)) {
      node_of[c.node] = gltf["nodes"].size();
      gltf["nodes"].push_back({{"name", c.node}});
      gltf["scenes"][0]["nodes"].push_back(node_of[c.node]);
    }
    c.node_index = node_of[c.node];
    const gltf_written w = write_channel(c);
    c.sampler = w.sampler;
    c.max_error = w.max_error;
    const std::size_t in = add_accessor(gltf, bin, w.sampler.input, 1, true);
    const std::size_t out = add_accessor(gltf, bin, w.sampler.output, w.sampler.components, false);
    anim["samplers"].push_back(
        {{"input", in}, {"output", out}, {"interpolation", to_string(w.sampler.interpolation)}});
    anim["channels"].push_back({{"sampler", anim["samplers"].size() - 1},
                                {"target", {{"node", c.node_index}, {"path", to_string(c.path)}}}});
  }
  gltf["animations"] = json_t::array({anim});
  json_t buffer;
  buffer["byteLength"] = bin.size();
  if (!glb) buffer["uri"] = std::string(data_uri) + base64_encode(bin);
  gltf["buffers"] = json_t::array({buffer});
  std::string text = gltf.dump();
  if (!glb) return text + "\n";
  while (text.size() % 4) text += ' ';
  while (bin.size() % 4) bin += '\0';
  std::string out;
  put_u32(out, 0x46546C67);  // "glTF"
  put_u32(out, 2);
  put_u32(out, static_cast<std::uint32_t>(12 + 8 + text.size() + 8 + bin.size()));
  put_u32(out, static_cast<std::uint32_t>(text.size()));
  put_u32(out, 0x4E4F534A);  // JSON
  out += text;
  put_u32(out, static_cast<std::uint32_t>(bin.size()));
  put_u32(out, 0x004E4942);  // BIN
  out += bin;
  return out;
}

void write_gltf(const std::vector<animation_channel>& channels, const std::string& path) {
  std::vector<animation_channel> copy = channels;
  const bool glb = path.size() >= 4 && path.compare(path.size() - 4, 4, ".glb") == 0;
  write_output(path, gltf_bytes(copy, glb));
}

namespace {

class gltf_reader {
 public:
  explicit gltf_reader(const input& in) : name_(in.name) {
    const std::string& t = in.text;
    if (t.size() >= 4 && t.compare(0, 4, "glTF") == 0) {
      if (t.size() < 20) fail("", "a GLB file of fewer than 20 bytes");
      if (get_u32(t, 4) != 2) fail("", fmt::format("GLB version {} (expected 2)", get_u32(t, 4)));
      if (get_u32(t, 8) > t.size()) fail("", "the GLB header's length exceeds the file");
      const std::size_t json_len = get_u32(t, 12);
      if (get_u32(t, 16) != 0x4E4F534A || 20 + json_len > t.size())
        fail("", "the first GLB chunk is not a JSON chunk inside the file");
      parse(t.substr(20, json_len));
      const std::size_t at = 20 + json_len;
      if (at + 8 <= t.size() && get_u32(t, at + 4) == 0x004E4942) {
        const std::size_t len = get_u32(t, at);
        if (at + 8 + len > t.size()) fail("", "the GLB BIN chunk exceeds the file");
        glb_bin_ = t.substr(at + 8, len);
        has_bin_ = true;
      }
    } else {
      parse(t);
    }
  }

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw data_error(where.empty() ? fmt::format("{}: {}", name_, what)
                                   : fmt::format("{}: {}: {}", name_, where, what));
  }

  const json_t& member(const json_t& obj, const char* key, const std::string& where) const {
    if (!obj.is_object() || !obj.contains(key)) fail(where, fmt::format("missing '{}'", key));
    return obj[key];
  }

  std::size_t index(const json_t& v, const std::string& where, std::size_t size) const {
    if (!v.is_number_unsigned() || v.get<std::size_t>() >= size)
      fail(where, fmt::format("expected an index below {}, got {}", size, v.dump()));
    return v.get<std::size_t>();
  }

  std::vector<float> floats(std::size_t accessor) {
    const std::string where = fmt::format("accessors[{}]", accessor);
    const json_t& accs = member(j_, "accessors", "");
    const json_t& a = accs[accessor];
    if (member(a, "componentType", where) != 5126)
      fail(where, "only FLOAT (5126) accessors are supported");
    const json_t& type = member(a, "type", where);
    const std::size_t comps = type == "SCALAR" ? 1 : type == "VEC3" ? 3 : type == "VEC4" ? 4 : 0;
    if (comps == 0) fail(where, fmt::format("type {} is not SCALAR, VEC3 or VEC4", type.dump()));
    const json_t& cnt = member(a, "count", where);
    if (!cnt.is_number_unsigned() || cnt.get<std::size_t>() > (std::size_t(1) << 28))
      fail(where, "count must be a non-negative integer below 2^28");
    const std::size_t count = cnt.get<std::size_t>();
    if (a.contains("sparse")) fail(where, "sparse accessors are not supported");
    const std::size_t vi = index(member(a, "bufferView", where), where + ".bufferView",
                                 member(j_, "bufferViews", "").size());
    const json_t& view = j_["bufferViews"][vi];
    const std::string vwhere = fmt::format("bufferViews[{}]", vi);
    const std::string& buf = buffer(index(member(view, "buffer", vwhere), vwhere + ".buffer",
                                          member(j_, "buffers", "").size()));
    const std::size_t voff = view.value("byteOffset", std::size_t(0));
    const std::size_t vlen = member(view, "byteLength", vwhere).get<std::size_t>();
    const std::size_t aoff = a.value("byteOffset", std::size_t(0));
    const std::size_t stride = view.value("byteStride", std::size_t(0));
    const std::size_t elem = 4 * comps, step = stride ? stride : elem;
    if (stride && stride < elem) fail(vwhere, "byteStride is smaller than an element");
    if (voff > buf.size() || vlen > buf.size() - voff) fail(vwhere, "the view exceeds its buffer");
    if (count > 0 && (aoff > vlen || (count - 1) * step + elem > vlen - aoff))
      fail(where, "the accessor exceeds its buffer view");
    std::vector<float> out;
    out.reserve(count * comps);
    for (std::size_t i = 0; i < count; ++i)
      for (std::size_t c = 0; c < comps; ++c) {
        float x;
        std::memcpy(&x, buf.data() + voff + aoff + i * step + 4 * c, 4);
        out.push_back(x);
      }
    return out;
  }

  std::vector<animation_channel> channels() {
    std::vector<animation_channel> out;
    if (!j_.contains("animations")) return out;
    const json_t& anims = j_["animations"];
    if (!anims.is_array()) fail("animations", "expected an array");
    for (std::size_t a = 0; a < anims.size(); ++a) {
      const std::string aw = fmt::format("animations[{}]", a);
      const json_t& samplers = member(anims[a], "samplers", aw);
      const json_t& chans = member(anims[a], "channels", aw);
      if (!samplers.is_array() || !chans.is_array())
        fail(aw, "samplers and channels must be arrays");
      for (std::size_t c = 0; c < chans.size(); ++c) {
        const std::string cw = fmt::format("{}.channels[{}]", aw, c);
        const std::size_t si =
            index(member(chans[c], "sampler", cw), cw + ".sampler", samplers.size());
        const json_t& target = member(chans[c], "target", cw);
        if (!target.contains("node")) continue;  // no node: the channel may be ignored (spec)
        const json_t& nodes = member(j_, "nodes", "");
        animation_channel ch;
        ch.node_index = index(target["node"], cw + ".target.node", nodes.size());
        const json_t& node = nodes[ch.node_index];
        ch.node = node.is_object() && node.contains("name") && node["name"].is_string()
                      ? node["name"].get<std::string>()
                      : fmt::format("node{}", ch.node_index);
        const json_t& path = member(target, "path", cw + ".target");
        const std::string p = path.is_string() ? path.get<std::string>() : "";
        if (p == "translation")
          ch.path = gltf_path::translation;
        else if (p == "rotation")
          ch.path = gltf_path::rotation;
        else if (p == "scale")
          ch.path = gltf_path::scale;
        else if (p == "weights")
          ch.path = gltf_path::weights;
        else
          fail(cw + ".target.path", fmt::format("unsupported path {}", path.dump()));
        const std::string sw = fmt::format("{}.samplers[{}]", aw, si);
        const json_t& s = samplers[si];
        gltf_sampler& gs = ch.sampler;
        const std::string ip = s.value("interpolation", std::string("LINEAR"));
        if (ip == "STEP")
          gs.interpolation = gltf_interpolation::step;
        else if (ip == "LINEAR")
          gs.interpolation = gltf_interpolation::linear;
        else if (ip == "CUBICSPLINE")
          gs.interpolation = gltf_interpolation::cubicspline;
        else
          fail(sw, fmt::format("unknown interpolation '{}'", ip));
        const std::size_t naccs = member(j_, "accessors", "").size();
        gs.input = floats(index(member(s, "input", sw), sw + ".input", naccs));
        gs.output = floats(index(member(s, "output", sw), sw + ".output", naccs));
        gs.path = ch.path;
        const std::size_t groups = gs.interpolation == gltf_interpolation::cubicspline ? 3 : 1;
        const std::size_t per =
            gs.input.empty() ? 0 : gs.output.size() / (gs.input.size() * groups);
        gs.components = ch.path == gltf_path::rotation  ? 4
                        : ch.path == gltf_path::weights ? std::max<std::size_t>(per, 1)
                                                        : 3;
        try {
          if (ch.path == gltf_path::rotation) {
            ch.value = to_rotation(gs);
          } else {
            auto cv = to_curve(gs);
            if (auto* h = std::get_if<hermite_spline<double>>(&cv))
              ch.value = curve{to_ppoly(*h)};
            else
              ch.value = curve{std::get<ppoly<double>>(std::move(cv))};
          }
        } catch (const invalid_input& e) {
          fail(sw, e.what());
        }
        out.push_back(std::move(ch));
      }
    }
    return out;
  }

 private:
  void parse(const std::string& text) {
    try {
      j_ = json_t::parse(text);
    } catch (const json_t::exception& e) {
      fail("", fmt::format("invalid JSON: {}", e.what()));
    }
    if (!j_.is_object()) fail("", "expected a glTF object");
    const json_t& asset = member(j_, "asset", "");
    if (!asset.contains("version") || !asset["version"].is_string() ||
        asset["version"].get<std::string>().rfind("2.", 0) != 0)
      fail("asset.version", "expected a glTF 2.x version string");
  }

  const std::string& buffer(std::size_t i) {
    if (decoded_.count(i)) return decoded_[i];
    const std::string where = fmt::format("buffers[{}]", i);
    const json_t& b = j_["buffers"][i];
    std::string data;
    if (!b.is_object() || !b.contains("uri")) {
      if (i != 0 || !has_bin_) fail(where, "no uri and no GLB BIN chunk");
      data = glb_bin_;
    } else {
      const json_t& uri = b["uri"];
      const std::string u = uri.is_string() ? uri.get<std::string>() : "";
      const auto comma = u.find(',');
      if (u.rfind("data:", 0) != 0 || comma == std::string::npos || comma < 12 ||
          u.substr(comma - 7, 7) != ";base64")
        fail(where, "only embedded base64 data URIs are supported (no external files)");
      if (!base64_decode(std::string_view(u).substr(comma + 1), data))
        fail(where, "the data URI is not valid base64");
    }
    const json_t& len = member(b, "byteLength", where);
    if (!len.is_number_unsigned() || len.get<std::size_t>() > data.size())
      fail(where,
           fmt::format("byteLength {} exceeds the {} bytes of data", len.dump(), data.size()));
    return decoded_[i] = std::move(data);
  }

  std::string name_;
  json_t j_;
  std::string glb_bin_;
  bool has_bin_ = false;
  std::map<std::size_t, std::string> decoded_;
};

}  // namespace

std::vector<animation_channel> read_gltf(const input& in) {
  try {
    gltf_reader r(in);
    return r.channels();
  } catch (const json_t::exception& e) {
    // a member of the wrong JSON type deep inside (get<> on a string, ...)
    throw data_error(fmt::format("{}: malformed glTF: {}", in.name, e.what()));
  }
}

}  // namespace splinekit::cli
