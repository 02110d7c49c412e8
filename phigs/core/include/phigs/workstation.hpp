#pragma once
/// \file The workstation state list (postings, colour and view tables, filters) and the hooks
/// a workstation *device* (trace, VTK, ...) implements. The core owns the state; devices live
/// in other targets and are created through factories registered with `Phigs`.
#include <phigs/bundles.hpp>
#include <phigs/colour_model.hpp>
#include <phigs/matrix.hpp>
#include <phigs/name_set.hpp>
#include <phigs/types.hpp>

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

namespace phigs {

class Phigs;
class InputDevices;
struct OperatorAction;
enum class InputClass : int;

/// A colour in the RGB model, components in [0, 1].
struct Colour {
  double red = 0, green = 0, blue = 0;
  bool operator==(const Colour&) const = default;
};

/// Size of every workstation's predefined colour table (indices 0 to 255).
inline constexpr int predefinedColourCount = 256;
/// The predefined colour of `index` (0 <= index < predefinedColourCount), the table a
/// workstation starts with (docs/vtk.md shows it):
/// - 0 black (background), 1 white (foreground), 2 red, 3 green, 4 blue, 5 yellow, 6 cyan,
///   7 magenta — the colours PHIGS programs traditionally assume;
/// - 8 mid grey, 9 light grey, then 10-15 the dark halves of 2-7 (maroon, dark green, navy,
///   olive, teal, purple);
/// - 16-231 a 6 x 6 x 6 colour cube: index 16 + 36 r + 6 g + b is (r, g, b) / 5, r, g, b in 0..5;
/// - 232-255 a 24-step grey ramp from 0.04 to 0.96, without black and white.
Colour predefinedColour(int index) noexcept;
/// The linear light of an sRGB-encoded component (0..1), as sRGB's transfer function defines it.
double linearFromSrgb(double component) noexcept;
/// Relative luminance as WCAG defines it, 0 black to 1 white: the components are decoded as
/// sRGB values (which is how the workstations display them) and weighted by sRGB's primaries.
double luminance(const Colour& c) noexcept;
/// The WCAG contrast ratio of two colours, 1 (same) to 21 (black on white).
double contrastRatio(const Colour& a, const Colour& b) noexcept;

/// Ppat_rep: a pattern table entry, dx columns (along the first pattern reference vector) by
/// dy rows (along the second) of colour indices; `colours[row * dx + column]`, row 0 and column
/// 0 at the pattern reference point.
struct PatternRepresentation {
  int dx = 1, dy = 1;
  std::vector<int> colours{1};
  bool operator==(const PatternRepresentation&) const = default;
};
/// Pattern 1, which every workstation predefines: a 2 x 2 checkerboard of the foreground
/// (colour 1) and the background (colour 0), colour 1 at the reference point.
PatternRepresentation predefinedPattern();

/// Pview_rep3: a view table entry.
struct ViewRepresentation3 {
  Matrix4 orientation{1.0};
  Matrix4 mapping{1.0};
  Limit3 clipLimits{};
  bool xyClip = true, backClip = true, frontClip = true;
  bool operator==(const ViewRepresentation3&) const = default;
};

/// Pview_rep: a view table entry set in 2D (SET VIEW REPRESENTATION).
struct ViewRepresentation {
  Matrix3 orientation{1.0};
  Matrix3 mapping{1.0};
  Limit2 clipLimits{};
  bool xyClip = true;
  bool operator==(const ViewRepresentation&) const = default;
};

/// The view table entry a 2D representation sets: both matrices embedded as for 2D modelling
/// transformations (z passes through), clipping limits z = [0, 1], and no front or back
/// clipping (a 2D view has no depth to clip).
ViewRepresentation3 expand2D(const ViewRepresentation& view) noexcept;

/// One entry of a workstation's posted list.
struct PostedStructure {
  StructureId structure{};
  double priority = 0.0;
  std::uint64_t sequence = 0;  ///< posting order, breaks priority ties (later = higher)
  bool operator==(const PostedStructure&) const = default;
};

/// Traversal order of postings: ascending priority; among equal priorities, posting order.
struct TraversalOrder {
  bool operator()(const PostedStructure& a, const PostedStructure& b) const noexcept {
    return a.priority != b.priority ? a.priority < b.priority : a.sequence < b.sequence;
  }
};

/// A workstation's posted list: the postings in traversal order (a balanced tree) and an index
/// by structure. POST, UNPOST and a priority change (re-POST) cost O(log n); iterating in
/// traversal order is a walk of the tree.
class PostingList {
 public:
  using const_iterator = std::set<PostedStructure, TraversalOrder>::const_iterator;
  using const_reverse_iterator = std::set<PostedStructure, TraversalOrder>::const_reverse_iterator;

