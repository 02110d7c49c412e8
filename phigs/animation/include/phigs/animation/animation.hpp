#pragma once
/// \file An animation: time sensors, interpolators, targets in the structure store and the
/// routes between them — X3D's event model in PHIGS words ("animation = modification"). Applying
/// it at time T edits the store through the PHIGS editing model (REPLACE of the element after a
/// LABEL, SET COLOUR REPRESENTATION), so traces, archives, picking and incremental workstation
/// updates see an animated value as any other edit. The network at time T is a pure function of
/// the program and T: applying T after any other time gives what applying T alone gives.
#include <phigs/animation/interpolators.hpp>
#include <phigs/animation/time_sensor.hpp>
#include <phigs/animation/transform_fields.hpp>
#include <phigs/phigs.hpp>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace phigs::animation {

/// The field of a transformation target that a route sets.
enum class TransformField {
  Translation,
  Rotation,
  Scale,
  ScaleOrientation,
  Centre,  // X3D Transform's fields
  TranslationX,
  TranslationY,
  TranslationZ,  // one coordinate of them
  ScaleX,
  ScaleY,
  ScaleZ,
  UniformScale,   ///< all three scale factors
  RotationAngle,  ///< the rotation's angle, about the target's rotationAxis
};
/// "translation", …, "translation.x", …, "uniform scale", "rotation angle".
const char* toString(TransformField field) noexcept;
ValueType fieldType(TransformField field) noexcept;

/// A transformation element animated in place: the element right after LABEL `label` in
/// `structure`, which must be a SET LOCAL or GLOBAL TRANSFORMATION (3 or 2D). Its matrix becomes
/// the Transform of `fields`, with the routed fields replaced by their values (a 2D element gets
/// the x-y part: rotations about z, translations and scales in x and y). A local element keeps its
/// compose type; the element is named after the target, so symbolic traces show the name.
struct TransformationTarget {
  StructureId structure{};
  int label = 0;
  TransformFields fields;               ///< the values of the fields no route sets
  Vector3 rotationAxis{0.0, 0.0, 1.0};  ///< the axis RotationAngle turns about
};

/// An entry of a workstation's colour table.
struct ColourTarget {
  WorkstationId workstation{};
  int index = 1;
};

/// One route, as made.
struct Route {
  std::string from, to;
  std::optional<TransformField> field;  ///< set for routes into a transformation target
};

class Animation {
 public:
  /// Nodes have unique, non-empty names. Throw AnimationError.
  void addTimeSensor(const std::string& name, const TimeSensor& sensor);
  void addInterpolator(const std::string& name, Interpolator interpolator);  // validated (makeInterpolator)
  /// The target must exist now: the structure, its LABEL and a transformation element right
  /// after it. That element, as it is now, is what the target is given back at times no route
  /// has reached it (before its sensor starts).
  void addTransformationTarget(const Phigs& phigs, const std::string& name, const TransformationTarget& target);
  /// Sets the fields no route sets, and the axis of `rotation angle`, of a transformation target.
  void setTargetFields(const std::string& target, const TransformFields& fields, const Vector3& rotationAxis);
  /// The fields and rotation axis of a transformation target (AnimationError if it is none).
  const TransformationTarget& transformationTarget(const std::string& target) const;
  /// The workstation must be open and the index valid (0 to 255); its colour now is kept as
  /// for transformation targets.
  void addColourTarget(const Phigs& phigs, const std::string& name, const ColourTarget& target);

  /// A route from a sensor or interpolator to an interpolator's fraction (a scalar) or to a
  /// colour target; the types must match, and a route that would close a cycle is refused.
  void route(const std::string& from, const std::string& to);
  /// A route into a field of a transformation target; the types must match.
  void route(const std::string& from, const std::string& to, TransformField field);

  /// Gives every target its value at `time`, in the order the targets were added (a field
  /// reached by several routes takes the last route's value). Elements already holding their
  /// value are not touched (a still picture re-traverses nothing). The open structure, element
  /// pointer and edit mode are as before. Everything is checked first: a target that is gone
  /// (structure, label or element deleted or changed type, workstation closed) throws
  /// AnimationError and nothing is changed.
  void apply(Phigs& phigs, double time) const;

  /// The values each target receives at `time` (those no route reaches are absent).
  std::map<std::string, Value> valuesAt(double time) const;
  /// When the last non-looping, enabled sensor stops (0 when there is none): the natural length
  /// of a movie of this animation.
  double naturalDuration() const noexcept;
  bool empty() const noexcept { return nodes_.empty(); }
  const std::vector<Route>& routes() const noexcept { return routes_; }
  std::vector<std::string> names() const;

 private:
  enum class Kind { SensorNode, InterpolatorNode, TransformationNode, ColourNode };
  struct Node {
    Kind kind;
    std::size_t index;  // into sensors_, interpolators_, transformations_ or colours_
  };
  struct BoundTransformation {
    std::string name;
    TransformationTarget target;
    Element original;  // the element when the target was added
  };
  struct BoundColour {
    std::string name;
    ColourTarget target;
    Colour original;
  };
  const Node& node(const std::string& name) const;
  void addNode(const std::string& name, Kind kind, std::size_t index);
  ValueType outputOf(const Node& n) const;
  bool reaches(const std::string& from, const std::string& to) const;
  /// Interpolator names in an order where every route runs forwards (routes form a DAG).
  std::vector<std::string> interpolatorOrder() const;
  /// Each node's output at `time`: sensors and the interpolators reached by a started sensor.
  std::map<std::string, Value> outputsAt(double time) const;

  std::map<std::string, Node> nodes_;
  std::vector<std::pair<std::string, TimeSensor>> sensors_;
  std::vector<std::pair<std::string, Interpolator>> interpolators_;
  std::vector<BoundTransformation> transformations_;
  std::vector<BoundColour> colours_;
  std::vector<Route> routes_;
};

}  // namespace phigs::animation
