#include "empty_picture.hpp"

#include <phigs/number_text.hpp>

#include <phigs/traversal_size.hpp>
#include <phigs/traverser.hpp>
#include <phigs/vtk/workstation.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace phigs::cli {

namespace {

/// The NPC bounds of every primitive point, and of those inside their view's clip limits.
class NpcBounds : public TraversalObserver {
 public:
  explicit NpcBounds(const Workstation& ws) : ws_(ws) {}
  TraversalEvents wantedEvents() const override { return TraversalEvents::Primitives; }
  void primitive(const TraversalContext&, const Element& e, const TraversalState& s) override {
    const ViewRepresentation3& view = ws_.view(s.viewIndex);
    const Matrix4 m = view.mapping * view.orientation * s.composite();
    auto add = [&](double x, double y, double z) {
      const glm::dvec4 p = m * glm::dvec4(x, y, z, 1.0);
      if (!(p.w > 0)) return;  // behind the eye
      const glm::dvec3 q(p.x / p.w, p.y / p.w, p.z / p.w);
      all.add(q);
      const Limit3& c = view.clipLimits;
      const bool inside = (!view.xyClip || (q.x >= c.xmin && q.x <= c.xmax && q.y >= c.ymin && q.y <= c.ymax)) &&
                          (!view.backClip || q.z >= c.zmin) && (!view.frontClip || q.z <= c.zmax);
      if (inside) clipped.add(q);
    };
    std::visit(
        [&](const auto& el) {
          if constexpr (requires { el.points; }) {
            for (const auto& p : el.points) {
              if constexpr (requires { p.z; })
                add(p.x, p.y, p.z);
              else
                add(p.x, p.y, 0.0);
            }
          } else if constexpr (requires { el.sets; }) {
            for (const auto& set : el.sets)
              for (const auto& p : set) {
                if constexpr (requires { p.z; })
                  add(p.x, p.y, p.z);
                else
                  add(p.x, p.y, 0.0);
              }
          } else if constexpr (requires { el.referencePoint; }) {
            if constexpr (requires { el.referencePoint.z; })
              add(el.referencePoint.x, el.referencePoint.y, el.referencePoint.z);
            else
              add(el.referencePoint.x, el.referencePoint.y, 0.0);
          } else if constexpr (requires { el.position; }) {
            if constexpr (requires { el.position.z; })
              add(el.position.x, el.position.y, el.position.z);
            else
              add(el.position.x, el.position.y, 0.0);
          }
        },
        e);
  }

  struct Box {
    double min[3] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                     std::numeric_limits<double>::infinity()};
    double max[3] = {-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                     -std::numeric_limits<double>::infinity()};
    std::size_t points = 0;
    void add(const glm::dvec3& q) {
      for (int i = 0; i < 3; ++i) {
        min[i] = std::min(min[i], q[i]);
        max[i] = std::max(max[i], q[i]);
      }
      ++points;
    }
    bool meets(const Limit3& l) const {
      return points > 0 && min[0] <= l.xmax && max[0] >= l.xmin && min[1] <= l.ymax && max[1] >= l.ymin &&
             min[2] <= l.zmax && max[2] >= l.zmin;
    }
    std::string text() const {
      const auto n = [](double v) { return significantText(v); };
      return "x " + n(min[0]) + ".." + n(max[0]) + ", y " + n(min[1]) + ".." + n(max[1]) + ", z " + n(min[2]) + ".." +
             n(max[2]);
    }
  };
  Box all, clipped;

 private:
  const Workstation& ws_;
};

std::string limits(const Limit3& l) {
  const auto n = [](double v) { return significantText(v); };
  return "x " + n(l.xmin) + ".." + n(l.xmax) + ", y " + n(l.ymin) + ".." + n(l.ymax) + ", z " + n(l.zmin) + ".." +
         n(l.zmax);
}

}  // namespace

std::string emptyPictureReason(const Phigs& phigs, const Workstation& ws, const vtk::Image& picture) {
  const Colour bg = ws.realizedColour(0);
  const auto byte = [](double c) { return static_cast<int>(std::lround(std::clamp(c, 0.0, 1.0) * 255.0)); };
  const int background[3] = {byte(bg.red), byte(bg.green), byte(bg.blue)};
  for (std::size_t i = 0; i + 2 < picture.rgb.size(); i += 3)
    for (int c = 0; c < 3; ++c)
      if (std::abs(static_cast<int>(picture.rgb[i + static_cast<std::size_t>(c)]) - background[c]) > 2) return {};
  const std::string name = "workstation " + std::to_string(toInt(ws.id()));
  if (ws.postedStructures().empty())
    return "nothing is posted on " + name + " (POST STRUCTURE (" + std::to_string(toInt(ws.id())) +
           ", id, priority) draws a structure there)";
  // Only networks small enough to be drawn were drawn (the VTK builder sizes them the same way).
  double visits = 0;
  for (const PostedStructure& p : ws.postedStructures())
    visits += traversalSize(phigs.store(), p.structure).elementVisits;
  if (visits > static_cast<double>(vtk::maxDrawnElementVisits))
    return "what is posted is too large to be drawn (see the warnings above)";
  NpcBounds bounds(ws);
  Traverser(phigs.store()).traversePosted(ws, bounds);
  if (bounds.all.points == 0) return "the structures posted on " + name + " contain no output primitives";
  if (bounds.clipped.points == 0)
    return "everything lies outside the view volumes (clip limits) of its views: the geometry spans NPC " +
           bounds.all.text();
  if (!bounds.clipped.meets(ws.window()))
    return "everything lies outside the workstation window (NPC " + limits(ws.window()) + "): the geometry spans NPC " +
           bounds.clipped.text();
  return "what is drawn has the background colour, is invisible, or is refused (see the warnings above)";
}

}  // namespace phigs::cli