  const_iterator begin() const noexcept { return ordered_.begin(); }
  const_iterator end() const noexcept { return ordered_.end(); }
  const_reverse_iterator rbegin() const noexcept { return ordered_.rbegin(); }
  const_reverse_iterator rend() const noexcept { return ordered_.rend(); }
  std::size_t size() const noexcept { return ordered_.size(); }
  bool empty() const noexcept { return ordered_.empty(); }
  bool contains(StructureId id) const noexcept { return index_.contains(id); }
  /// The posting of `id`, or nullptr if it is not posted.
  const PostedStructure* find(StructureId id) const noexcept;
  /// The postings in traversal order, as a vector (what INQUIRE POSTED STRUCTURES returns).
  std::vector<PostedStructure> toVector() const { return {ordered_.begin(), ordered_.end()}; }

  /// Posts `id` with `priority`, replacing an earlier posting of it: either way it becomes the
  /// latest posting, traversed after every other posting of equal priority.
  void post(StructureId id, double priority);
  /// Removes the posting of `id`; false if it was not posted.
  bool unpost(StructureId id);
  /// Removes every posting; false if there was none.
  bool clear();
  /// Gives `from`'s posting (priority and place in the order) to `to`, which must not be
  /// posted; false if `from` is not posted.
  bool rename(StructureId from, StructureId to);

 private:
  std::set<PostedStructure, TraversalOrder> ordered_;
  std::unordered_map<StructureId, const_iterator> index_;
  std::uint64_t nextSequence_ = 0;
};

/// One level of a pick path: the structure, the pick identifier current there, and the element
/// number (of the EXECUTE element on upper levels, of the picked primitive at the bottom).
struct PickPathItem {
  StructureId structure{};
  int pickIdentifier = 0;
  int element = 0;
  bool operator==(const PickPathItem&) const = default;
};
/// A pick path, root (the posted structure) first.
using PickPath = std::vector<PickPathItem>;

/// Deferral mode of SET DISPLAY UPDATE STATE.
enum class DeferralMode : int { Asap = 0, Bnig = 1, Bnil = 2, Asti = 3, Wait = 4 };
/// Modification mode of SET DISPLAY UPDATE STATE: no immediate visual effect (NIVE), update
/// without regeneration (UWOR), use quick update methods (UQUM).
enum class ModificationMode : int { Nive = 0, Uwor = 1, Uqum = 2 };
/// State of visual representation: the picture shows every change (CORRECT), some change waits
/// for an update (DEFERRED), or is shown approximately (SIMULATED, never here).
enum class VisualState : int { Correct = 0, Deferred = 1, Simulated = 2 };

/// INQUIRE DISPLAY UPDATE STATE.
struct DisplayUpdateState {
  DeferralMode deferral{};
  ModificationMode modification{};
  bool displaySurfaceEmpty = true;
  VisualState visualState = VisualState::Correct;
  bool operator==(const DisplayUpdateState&) const = default;
};

/// INQUIRE HLHSR MODE: the mode the picture is drawn in (current), the one SET HLHSR MODE asked
/// for (requested), and whether the requested one waits for an update (PENDING).
struct HlhsrModeState {
  bool pending = false;
  int current = 0;
  int requested = 0;
  bool operator==(const HlhsrModeState&) const = default;
};

struct WorkstationDescription;

/// A workstation: its state list and the device hooks. Subclasses draw or record.
class Workstation {
 public:
  Workstation(WorkstationId id, std::string type);
  virtual ~Workstation();
  Workstation(const Workstation&) = delete;
  Workstation& operator=(const Workstation&) = delete;

