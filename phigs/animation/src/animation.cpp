#include <phigs/animation/animation.hpp>

#include <algorithm>
#include <cmath>
#include <set>
#include <type_traits>

namespace phigs::animation {

const char* toString(TransformField field) noexcept {
  switch (field) {
    case TransformField::Translation:
      return "translation";
    case TransformField::Rotation:
      return "rotation";
    case TransformField::Scale:
      return "scale";
    case TransformField::ScaleOrientation:
      return "scale orientation";
    case TransformField::Centre:
      return "centre";
    case TransformField::TranslationX:
      return "translation.x";
    case TransformField::TranslationY:
      return "translation.y";
    case TransformField::TranslationZ:
      return "translation.z";
    case TransformField::ScaleX:
      return "scale.x";
    case TransformField::ScaleY:
      return "scale.y";
    case TransformField::ScaleZ:
      return "scale.z";
    case TransformField::UniformScale:
      return "uniform scale";
    case TransformField::RotationAngle:
      return "rotation angle";
  }
  return "?";
}

ValueType fieldType(TransformField field) noexcept {
  switch (field) {
    case TransformField::Translation:
    case TransformField::Scale:
    case TransformField::Centre:
      return ValueType::Vector;
    case TransformField::Rotation:
    case TransformField::ScaleOrientation:
      return ValueType::Rotation;
    default:
      return ValueType::Scalar;
  }
}

namespace {

/// The position (1-based) of the element right after the first LABEL `label`, or 0.
int elementAfterLabel(const Structure& s, int label) {
  const auto& elements = s.elements();
  for (std::size_t i = 0; i + 1 < elements.size(); ++i)
    if (const auto* l = std::get_if<Label>(&elements[i]); l && l->label == label) return static_cast<int>(i + 2);
  return 0;
}

bool isTransformation(const Element& e) {
  return std::holds_alternative<SetLocalTransformation3>(e) || std::holds_alternative<SetLocalTransformation>(e) ||
         std::holds_alternative<SetGlobalTransformation3>(e) || std::holds_alternative<SetGlobalTransformation>(e);
}

/// The x-y part of a 4×4 (rows and columns 0, 1 and 3) as a 2D 3×3.
Matrix3 planar(const Matrix4& m) {
  Matrix3 out(1.0);
  const int rc[3] = {0, 1, 3};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out[c][r] = entry(m, rc[r], rc[c]);
  return out;
}

/// The element holding `m` in place of `original` (same type, compose type kept), named `name`.
Element withMatrix(const Element& original, const Matrix4& m, const std::string& name) {
  return std::visit(
      [&](const auto& e) -> Element {
        using T = std::decay_t<decltype(e)>;
        if constexpr (std::is_same_v<T, SetLocalTransformation3>)
          return SetLocalTransformation3{m, e.compose, name};
        else if constexpr (std::is_same_v<T, SetLocalTransformation>)
          return SetLocalTransformation{planar(m), e.compose, name};
        else if constexpr (std::is_same_v<T, SetGlobalTransformation3>)
          return SetGlobalTransformation3{m, name};
        else if constexpr (std::is_same_v<T, SetGlobalTransformation>)
          return SetGlobalTransformation{planar(m), name};
        else
          return e;
      },
      original);
}

void setField(TransformFields& f, Vector3& axis, TransformField field, const Value& v) {
  switch (field) {
    case TransformField::Translation:
      f.translation = std::get<Vector3>(v);
      break;
    case TransformField::Rotation:
      f.rotation = std::get<Quaternion>(v);
      break;
    case TransformField::Scale:
      f.scale = std::get<Vector3>(v);
      break;
    case TransformField::ScaleOrientation:
      f.scaleOrientation = std::get<Quaternion>(v);
      break;
    case TransformField::Centre:
      f.centre = std::get<Vector3>(v);
      break;
    case TransformField::TranslationX:
      f.translation.x = std::get<double>(v);
      break;
    case TransformField::TranslationY:
      f.translation.y = std::get<double>(v);
      break;
    case TransformField::TranslationZ:
      f.translation.z = std::get<double>(v);
      break;
    case TransformField::ScaleX:
      f.scale.x = std::get<double>(v);
      break;
    case TransformField::ScaleY:
      f.scale.y = std::get<double>(v);
      break;
    case TransformField::ScaleZ:
      f.scale.z = std::get<double>(v);
      break;
    case TransformField::UniformScale:
      f.scale = Vector3(std::get<double>(v));
      break;
    case TransformField::RotationAngle:
      f.rotation = fromAxisAngle({axis, std::get<double>(v)});
      break;
  }
}

}  // namespace

void Animation::addNode(const std::string& name, Kind kind, std::size_t index) {
  if (name.empty()) throw AnimationError("an animation node needs a name");
  if (nodes_.contains(name)) throw AnimationError("'" + name + "' is already the name of an animation node");
  nodes_.emplace(name, Node{kind, index});
}

const Animation::Node& Animation::node(const std::string& name) const {
  const auto it = nodes_.find(name);
  if (it == nodes_.end()) throw AnimationError("no animation node is named '" + name + "'");
  return it->second;
}

void Animation::addTimeSensor(const std::string& name, const TimeSensor& sensor) {
  if (!(sensor.cycleInterval > 0) || !std::isfinite(sensor.cycleInterval))
    throw AnimationError(name + ": the cycle interval must be a positive number of seconds");
  if (!std::isfinite(sensor.startTime) || !std::isfinite(sensor.stopTime))
    throw AnimationError(name + ": start and stop times must be finite");
  addNode(name, Kind::SensorNode, sensors_.size());
  sensors_.emplace_back(name, sensor);
}

void Animation::addInterpolator(const std::string& name, Interpolator interpolator) {
  Interpolator checked = makeInterpolator(std::move(interpolator), name);
  addNode(name, Kind::InterpolatorNode, interpolators_.size());
  interpolators_.emplace_back(name, std::move(checked));
}

void Animation::addTransformationTarget(const Phigs& phigs, const std::string& name,
                                        const TransformationTarget& target) {
  const Structure* s = phigs.store().find(target.structure);
  const std::string where = "structure " + std::to_string(toInt(target.structure));
  if (!s) throw AnimationError(name + ": " + where + " does not exist");
  const int at = elementAfterLabel(*s, target.label);
  if (at == 0)
    throw AnimationError(name + ": " + where + " has no LABEL " + std::to_string(target.label) +
                         " followed by an element");
  const Element& e = s->elements()[static_cast<std::size_t>(at - 1)];
  if (!isTransformation(e))
    throw AnimationError(name + ": element " + std::to_string(at) + " of " + where + ", after LABEL " +
                         std::to_string(target.label) + ", is not a SET LOCAL or GLOBAL TRANSFORMATION");
  if (glm::length(target.rotationAxis) == 0) throw AnimationError(name + ": the rotation axis is zero");
  addNode(name, Kind::TransformationNode, transformations_.size());
  transformations_.push_back({name, target, e});
}

const TransformationTarget& Animation::transformationTarget(const std::string& target) const {
  const Node& n = node(target);
  if (n.kind != Kind::TransformationNode) throw AnimationError("'" + target + "' is not a transformation target");
  return transformations_[n.index].target;
}

void Animation::setTargetFields(const std::string& target, const TransformFields& fields, const Vector3& rotationAxis) {
  transformationTarget(target);  // checks that it is one
  if (glm::length(rotationAxis) == 0 || !std::isfinite(glm::length(rotationAxis)))
    throw AnimationError(target + ": the rotation axis must be a non-zero vector");
  TransformationTarget& t = transformations_[node(target).index].target;
  t.fields = fields;
  t.rotationAxis = rotationAxis;
}

void Animation::addColourTarget(const Phigs& phigs, const std::string& name, const ColourTarget& target) {
  const std::string ws = "workstation " + std::to_string(toInt(target.workstation));
  if (!phigs.workstation(target.workstation)) throw AnimationError(name + ": " + ws + " is not open");
  if (target.index < 0 || target.index >= predefinedColourCount)
    throw AnimationError(name + ": colour index " + std::to_string(target.index) + " is not from 0 to " +
                         std::to_string(predefinedColourCount - 1));
  const Inquiry<Colour> now = phigs.inquireColourRepresentation(target.workstation, target.index);
  addNode(name, Kind::ColourNode, colours_.size());
  colours_.push_back({name, target, now.value});
}

ValueType Animation::outputOf(const Node& n) const {
  if (n.kind == Kind::SensorNode) return ValueType::Scalar;  // fraction_changed
  return outputType(interpolators_[n.index].second);
}

bool Animation::reaches(const std::string& from, const std::string& to) const {
  std::vector<std::string> stack{from};
  std::set<std::string> seen;
  while (!stack.empty()) {
    const std::string at = stack.back();
    stack.pop_back();
    if (at == to) return true;
    if (!seen.insert(at).second) continue;
    for (const Route& r : routes_)
      if (r.from == at) stack.push_back(r.to);
  }
  return false;
}

void Animation::route(const std::string& from, const std::string& to) {
  const Node& source = node(from);
  const Node& target = node(to);
  if (source.kind != Kind::SensorNode && source.kind != Kind::InterpolatorNode)
    throw AnimationError("route " + from + " -> " + to + ": '" + from + "' is a target and sends nothing");
  const ValueType sent = outputOf(source);
  ValueType wanted = ValueType::Scalar;
  switch (target.kind) {
    case Kind::SensorNode:
      throw AnimationError("route " + from + " -> " + to + ": a time sensor takes no routes");
    case Kind::InterpolatorNode:
      wanted = ValueType::Scalar;
      break;  // set_fraction
    case Kind::ColourNode:
      wanted = ValueType::Colour;
      break;
    case Kind::TransformationNode:
      throw AnimationError("route " + from + " -> " + to + ": say which field of the transformation it sets");
  }
  if (sent != wanted)
    throw AnimationError("route " + from + " -> " + to + ": '" + from + "' sends a " + toString(sent) + ", '" + to +
                         "' takes a " + toString(wanted));
  if (from == to || reaches(to, from))
    throw AnimationError("route " + from + " -> " + to + ": it would close a cycle of routes");
  routes_.push_back({from, to, std::nullopt});
}

void Animation::route(const std::string& from, const std::string& to, TransformField field) {
  const Node& source = node(from);
  const Node& target = node(to);
  if (source.kind != Kind::SensorNode && source.kind != Kind::InterpolatorNode)
    throw AnimationError("route " + from + " -> " + to + ": '" + from + "' is a target and sends nothing");
  if (target.kind != Kind::TransformationNode)
    throw AnimationError("route " + from + " -> " + to + ": '" + to + "' is not a transformation target");
  const ValueType sent = outputOf(source), wanted = fieldType(field);
  if (sent != wanted)
    throw AnimationError("route " + from + " -> " + to + ": '" + from + "' sends a " + toString(sent) + ", the " +
                         toString(field) + " of '" + to + "' takes a " + toString(wanted));
  routes_.push_back({from, to, field});
}

std::vector<std::string> Animation::interpolatorOrder() const {
  // Kahn's algorithm over the routes between interpolators; ties in the order they were added.
  std::map<std::string, int> incoming;
  for (const auto& [name, p] : interpolators_) incoming[name] = 0;
  for (const Route& r : routes_)
    if (incoming.contains(r.from) && incoming.contains(r.to)) ++incoming[r.to];
  std::vector<std::string> order;
  std::vector<bool> done(interpolators_.size(), false);
  while (order.size() < interpolators_.size()) {
    bool progressed = false;
    for (std::size_t i = 0; i < interpolators_.size(); ++i) {
      const std::string& name = interpolators_[i].first;
      if (done[i] || incoming[name] > 0) continue;
      done[i] = true;
      progressed = true;
      order.push_back(name);
      for (const Route& r : routes_)
        if (r.from == name && incoming.contains(r.to)) --incoming[r.to];
    }
    if (!progressed) break;  // cannot happen: route() refuses cycles
  }
  return order;
}

std::map<std::string, Value> Animation::outputsAt(double time) const {
  std::map<std::string, Value> out;
  for (const auto& [name, sensor] : sensors_) {
    const TimeSensorState s = evaluate(sensor, time);
    if (s.started) out.emplace(name, s.fraction);
  }
  for (const std::string& name : interpolatorOrder()) {
    std::optional<double> fraction;
    for (const Route& r : routes_)  // fan-in: the last route with a value wins
      if (r.to == name)
        if (const auto it = out.find(r.from); it != out.end()) fraction = std::get<double>(it->second);
    if (fraction) out.emplace(name, evaluate(interpolators_[node(name).index].second, *fraction));
  }
  return out;
}

std::map<std::string, Value> Animation::valuesAt(double time) const {
  const std::map<std::string, Value> outputs = outputsAt(time);
  std::map<std::string, Value> values;
  for (const Route& r : routes_) {
    const Node& target = node(r.to);
    if (target.kind != Kind::TransformationNode && target.kind != Kind::ColourNode) continue;
    if (const auto it = outputs.find(r.from); it != outputs.end())
      values.insert_or_assign(r.field ? r.to + "." + toString(*r.field) : r.to, it->second);
  }
  return values;
}

void Animation::apply(Phigs& phigs, double time) const {
  // Check every target first, so that a failure changes nothing.
  std::vector<int> positions;
  for (const BoundTransformation& t : transformations_) {
    const Structure* s = phigs.store().find(t.target.structure);
    const int at = s ? elementAfterLabel(*s, t.target.label) : 0;
    if (at == 0 || s->elements()[static_cast<std::size_t>(at - 1)].index() != t.original.index())
      throw AnimationError(t.name + ": structure " + std::to_string(toInt(t.target.structure)) +
                           " no longer has LABEL " + std::to_string(t.target.label) + " followed by the " +
                           "transformation element it had when the animation was made");
    positions.push_back(at);
  }
  for (const BoundColour& c : colours_)
    if (!phigs.workstation(c.target.workstation))
      throw AnimationError(c.name + ": workstation " + std::to_string(toInt(c.target.workstation)) + " is not open");

  const std::map<std::string, Value> outputs = outputsAt(time);
  const std::optional<StructureId> open = phigs.inquireOpenStructure();
  const int pointer = open ? phigs.inquireElementPointer().value : 0;
  const EditMode mode = phigs.inquireEditMode();
  std::optional<StructureId> nowOpen = open;
  for (std::size_t i = 0; i < transformations_.size(); ++i) {
    const BoundTransformation& t = transformations_[i];
    TransformFields fields = t.target.fields;
    Vector3 axis = t.target.rotationAxis;
    bool reached = false;
    for (const Route& r : routes_)
      if (r.to == t.name)
        if (const auto it = outputs.find(r.from); it != outputs.end()) {
          setField(fields, axis, *r.field, it->second);
          reached = true;
        }
    const Element wanted = reached ? withMatrix(t.original, transformMatrix(fields), t.name) : t.original;
    const Structure* s = phigs.store().find(t.target.structure);
    if (s->elements()[static_cast<std::size_t>(positions[i] - 1)] == wanted) continue;  // already so
    if (nowOpen != t.target.structure) {
      if (nowOpen) phigs.closeStructure();
      phigs.openStructure(t.target.structure);
      nowOpen = t.target.structure;
    }
    phigs.setElementPointer(positions[i]);
    phigs.setEditMode(EditMode::Replace);
    phigs.addElement(wanted);
  }
  if (nowOpen != open) {
    if (nowOpen) phigs.closeStructure();
    if (open) phigs.openStructure(*open);
  }
  if (open) phigs.setElementPointer(pointer);
  phigs.setEditMode(mode);

  for (const BoundColour& c : colours_) {
    Colour wanted = c.original;
    for (const Route& r : routes_)
      if (r.to == c.name)
        if (const auto it = outputs.find(r.from); it != outputs.end()) wanted = std::get<Colour>(it->second);
    if (phigs.inquireColourRepresentation(c.target.workstation, c.target.index).value != wanted)
      phigs.setColourRepresentation(c.target.workstation, c.target.index, wanted);
  }
}

double Animation::naturalDuration() const noexcept {
  double end = 0;
  for (const auto& [name, s] : sensors_) {
    if (!s.enabled || s.loop) continue;
    double stop = s.startTime + s.cycleInterval;
    if (s.stopTime > s.startTime) stop = std::min(stop, s.stopTime);
    end = std::max(end, stop);
  }
  return end;
}

std::vector<std::string> Animation::names() const {
  std::vector<std::string> out;
  for (const auto& [name, n] : nodes_) out.push_back(name);
  return out;
}

}  // namespace phigs::animation
