// The animation sampled into node channels (scene_animation.hpp).
#include <phigs/export/export_error.hpp>
#include <phigs/export/scene_animation.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace phigs::exporting {

namespace {

/// Whether two unfoldings are the same tree (structures, parents, children, split and baked
/// nodes): only matrices differ. (Names may: an animated element is named after its target.)
bool sameTree(const Scene& a, const Scene& b) {
  if (a.nodes.size() != b.nodes.size() || a.roots != b.roots) return false;
  const auto kind = [](const Node& n) {
    return (n.name.find("(shear: rotation of the split)") != std::string::npos ? 1 : 0) +
           (n.name.find("(projective: baked)") != std::string::npos ? 2 : 0);
  };
  for (std::size_t n = 0; n < a.nodes.size(); ++n)
    if (a.nodes[n].structure != b.nodes[n].structure || a.nodes[n].parent != b.nodes[n].parent ||
        a.nodes[n].children != b.nodes[n].children || kind(a.nodes[n]) != kind(b.nodes[n]))
      return false;
  return true;
}

}  // namespace

void addAnimation(Scene& scene, Phigs& phigs, const animation::Animation& animation, const AnimationSampling& sampling,
                  const std::function<Scene(const Phigs&)>& unfold, std::optional<double> restoreTime) {
  if (animation.empty()) return;
  if (!(sampling.duration > 0) || !(sampling.framesPerSecond > 0) || !std::isfinite(sampling.start))
    throw ExportError("the animation's duration and frame rate must be positive");
  const double count = std::floor(sampling.duration * sampling.framesPerSecond + 1e-9) + 1;
  if (!(count <= static_cast<double>(maxAnimationSamples)))
    throw ExportError("the animation would need more than " + std::to_string(maxAnimationSamples) +
                      " samples: lower the duration or the frame rate");
  const auto samples = static_cast<std::size_t>(count);
  const auto restore = [&] {
    animation.apply(phigs, restoreTime ? *restoreTime : std::numeric_limits<double>::lowest());
  };
  SceneAnimation result;
  result.name = "animation";
  result.loop = !(animation.naturalDuration() > 0);
  std::vector<std::vector<Matrix4>> matrices(scene.nodes.size());
  bool coloursChanged = false;
  try {
    for (std::size_t k = 0; k < samples; ++k) {
      const double t = static_cast<double>(k) / sampling.framesPerSecond;
      animation.apply(phigs, sampling.start + t);
      const Scene at = unfold(phigs);
      if (!sameTree(scene, at)) {
        restore();
        scene.warnings.push_back("the animation is not exported: the scene's tree changes shape at time " +
                                 std::to_string(sampling.start + t) +
                                 " s (a matrix becomes a shear or a projection, or the network changes)");
        return;
      }
      result.times.push_back(t);
      for (std::size_t n = 0; n < scene.nodes.size(); ++n) {
        matrices[n].push_back(at.nodes[n].matrix);
        if (at.nodes[n].mesh.has_value() != scene.nodes[n].mesh.has_value()) {
          coloursChanged = true;
        } else if (at.nodes[n].mesh) {  // the same colours part by part
          const auto& a = at.meshes[*at.nodes[n].mesh].materials;
          const auto& b = scene.meshes[*scene.nodes[n].mesh].materials;
          if (a.size() != b.size()) coloursChanged = true;
          for (std::size_t i = 0; i < a.size() && i < b.size(); ++i)
            coloursChanged = coloursChanged || !(at.materials[a[i]] == scene.materials[b[i]]);
        }
      }
    }
    restore();
  } catch (const animation::AnimationError& e) {
    throw ExportError(std::string("the animation cannot be applied: ") + e.what());
  }
  if (coloursChanged) scene.warnings.push_back("colour animation is not exported (only transformations are)");
  for (std::size_t n = 0; n < scene.nodes.size(); ++n) {
    const std::vector<Matrix4>& m = matrices[n];
    // A field gets keys if it differs from the node's own (the scene's moment) at some sample
    // by more than rounding (a rotation's column lengths are 1 ± 1e-16).
    bool moves = false;
    for (const Matrix4& x : m) moves = moves || x != scene.nodes[n].matrix;
    if (!moves) continue;
    NodeChannel channel;
    channel.node = n;
    const TrsFields own = trsFields(scene.nodes[n].matrix);
    std::vector<TrsFields> fields;
    for (const Matrix4& x : m) fields.push_back(trsFields(x));
    for (std::size_t k = 0; k < fields.size(); ++k) {  // the shorter way round for slerp
      const auto& a = k == 0 ? own.rotation : fields[k - 1].rotation;
      auto& b = fields[k].rotation;
      if (a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3] < 0)
        for (double& c : b) c = -c;
    }
    const auto differ = [](const auto& a, const auto& b) {
      for (int i = 0; i < a.length(); ++i)
        if (std::abs(a[i] - b[i]) > 1e-12 * std::max(1.0, std::abs(a[i]))) return true;
      return false;
    };
    const auto quaternion = [](const std::array<double, 4>& q) { return glm::dvec4(q[0], q[1], q[2], q[3]); };
    bool translates = false, rotates = false, scales = false;
    for (const TrsFields& f : fields) {
      translates = translates || differ(f.translation, own.translation);
      rotates = rotates || 1 - std::abs(glm::dot(quaternion(f.rotation), quaternion(own.rotation))) > 1e-12;
      scales = scales || differ(f.scale, own.scale);
    }
    for (const TrsFields& f : fields) {
      if (translates) channel.translations.push_back(f.translation);
      if (rotates) channel.rotations.push_back(f.rotation);
      if (scales) channel.scales.push_back(f.scale);
    }
    if (translates || rotates || scales) result.channels.push_back(std::move(channel));
  }
  if (!result.channels.empty()) scene.animations.push_back(std::move(result));
}

}  // namespace phigs::exporting
