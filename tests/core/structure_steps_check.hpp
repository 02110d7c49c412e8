#pragma once
// The invariant the store keeps between a structure's elements and its traversal steps,
// checked independently of how the store maintains it (tests only).
#include <phigs/structure_store.hpp>

#include <gtest/gtest.h>

#include <optional>
#include <string>

namespace phigs::test_support {

/// Empty when `s.steps()` and `s.stepMatrices()` are exactly what its elements imply, else the
/// first difference.
inline std::string stepsMismatch(const Structure& s) {
  using Kind = TraversalStep::Kind;
  if (s.steps().size() != s.size()) return "step count differs from element count";
  std::size_t slot = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Element& e = s.elements()[i];
    const TraversalStep& step = s.steps()[i];
    const std::string at = "element " + std::to_string(i + 1) + ": ";
    std::optional<Matrix4> matrix;
    Kind kind = isOutputPrimitive(typeOf(e)) ? Kind::Primitive : Kind::Attribute;
    ComposeType compose = ComposeType::Replace;
    if (const auto* x = std::get_if<SetLocalTransformation3>(&e)) {
      kind = Kind::LocalTransformation, matrix = x->matrix, compose = x->compose;
    } else if (const auto* x2 = std::get_if<SetLocalTransformation>(&e)) {
      kind = Kind::LocalTransformation, matrix = expand2D(x2->matrix), compose = x2->compose;
    } else if (const auto* g = std::get_if<SetGlobalTransformation3>(&e)) {
      kind = Kind::GlobalTransformation, matrix = g->matrix;
    } else if (const auto* g2 = std::get_if<SetGlobalTransformation>(&e)) {
      kind = Kind::GlobalTransformation, matrix = expand2D(g2->matrix);
    } else if (const auto* x3 = std::get_if<ExecuteStructure>(&e)) {
      kind = Kind::Execute;
      if (step.child() != x3->structure) return at + "EXECUTE target differs";
    } else if (std::holds_alternative<Label>(e) || std::holds_alternative<ApplicationData>(e)) {
      kind = Kind::Passive;
    } else if (std::holds_alternative<SetModellingClippingVolume3>(e) ||
               std::holds_alternative<SetModellingClippingVolume>(e) ||
               std::holds_alternative<RestoreModellingClippingVolume>(e)) {
      kind = Kind::ModellingClipping;
    }
    if (step.kind != kind) return at + "kind differs";
    if (kind == Kind::LocalTransformation && step.compose() != compose) return at + "compose type differs";
    if (matrix) {
      if (step.value != slot)
        return at + "matrix slot " + std::to_string(step.value) + ", expected " + std::to_string(slot);
      if (slot >= s.stepMatrices().size() || s.stepMatrices()[slot] != *matrix) return at + "matrix differs";
      ++slot;
    }
  }
  if (slot != s.stepMatrices().size()) return "extra step matrices";
  return {};
}

}  // namespace phigs::test_support
