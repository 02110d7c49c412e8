#pragma once
/// \file The program's animation (phigs::animation: time sensors, interpolators, routes into
/// transformation elements) as glTF animation channels on the unfolded scene's nodes.
///
/// The animation edits the store (the element after a LABEL); in the unfolded scene that is a
/// change of the node matrices only, as long as the tree keeps its shape. So the network is
/// applied and unfolded at evenly spaced times, and every node whose matrix changes gets
/// translation, rotation and scale keys at those times (linear, rotations by slerp): exact at
/// the samples, interpolated between them. Colour targets are not exported (glTF core cannot
/// animate a material), nor is an animation whose tree changes shape over time (a matrix that
/// becomes a shear or a projection at some times only): the scene then says so in its warnings.
#include <phigs/animation/animation.hpp>
#include <phigs/export/scene.hpp>

#include <functional>
#include <optional>

namespace phigs::exporting {

/// Which times are sampled: start, start + 1/fps, … up to start + duration.
struct AnimationSampling {
  double start = 0.0;
  double duration = 0.0;          ///< > 0
  double framesPerSecond = 30.0;  ///< > 0
};

/// At most this many samples per animation (a longer one is an ExportError).
inline constexpr std::size_t maxAnimationSamples = 100'000;

/// Adds `animation`, sampled as `sampling` says, to `scene` (which `unfold` made from `phigs`):
/// at every sample time the animation is applied to `phigs` and `unfold` run again. Afterwards
/// the network is the animation at `restoreTime`, or, without one, as before any sensor started.
/// ExportError if the animation cannot be applied (a target has gone).
void addAnimation(Scene& scene, Phigs& phigs, const animation::Animation& animation, const AnimationSampling& sampling,
                  const std::function<Scene(const Phigs&)>& unfold, std::optional<double> restoreTime = std::nullopt);

}  // namespace phigs::exporting
