// The animation statements: time sensors, interpolators, targets and routes (docs/animation.md,
// docs/script.md "Animation"). They build the interpreter's animation::Animation; APPLY
// ANIMATION edits the store with its values at a time, PRINT ANIMATION shows them.
#include "animation_statements.hpp"

#include <phigs/script/archive.hpp>

#include <numbers>
#include <ostream>
#include <type_traits>
#include <variant>

namespace phigs::script {

namespace {

using Args = std::vector<Expr>;
using namespace phigs::animation;

/// A node name: a bare word (clock, elbow) or a string.
std::string nodeName(const Expr& e) {
  if (e.kind == Expr::Kind::Name || e.kind == Expr::Kind::String) return e.text;
  throw ScriptError(e.where, "expected the name of an animation node (a word such as clock, or a string)");
}

/// The items of a list argument: a tuple's items, or the argument itself.
std::vector<Expr> items(const Expr& e) {
  if (e.kind == Expr::Kind::Tuple) return e.items;
  return {e};
}

std::vector<double> numbers(const Interpreter& in, const Expr& e) {
  std::vector<double> out;
  for (const Expr& item : items(e)) out.push_back(in.number(item));
  return out;
}

std::vector<double> angles(const Interpreter& in, const Expr& e) {
  std::vector<double> out;
  for (const Expr& item : items(e)) out.push_back(in.angle(item));
  return out;
}

/// A list of n-tuples; a single n-tuple is a list of one.
std::vector<Expr> tuples(const Expr& e, std::size_t n, const char* what) {
  const bool single = e.kind == Expr::Kind::Tuple && !e.items.empty() && e.items[0].kind != Expr::Kind::Tuple;
  std::vector<Expr> out = single ? std::vector<Expr>{e} : items(e);
  for (const Expr& t : out)
    if (t.kind != Expr::Kind::Tuple || t.items.size() != n)
      throw ScriptError(t.where, std::string("expected ") + what + ": a tuple of " + std::to_string(n) + " numbers");
  return out;
}

Vector3 vector3(const Interpreter& in, const Expr& t) {
  return {in.number(t.items[0]), in.number(t.items[1]), in.number(t.items[2])};
}

std::vector<Vector3> vectors(const Interpreter& in, const Expr& e, const char* what) {
  std::vector<Vector3> out;
  for (const Expr& t : tuples(e, 3, what)) out.push_back(vector3(in, t));
  return out;
}

/// (x, y, z, angle): an axis and an angle (degrees unless written with rad).
AxisAngle rotation(const Interpreter& in, const Expr& t) { return {vector3(in, t), in.angle(t.items[3])}; }

std::vector<AxisAngle> rotations(const Interpreter& in, const Expr& e) {
  std::vector<AxisAngle> out;
  for (const Expr& t : tuples(e, 4, "a rotation (x, y, z, angle)")) out.push_back(rotation(in, t));
  return out;
}

/// Runs `f`, turning an animation error into a located script error.
template <class F>
void located(const Interpreter& in, F&& f) {
  try {
    f();
  } catch (const AnimationError& e) {
    throw ScriptError(in.statementLocation(), e.what());
  }
}

void addInterpolator(Interpreter& in, const Expr& name, Interpolator p) {
  located(in, [&] { in.animation().addInterpolator(nodeName(name), std::move(p)); });
}

TransformField routedField(const Interpreter& in, const Expr& e) {
  static constexpr TransformField fields[] = {
      TransformField::Translation,      TransformField::Rotation,     TransformField::Scale,
      TransformField::ScaleOrientation, TransformField::Centre,       TransformField::TranslationX,
      TransformField::TranslationY,     TransformField::TranslationZ, TransformField::ScaleX,
      TransformField::ScaleY,           TransformField::ScaleZ,       TransformField::UniformScale,
      TransformField::RotationAngle};
  return fields[in.keyword(e,
                           {{"TRANSLATION"},
                            {"ROTATION"},
                            {"SCALE"},
                            {"SCALE_ORIENTATION"},
                            {"CENTRE", "CENTER"},
                            {"TRANSLATION_X"},
                            {"TRANSLATION_Y"},
                            {"TRANSLATION_Z"},
                            {"SCALE_X"},
                            {"SCALE_Y"},
                            {"SCALE_Z"},
                            {"UNIFORM_SCALE"},
                            {"ROTATION_ANGLE"}},
                           "transformation field")];
}

std::string text(const Value& v) {
  const auto n = [](double x) { return exactNumber(x); };
  return std::visit(
      [&](const auto& x) -> std::string {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, double>)
          return n(x);
        else if constexpr (std::is_same_v<T, Vector3>)
          return "(" + n(x.x) + ", " + n(x.y) + ", " + n(x.z) + ")";
        else if constexpr (std::is_same_v<T, Colour>)
          return "(" + n(x.red) + ", " + n(x.green) + ", " + n(x.blue) + ")";
        else {
          const AxisAngle r = toAxisAngle(x);
          return "(" + n(r.axis.x) + ", " + n(r.axis.y) + ", " + n(r.axis.z) + ", " +
                 n(r.angle * 180 / std::numbers::pi) + " deg)";
        }
      },
      v);
}

}  // namespace