  WorkstationId id() const noexcept { return id_; }
  const std::string& type() const noexcept { return type_; }
  /// The description table of the workstation's type (OPEN WORKSTATION gives it; before that,
  /// the core's default description).
  const WorkstationDescription& description() const noexcept;

  /// Posted structures in traversal order: ascending priority, ties in posting order.
  const PostingList& postedStructures() const noexcept { return posted_; }
  bool isPosted(StructureId id) const noexcept { return posted_.contains(id); }

  /// The colour (sRGB) an index is drawn in: undefined indices use index 1 (ISO). The table holds
  /// sRGB whatever the colour model the entry was given in.
  const Colour& realizedColour(int index) const;
  const std::map<int, Colour>& colourTable() const noexcept { return colours_; }
  /// SET COLOUR MODEL: the model SET and INQUIRE COLOUR REPRESENTATION speak (the description's
  /// default at OPEN WORKSTATION).
  ColourModel colourModel() const noexcept { return colourModel_; }
  /// The pattern used for an index: undefined indices use pattern 1 (ISO).
  const PatternRepresentation& realizedPattern(int index) const;
  const std::map<int, PatternRepresentation>& patternTable() const noexcept { return patterns_; }
  /// The five bundle tables (SET POLYLINE REPRESENTATION ...); a workstation opens with
  /// predefinedBundles().
  const BundleTables& bundleTables() const noexcept { return bundles_; }
  /// The view used for an index: undefined indices use view 0 (ISO).
  const ViewRepresentation3& view(int index) const;
  const std::map<int, ViewRepresentation3>& viewTable() const noexcept { return views_; }

  const Limit3& window() const noexcept { return window_; }
  const Limit3& viewport() const noexcept { return viewport_; }
  const Filter& invisibilityFilter() const noexcept { return invisibility_; }
  const Filter& highlightingFilter() const noexcept { return highlighting_; }
  const Filter& pickFilter() const noexcept { return pick_; }
  DeferralMode deferralMode() const noexcept { return deferral_; }
  ModificationMode modificationMode() const noexcept { return modification_; }
  /// The HLHSR mode the picture is drawn in (0 NONE at OPEN WORKSTATION); SET HLHSR MODE's
  /// request becomes current at the next UPDATE or REDRAW (hlhsrModeState()).
  int hlhsrMode() const noexcept { return hlhsr_.current; }
  const HlhsrModeState& hlhsrModeState() const noexcept { return hlhsr_; }

  // ---- Device hooks (called by Phigs; defaults do nothing)
  /// A structure's content changed (any structure: the device decides if it is visible).
  virtual void structureChanged(StructureId) {}
  /// A REPLACE edit put a transformation element (local or global, 2D or 3D) where one was:
  /// only the matrices under it changed, so a device can move what it drew instead of drawing
  /// it again. The default treats it as any change.
  virtual void transformationReplaced(StructureId id) { structureChanged(id); }
  /// The posted list changed.
  virtual void postingsChanged() {}
  /// A colour/view/bundle table entry, window, viewport or filter changed.
  virtual void representationChanged() {}
  /// UPDATE WORKSTATION: bring the display up to date.
  virtual void update(const Phigs&) {}
  /// REDRAW ALL STRUCTURES: clear and retraverse everything.
  virtual void redraw(const Phigs& phigs) { update(phigs); }
  /// CLOSE WORKSTATION: an implicit update; the device releases its resources.
  virtual void close(const Phigs& phigs) { update(phigs); }
  /// Whether the last UPDATE or REDRAW left the display surface empty (nothing drawn): true by
  /// default, for devices that draw nothing.
  virtual bool displaySurfaceEmpty() const { return true; }
  /// True for devices with a pick input device (category OUTIN).
  virtual bool hasPickDevice() const { return false; }
  /// Picks at a device position (x, y in [0,1], origin lower left): the path of the frontmost
  /// pickable primitive there (honouring the pick filter), or nullopt if nothing is hit.
  virtual std::optional<PickPath> pick(const Phigs&, double /*x*/, double /*y*/) { return std::nullopt; }

