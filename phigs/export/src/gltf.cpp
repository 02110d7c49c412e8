// glTF 2.0 (JSON with an embedded buffer, or binary GLB) of an unfolded scene.
#include <phigs/export/gltf.hpp>
#include <phigs/files/output_file.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <limits>

namespace phigs::exporting {

using nlohmann::json;

namespace {

constexpr int arrayBuffer = 34962;         // bufferView.target for vertex attributes
constexpr int elementArrayBuffer = 34963;  // bufferView.target for indices
constexpr int componentFloat = 5126;
constexpr int componentUnsignedShort = 5123;
constexpr int componentUnsignedInt = 5125;

/// The glTF document and its one binary buffer.
struct Document {
  json gltf;
  std::string buffer;
};

void pad(std::string& bytes, char with, std::size_t alignment = 4) {
  while (bytes.size() % alignment) bytes.push_back(with);
}

template <class T>
void appendValue(std::string& bytes, T value) {
  char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  bytes.append(raw, sizeof(T));
}

/// A bufferView and accessor over bytes appended to the buffer.
std::size_t addAccessor(Document& d, const std::string& data, int target, json accessor) {
  pad(d.buffer, '\0');
  json view = {{"buffer", 0}, {"byteOffset", d.buffer.size()}, {"byteLength", data.size()}, {"target", target}};
  d.buffer += data;
  d.gltf["bufferViews"].push_back(std::move(view));
  accessor["bufferView"] = d.gltf["bufferViews"].size() - 1;
  d.gltf["accessors"].push_back(std::move(accessor));
  return d.gltf["accessors"].size() - 1;
}

/// POSITION (float32 VEC3, with its exact min and max) and indices (uint16 or uint32) of a part.
std::pair<std::size_t, std::optional<std::size_t>> addPart(Document& d, const Part& part, std::size_t index) {
  std::string data;
  float lo[3] = {std::numeric_limits<float>::max(), std::numeric_limits<float>::max(),
                 std::numeric_limits<float>::max()};
  float hi[3] = {-lo[0], -lo[1], -lo[2]};
  for (const Point3& p : part.positions)
    for (int k = 0; k < 3; ++k) {
      const auto v = static_cast<float>(p[k]);
      lo[k] = std::min(lo[k], v);
      hi[k] = std::max(hi[k], v);
      appendValue(data, v);
    }
  const std::string name = "part " + std::to_string(index) + " (structure " + std::to_string(toInt(part.structure)) +
                           ", element " + std::to_string(part.element) + ")";
  const std::size_t position = addAccessor(d, data, arrayBuffer,
                                           {{"name", name + " positions"},
                                            {"componentType", componentFloat},
                                            {"count", part.positions.size()},
                                            {"type", "VEC3"},
                                            {"min", {lo[0], lo[1], lo[2]}},
                                            {"max", {hi[0], hi[1], hi[2]}}});
  if (part.indices.empty()) return {position, std::nullopt};
  data.clear();
  const bool small = part.positions.size() <= 65535;
  for (const std::uint32_t i : part.indices) {
    if (small)
      appendValue(data, static_cast<std::uint16_t>(i));
    else
      appendValue(data, i);
  }
  const std::size_t indices = addAccessor(d, data, elementArrayBuffer,
                                          {{"name", name + " indices"},
                                           {"componentType", small ? componentUnsignedShort : componentUnsignedInt},
                                           {"count", part.indices.size()},
                                           {"type", "SCALAR"}});
  return {position, indices};
}

/// Float data for an animation sampler (no bufferView target: it is neither vertices nor indices).
std::size_t addSamplerAccessor(Document& d, const std::vector<double>& values, const char* type, bool withBounds) {
  pad(d.buffer, '\0');
  json view = {{"buffer", 0}, {"byteOffset", d.buffer.size()}, {"byteLength", values.size() * sizeof(float)}};
  float lo = std::numeric_limits<float>::max(), hi = -lo;
  for (const double v : values) {
    const auto f = static_cast<float>(v);
    lo = std::min(lo, f);
    hi = std::max(hi, f);
    appendValue(d.buffer, f);
  }
  d.gltf["bufferViews"].push_back(std::move(view));
  const std::size_t components = std::string(type) == "SCALAR" ? 1 : std::string(type) == "VEC3" ? 3 : 4;
  json accessor = {{"bufferView", d.gltf["bufferViews"].size() - 1},
                   {"componentType", componentFloat},
                   {"count", values.size() / components},
                   {"type", type}};
  if (withBounds) {  // a sampler's input must have them
    accessor["min"] = {lo};
    accessor["max"] = {hi};
  }
  d.gltf["accessors"].push_back(std::move(accessor));
  return d.gltf["accessors"].size() - 1;
}

void addAnimations(Document& d, const Scene& scene) {
  json& g = d.gltf;
  g["animations"] = json::array();
  for (const SceneAnimation& a : scene.animations) {
    const std::size_t input = addSamplerAccessor(d, a.times, "SCALAR", true);
    json samplers = json::array(), channels = json::array();
    const auto add = [&](std::size_t node, const char* path, const std::vector<double>& values, const char* type) {
      samplers.push_back(
          {{"input", input}, {"output", addSamplerAccessor(d, values, type, false)}, {"interpolation", "LINEAR"}});
      channels.push_back({{"sampler", samplers.size() - 1}, {"target", {{"node", node}, {"path", path}}}});
    };
    for (const NodeChannel& c : a.channels) {
      std::vector<double> values;
      if (!c.translations.empty()) {
        for (const Vector3& v : c.translations) values.insert(values.end(), {v.x, v.y, v.z});
        add(c.node, "translation", values, "VEC3");
      }
      if (!c.rotations.empty()) {
        values.clear();
        for (const auto& q : c.rotations) values.insert(values.end(), q.begin(), q.end());
        add(c.node, "rotation", values, "VEC4");
      }
      if (!c.scales.empty()) {
        values.clear();
        for (const Vector3& v : c.scales) values.insert(values.end(), {v.x, v.y, v.z});
        add(c.node, "scale", values, "VEC3");
      }
    }
    g["animations"].push_back({{"name", a.name}, {"samplers", std::move(samplers)}, {"channels", std::move(channels)}});
  }
}

json nodeJson(const Node& node) {
  json n = {{"name", node.name}};
  if (!node.children.empty()) n["children"] = node.children;
  if (node.mesh) n["mesh"] = *node.mesh;
  if (node.matrix != Matrix4(1.0)) {
    const TrsFields f = trsFields(node.matrix);
    if (f.translation != Vector3(0.0)) n["translation"] = {f.translation.x, f.translation.y, f.translation.z};
    if (f.rotation != std::array<double, 4>{0, 0, 0, 1}) n["rotation"] = f.rotation;
    if (f.scale != Vector3(1.0)) n["scale"] = {f.scale.x, f.scale.y, f.scale.z};
  }
  return n;
}

Document document(const Scene& scene) {
  Document d;
  json& g = d.gltf;
  g["asset"] = {{"version", "2.0"}, {"generator", "phigs export"}};
  g["scene"] = 0;
  g["scenes"] = json::array({{{"name", "posted networks"}, {"nodes", scene.roots}}});
  g["nodes"] = json::array();
  for (const Node& n : scene.nodes) g["nodes"].push_back(nodeJson(n));
  if (scene.meshes.empty()) return d;

  // Accessors once per part: every mesh over the same geometry uses the same ones.
  std::vector<std::pair<std::size_t, std::optional<std::size_t>>> accessors;
  g["bufferViews"] = json::array();
  g["accessors"] = json::array();
  for (std::size_t i = 0; i < scene.parts.size(); ++i) accessors.push_back(addPart(d, scene.parts[i], i));
  g["meshes"] = json::array();
  for (const Mesh& m : scene.meshes) {
    json primitives = json::array();
    const Geometry& geometry = scene.geometries.at(m.geometry);
    for (std::size_t k = 0; k < geometry.parts.size(); ++k) {
      const std::size_t part = geometry.parts[k];
      json p = {
          {"attributes", {{"POSITION", accessors[part].first}}},
          {"mode", static_cast<int>(scene.parts[part].mode)},
          {"material", m.materials.at(k)},
          {"extras", {{"structure", toInt(scene.parts[part].structure)}, {"element", scene.parts[part].element}}}};
      if (accessors[part].second) p["indices"] = *accessors[part].second;
      primitives.push_back(std::move(p));
    }
    g["meshes"].push_back({{"name", m.name}, {"primitives", std::move(primitives)}});
  }
  g["materials"] = json::array();
  for (const Material& m : scene.materials) {
    const auto linear = linearColour(m.colour);
    json material = {{"name", "colour " + std::to_string(m.colour.red) + " " + std::to_string(m.colour.green) + " " +
                                  std::to_string(m.colour.blue) + (m.area ? " (area)" : " (lines, points)")},
                     {"pbrMetallicRoughness",
                      {{"baseColorFactor", {linear[0], linear[1], linear[2], 1.0}},
                       {"metallicFactor", 0.0},
                       {"roughnessFactor", 1.0}}},
                     {"extensions", {{"KHR_materials_unlit", json::object()}}}};
    if (m.area) material["doubleSided"] = true;  // PHIGS fills both sides
    g["materials"].push_back(std::move(material));
  }
  if (!scene.materials.empty()) g["extensionsUsed"] = {"KHR_materials_unlit"};
  if (!scene.animations.empty()) addAnimations(d, scene);
  pad(d.buffer, '\0');
  g["buffers"] = json::array({{{"byteLength", d.buffer.size()}}});
  return d;
}

}  // namespace

std::string base64(std::string_view bytes) {
  static constexpr char digits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const std::uint32_t v = static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i])) << 16 |
                            static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i + 1])) << 8 |
                            static_cast<unsigned char>(bytes[i + 2]);
    out += {digits[v >> 18], digits[(v >> 12) & 63], digits[(v >> 6) & 63], digits[v & 63]};
  }
  if (const std::size_t rest = bytes.size() - i; rest) {
    std::uint32_t v = static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i])) << 16;
    if (rest == 2) v |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i + 1])) << 8;
    out += digits[v >> 18];
    out += digits[(v >> 12) & 63];
    out += rest == 2 ? digits[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string gltfText(const Scene& scene) {
  Document d = document(scene);
  if (d.gltf.contains("buffers"))
    d.gltf["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64(d.buffer);
  return d.gltf.dump(1) + "\n";
}

std::string glbBytes(const Scene& scene) {
  Document d = document(scene);
  std::string text = d.gltf.dump();
  pad(text, ' ');
  const bool hasBuffer = d.gltf.contains("buffers");
  const std::size_t length = 12 + 8 + text.size() + (hasBuffer ? 8 + d.buffer.size() : 0);
  std::string out;
  out.reserve(length);
  appendValue(out, std::uint32_t{0x46546C67});  // "glTF"
  appendValue(out, std::uint32_t{2});
  appendValue(out, static_cast<std::uint32_t>(length));
  appendValue(out, static_cast<std::uint32_t>(text.size()));
  appendValue(out, std::uint32_t{0x4E4F534A});  // "JSON"
  out += text;
  if (hasBuffer) {
    appendValue(out, static_cast<std::uint32_t>(d.buffer.size()));
    appendValue(out, std::uint32_t{0x004E4942});  // "BIN\0"
    out += d.buffer;
  }
  return out;
}

std::string writeGltf(const Scene& scene, const std::string& path, bool binary) {
  return files::writeFile(path, binary ? glbBytes(scene) : gltfText(scene));
}

}  // namespace phigs::exporting