void addAnimationStatements(std::map<std::string, StatementInfo>& t) {
  auto add = [&t](std::string name, std::size_t min, std::size_t max, std::string parameters,
                  StatementInfo::Handler run) {
    t.emplace(std::move(name), StatementInfo{min, max, std::move(parameters), run});
  };
  add("TIME SENSOR", 2, 6, "name, cycle interval [, start time [, stop time [, LOOP | NOLOOP [, ENABLED | DISABLED]]]]",
      [](Interpreter& in, const Args& a) {
        TimeSensor s;
        s.cycleInterval = in.number(a[1]);
        if (a.size() > 2) s.startTime = in.number(a[2]);
        if (a.size() > 3) s.stopTime = in.number(a[3]);
        if (a.size() > 4) s.loop = in.keyword(a[4], {{"LOOP"}, {"NOLOOP"}}, "loop flag") == 0;
        if (a.size() > 5) s.enabled = in.keyword(a[5], {{"ENABLED"}, {"DISABLED"}}, "enabled flag") == 0;
        located(in, [&] { in.animation().addTimeSensor(nodeName(a[0]), s); });
      });
  add("SCALAR INTERPOLATOR", 3, 3, "name, keys, values", [](Interpreter& in, const Args& a) {
    addInterpolator(in, a[0], ScalarInterpolator{numbers(in, a[1]), numbers(in, a[2])});
  });
  add("ANGLE INTERPOLATOR", 3, 3, "name, keys, angles", [](Interpreter& in, const Args& a) {
    addInterpolator(in, a[0], ScalarInterpolator{numbers(in, a[1]), angles(in, a[2])});
  });
  add("POSITION INTERPOLATOR", 3, 3, "name, keys, positions", [](Interpreter& in, const Args& a) {
    addInterpolator(in, a[0], PositionInterpolator{numbers(in, a[1]), vectors(in, a[2], "a position (x, y, z)")});
  });
  add("COLOUR INTERPOLATOR", 3, 3, "name, keys, colours", [](Interpreter& in, const Args& a) {
    std::vector<Colour> colours;
    for (const Vector3& c : vectors(in, a[2], "a colour (red, green, blue)")) colours.push_back({c.x, c.y, c.z});
    addInterpolator(in, a[0], ColourInterpolator{numbers(in, a[1]), colours});
  });
  add("ORIENTATION INTERPOLATOR", 3, 3, "name, keys, rotations", [](Interpreter& in, const Args& a) {
    addInterpolator(in, a[0], OrientationInterpolator{numbers(in, a[1]), rotations(in, a[2])});
  });
  add("SQUAD ORIENTATION INTERPOLATOR", 3, 3, "name, keys, rotations", [](Interpreter& in, const Args& a) {
    addInterpolator(in, a[0], SquadOrientationInterpolator{numbers(in, a[1]), rotations(in, a[2])});
  });
  add("SPLINE POSITION INTERPOLATOR", 3, 4, "name, keys, positions [, (tension, continuity, bias) per key]",
      [](Interpreter& in, const Args& a) {
        SplinePositionInterpolator p{numbers(in, a[1]), vectors(in, a[2], "a position (x, y, z)"), {}};
        if (a.size() > 3)
          for (const Vector3& v : vectors(in, a[3], "(tension, continuity, bias)"))
            p.parameters.push_back({v.x, v.y, v.z});
        addInterpolator(in, a[0], std::move(p));
      });
  add("EULER ORIENTATION INTERPOLATOR", 3, 3, "name, keys, (roll, pitch, yaw) angles",
      [](Interpreter& in, const Args& a) {
        std::vector<Vector3> rpy;
        for (const Expr& e : tuples(a[2], 3, "(roll, pitch, yaw)"))
          rpy.emplace_back(in.angle(e.items[0]), in.angle(e.items[1]), in.angle(e.items[2]));
        addInterpolator(in, a[0], EulerOrientationInterpolator{numbers(in, a[1]), rpy});
      });
  add("TRANSFORMATION TARGET", 3, 3, "name, structure, label", [](Interpreter& in, const Args& a) {
    const TransformationTarget target{StructureId{in.integer(a[1])}, in.integer(a[2]), {}, {0, 0, 1}};
    located(in, [&] { in.animation().addTransformationTarget(in.phigs(), nodeName(a[0]), target); });
  });
  add("SET TARGET FIELD", 3, 3,
      "target, TRANSLATION | SCALE | CENTRE | ROTATION_AXIS (x, y, z) or ROTATION | SCALE_ORIENTATION (x, y, z, angle)",
      [](Interpreter& in, const Args& a) {
        located(in, [&] {
          const std::string name = nodeName(a[0]);
          TransformationTarget target = in.animation().transformationTarget(name);
          const int field = in.keyword(a[1],
                                       {{"TRANSLATION"},
                                        {"SCALE"},
                                        {"CENTRE", "CENTER"},
                                        {"ROTATION_AXIS"},
                                        {"ROTATION"},
                                        {"SCALE_ORIENTATION"}},
                                       "transformation field");
          if (field < 4) {
            const Vector3 v = vector3(in, tuples(a[2], 3, "(x, y, z)")[0]);
            if (field == 0) target.fields.translation = v;
            if (field == 1) target.fields.scale = v;
            if (field == 2) target.fields.centre = v;
            if (field == 3) target.rotationAxis = v;
          } else {
            const Quaternion q = fromAxisAngle(rotation(in, tuples(a[2], 4, "a rotation (x, y, z, angle)")[0]));
            (field == 4 ? target.fields.rotation : target.fields.scaleOrientation) = q;
          }
          in.animation().setTargetFields(name, target.fields, target.rotationAxis);
        });
      });
  add("COLOUR TARGET", 3, 3, "name, workstation, colour index", [](Interpreter& in, const Args& a) {
    const ColourTarget target{WorkstationId{in.integer(a[1])}, in.integer(a[2])};
    located(in, [&] { in.animation().addColourTarget(in.phigs(), nodeName(a[0]), target); });
  });
  add("ROUTE", 2, 3, "from, to [, field]", [](Interpreter& in, const Args& a) {
    located(in, [&] {
      if (a.size() == 3)
        in.animation().route(nodeName(a[0]), nodeName(a[1]), routedField(in, a[2]));
      else
        in.animation().route(nodeName(a[0]), nodeName(a[1]));
    });
  });
  add("APPLY ANIMATION", 1, 1, "time", [](Interpreter& in, const Args& a) {
    const double time = in.number(a[0]);
    located(in, [&] { in.animation().apply(in.phigs(), time); });
  });
  add("PRINT ANIMATION", 1, 1, "time", [](Interpreter& in, const Args& a) {
    const double time = in.number(a[0]);
    in.out() << "ANIMATION AT " << exactNumber(time) << ":";
    const auto values = in.animation().valuesAt(time);
    if (values.empty()) in.out() << " no target reached";
    in.out() << '\n';
    for (const auto& [target, value] : values) in.out() << "  " << target << " = " << text(value) << '\n';
  });
}

}  // namespace phigs::script