  // ---- Input devices (<phigs/input.hpp>)
  /// How many logical input devices of each class (index class - 1) the workstation has: its
  /// description's (none by default: category OUTPUT). Asked once, when the input state is
  /// first used.
  std::array<int, 6> inputDeviceCounts() const;
  /// Display surface size in device units (x, y): the aspect the workstation transformation
  /// keeps, which a device position's inverse needs.
  virtual std::array<double, 2> displaySurfaceSize() const { return {1.0, 1.0}; }
  /// Lets the operator act for up to `seconds` (infinite: no limit) or until `done()`: a window
  /// runs its event loop, whose handlers call performOperatorAction. False when there is no
  /// operator to wait for (the default: a headless workstation, or a window the user closed).
  virtual bool waitForOperator(const std::function<bool()>& /*done*/, double /*seconds*/) { return false; }
  /// Delivers the operator's actions pending now, without waiting (before a SAMPLE).
  virtual void pollOperator() {}
  /// MESSAGE: shows `text` to the operator (the default: the workstation has no one to show it
  /// to, and keeps it for messages()).
  virtual void showMessage(const std::string& text) { messages_.push_back(text); }
  /// The messages showMessage kept, oldest first.
  const std::vector<std::string>& messages() const noexcept { return messages_; }
  /// Several operator actions that are one (a click): the reports their triggers queue in EVENT
  /// mode are simultaneous. False if every one was ignored.
  bool performSimultaneousOperatorActions(const Phigs& phigs, const std::vector<OperatorAction>& actions);
  /// The workstation's input devices (created on first use from inputDeviceCounts()).
  InputDevices& inputDevices();
  const InputDevices& inputDevices() const;
  /// An operator action on this workstation's devices, now: ignored unless the device exists
  /// and is active. False if it was ignored.
  bool performOperatorAction(const Phigs& phigs, const OperatorAction& action);

 protected:
  /// A device that brought its picture up to date by itself (a window's frame, a capture) says
  /// so: no change waits any more (INQUIRE DISPLAY UPDATE STATE's visual state is CORRECT).
  void pictureUpToDate() noexcept;

 private:
  /// OPEN WORKSTATION: the description's predefined tables become the state list's.
  void describe(std::shared_ptr<const WorkstationDescription> description);
  friend class Phigs;
  WorkstationId id_;
  std::string type_;
  PostingList posted_;
  std::map<int, Colour> colours_;
  std::map<int, ViewRepresentation3> views_;
  std::map<int, PatternRepresentation> patterns_;
  BundleTables bundles_ = predefinedBundles();
  Limit3 window_{};
  Limit3 viewport_{};
  Filter invisibility_, highlighting_, pick_;
  DeferralMode deferral_ = DeferralMode::Asap;
  ModificationMode modification_ = ModificationMode::Uqum;
  HlhsrModeState hlhsr_;
  ColourModel colourModel_ = ColourModel::Rgb;
  // The changes the next update shows: every device here draws a change at UPDATE or REDRAW.
  std::set<StructureId> heldBackStructures_;  ///< edited since, maybe not part of the picture
  bool heldBackChange_ = false;               ///< postings or representations changed since
  std::shared_ptr<const WorkstationDescription> description_;
  std::vector<std::string> messages_;
  mutable std::unique_ptr<InputDevices> inputs_;
};

}  // namespace phigs
