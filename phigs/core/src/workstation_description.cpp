// The workstation description table inquiries: each reads the description a workstation type
// was registered with, after the checks the standard lists for it.
#include <phigs/phigs.hpp>
#include <phigs/workstation_description.hpp>

#include <algorithm>
#include <limits>

namespace phigs {

namespace {
bool hasOutput(WorkstationCategory c) noexcept {
  return c == WorkstationCategory::Output || c == WorkstationCategory::Outin || c == WorkstationCategory::Mo;
}
bool hasInput(WorkstationCategory c) noexcept {
  return c == WorkstationCategory::Input || c == WorkstationCategory::Outin;
}
}  // namespace

Inquiry<const WorkstationDescription*> Phigs::describedType(const std::string& type, ErrorCode noOutput,
                                                            bool needsDisplay) const {
  const auto it = factories_.find(type);
  if (it == factories_.end()) return {ErrorCode::WorkstationTypeInvalid, nullptr};
  const WorkstationDescription& d = *it->second.description;
  // 57 is the MI check alone; 59 asks for any output capability.
  const bool refused =
      noOutput == ErrorCode::WorkstationCategoryMI ? d.category == WorkstationCategory::Mi : !hasOutput(d.category);
  if (noOutput != ErrorCode::None && refused) return {noOutput, nullptr};
  if (needsDisplay && d.category == WorkstationCategory::Mo) return {ErrorCode::WorkstationCategoryMO, nullptr};
  return {ErrorCode::None, &d};
}

namespace {
/// An inquiry's answer read from the description, or its error.
template <class T, class Read>
Inquiry<T> answer(const Inquiry<const WorkstationDescription*>& d, Read read) {
  if (!d) return {d.error, {}};
  return {ErrorCode::None, read(*d.value)};
}
}  // namespace

PhigsFacilities Phigs::inquirePhigsFacilities() const {
  PhigsFacilities f;
  f.maxOpenWorkstations = maxOpenWorkstations;
  f.maxOpenArchiveFiles = maxOpenArchiveFiles;
  f.availableNames = NameSet::capacity;
  f.characterSets = {0};  // text is ASCII: the fonts draw its printable characters
  // INCREMENTAL SPATIAL SEARCH takes filter lists of any length (they are vectors): the largest
  // length an int can say.
  f.maxNormalFilterListLength = std::numeric_limits<int>::max();
  f.maxInvertedFilterListLength = std::numeric_limits<int>::max();
  return f;
}

Inquiry<const WorkstationDescription*> Phigs::inquireWorkstationDescription(const std::string& type) const {
  return describedType(type, ErrorCode::None, false);
}

Inquiry<WorkstationCategory> Phigs::inquireWorkstationCategory(const std::string& type) const {
  return answer<WorkstationCategory>(describedType(type, ErrorCode::None, false),
                                     [](const auto& x) { return x.category; });
}

Inquiry<WorkstationClassification> Phigs::inquireWorkstationClassification(const std::string& type) const {
  return answer<WorkstationClassification>(describedType(type, ErrorCode::WorkstationNoOutput, false),
                                           [](const auto& x) { return x.classification; });
}

Inquiry<DisplaySpaceSize> Phigs::inquireDisplaySpaceSize3(const std::string& type) const {
  return answer<DisplaySpaceSize>(describedType(type, ErrorCode::WorkstationCategoryMI, false),
                                  [](const auto& x) { return x.displaySpace; });
}

Inquiry<int> Phigs::inquireNumberOfDisplayPrioritiesSupported(const std::string& type) const {
  return answer<int>(describedType(type, ErrorCode::WorkstationNoOutput, true),
                     [](const auto& x) { return x.displayPriorities; });
}

Inquiry<StateTableLengths> Phigs::inquireWorkstationStateTableLengths(const std::string& type) const {
  return answer<StateTableLengths>(describedType(type, ErrorCode::WorkstationNoOutput, false),
                                   [](const auto& x) { return x.tableLengths; });
}

Inquiry<WorkstationAttributeDynamics> Phigs::inquireDynamicsOfWorkstationAttributes(const std::string& type) const {
  return answer<WorkstationAttributeDynamics>(describedType(type, ErrorCode::WorkstationNoOutput, false),
                                              [](const auto& x) { return x.attributeDynamics; });
}

Inquiry<HlhsrFacilities> Phigs::inquireHlhsrFacilities(const std::string& type) const {
  return answer<HlhsrFacilities>(describedType(type, ErrorCode::WorkstationNoOutput, false),
                                 [](const auto& x) { return x.hlhsr; });
}

Inquiry<ColourModelFacilities> Phigs::inquireColourModelFacilities(const std::string& type) const {
  return answer<ColourModelFacilities>(describedType(type, ErrorCode::WorkstationNoOutput, false), [](const auto& x) {
    return ColourModelFacilities{x.colourModels, x.defaultColourModel};
  });
}

Inquiry<StructureDynamics> Phigs::inquireDynamicsOfStructures(const std::string& type) const {
  return answer<StructureDynamics>(describedType(type, ErrorCode::WorkstationNoOutput, false),
                                   [](const auto& x) { return x.structureDynamics; });
}

Inquiry<std::pair<DeferralMode, ModificationMode>> Phigs::inquireDefaultDisplayUpdateState(
    const std::string& type) const {
  return answer<std::pair<DeferralMode, ModificationMode>>(describedType(type, ErrorCode::WorkstationNoOutput, false),
                                                           [](const auto& x) {
                                                             return std::pair{x.defaultDeferral, x.defaultModification};
                                                           });
}

Inquiry<int> Phigs::inquireViewFacilities(const std::string& type) const {
  return answer<int>(describedType(type, ErrorCode::WorkstationCategoryMI, true),
                     [](const auto& x) { return static_cast<int>(x.predefinedViews.size()); });
}

Inquiry<ViewRepresentation3> Phigs::inquirePredefinedViewRepresentation(const std::string& type, int index) const {
  const auto r = describedType(type, ErrorCode::WorkstationCategoryMI, false);
  if (!r) return {r.error, {}};
  const WorkstationDescription* d = r.value;
  if (index < 0) return {ErrorCode::ViewIndexInvalid, {}};
  if (index >= static_cast<int>(d->predefinedViews.size())) return {ErrorCode::RepresentationNotDefined, {}};
  if (d->category == WorkstationCategory::Mo) return {ErrorCode::WorkstationCategoryMO, {}};
  return {ErrorCode::None, d->predefinedViews[static_cast<std::size_t>(index)]};
}

Inquiry<ColourFacilities> Phigs::inquireColourFacilities(const std::string& type) const {
  return answer<ColourFacilities>(describedType(type, ErrorCode::WorkstationNoOutput, false), [](const auto& x) {
    return ColourFacilities{x.colours, x.colourAvailability, static_cast<int>(x.predefinedColours.size()),
                            srgbPrimaries};
  });
}

Inquiry<Colour> Phigs::inquirePredefinedColourRepresentation(const std::string& type, int index) const {
  const auto r = describedType(type, ErrorCode::WorkstationNoOutput, false);
  if (!r) return {r.error, {}};
  const WorkstationDescription* d = r.value;
  if (index < 0) return {ErrorCode::ColourIndexInvalid, {}};
  if (index >= static_cast<int>(d->predefinedColours.size())) return {ErrorCode::RepresentationNotPredefined, {}};
  return {ErrorCode::None, d->predefinedColours[static_cast<std::size_t>(index)]};
}

Inquiry<int> Phigs::inquirePatternFacilities(const std::string& type) const {
  return answer<int>(describedType(type, ErrorCode::WorkstationNoOutput, true),
                     [](const auto& x) { return static_cast<int>(x.predefinedPatterns.size()); });
}

Inquiry<PatternRepresentation> Phigs::inquirePredefinedPatternRepresentation(const std::string& type, int index) const {
  const auto r = describedType(type, ErrorCode::WorkstationNoOutput, false);
  if (!r) return {r.error, {}};
  const WorkstationDescription* d = r.value;
  if (index < 1) return {ErrorCode::PatternIndexInvalid, {}};
  if (index > static_cast<int>(d->predefinedPatterns.size())) return {ErrorCode::RepresentationNotPredefined, {}};
  return {ErrorCode::None, d->predefinedPatterns[static_cast<std::size_t>(index - 1)]};
}

Inquiry<AnnotationFacilities> Phigs::inquireAnnotationFacilities(const std::string& type) const {
  return answer<AnnotationFacilities>(describedType(type, ErrorCode::WorkstationNoOutput, true),
                                      [](const auto& x) { return x.annotation; });
}

Inquiry<std::vector<int>> Phigs::inquireListOfAvailableGeneralizedDrawingPrimitives3(const std::string& type) const {
  return answer<std::vector<int>>(describedType(type, ErrorCode::WorkstationNoOutput, true),
                                  [](const auto& x) { return x.generalizedDrawingPrimitives; });
}

Inquiry<std::vector<GdpAttributeSet>> Phigs::inquireGeneralizedDrawingPrimitive3(const std::string& type,
                                                                                 int identifier) const {
  const auto r = describedType(type, ErrorCode::WorkstationNoOutput, true);
  if (!r) return {r.error, {}};
  const std::vector<int>& listed = r.value->generalizedDrawingPrimitives;
  const RegisteredGdp* g = registeredGdp(identifier);
  if (!g || std::find(listed.begin(), listed.end(), identifier) == listed.end())
    return {ErrorCode::GdpNotAvailable, {}};
  const auto sets = g->attributeSets();
  return {ErrorCode::None, {sets.begin(), sets.end()}};
}

Inquiry<std::vector<int>> Phigs::inquireListOfAvailableGeneralizedStructureElements(const std::string& type) const {
  const auto r = describedType(type, ErrorCode::None, false);
  if (!r) return {r.error, {}};
  std::vector<int> out;
  for (const RegisteredGse& g : registeredGses()) out.push_back(g.identifier);
  return {ErrorCode::None, out};
}

std::vector<int> typesUpTo(int count) {
  std::vector<int> types;
  for (int t = 1; t <= count; ++t) types.push_back(t);
  return types;
}

std::vector<TextFontPrecision> everyFontPrecision() {
  std::vector<TextFontPrecision> pairs;
  for (int font = 1; font <= textFontCount; ++font)
    for (TextPrecision p : {TextPrecision::String, TextPrecision::Char, TextPrecision::Stroke})
      pairs.push_back({font, p});
  return pairs;
}

namespace {
/// A facilities answer: the description's, with the number of predefined bundles of `table`.
template <class Facilities, class Table>
Inquiry<Facilities> facilities(const Inquiry<const WorkstationDescription*>& d, Facilities WorkstationDescription::*f,
                               Table BundleTables::*table) {
  if (!d) return {d.error, {}};
  Facilities out = d.value->*f;
  out.predefinedIndices = static_cast<int>((d.value->predefinedBundles.*table).size());
  return {ErrorCode::None, std::move(out)};
}

/// A predefined bundle: 100 below index 1, 102 for an index the type does not predefine.
template <class Bundle>
Inquiry<Bundle> predefined(const Inquiry<const WorkstationDescription*>& d, std::map<int, Bundle> BundleTables::*table,
                           int index) {
  if (!d) return {d.error, {}};
  if (index < 1) return {ErrorCode::BundleIndexInvalid, {}};
  const std::map<int, Bundle>& entries = d.value->predefinedBundles.*table;
  const auto it = entries.find(index);
  if (it == entries.end()) return {ErrorCode::RepresentationNotPredefined, {}};
  return {ErrorCode::None, it->second};
}
}  // namespace

Inquiry<LineFacilities> Phigs::inquirePolylineFacilities(const std::string& type) const {
  return facilities(describedType(type, ErrorCode::WorkstationNoOutput, true),
                    &WorkstationDescription::polylineFacilities, &BundleTables::polyline);
}
Inquiry<PolymarkerFacilities> Phigs::inquirePolymarkerFacilities(const std::string& type) const {
  return facilities(describedType(type, ErrorCode::WorkstationNoOutput, true),
                    &WorkstationDescription::polymarkerFacilities, &BundleTables::polymarker);
}
Inquiry<TextFacilities> Phigs::inquireTextFacilities(const std::string& type) const {
  return facilities(describedType(type, ErrorCode::WorkstationNoOutput, true), &WorkstationDescription::textFacilities,
                    &BundleTables::text);
}
Inquiry<InteriorFacilities> Phigs::inquireInteriorFacilities(const std::string& type) const {
  return facilities(describedType(type, ErrorCode::WorkstationNoOutput, true),
                    &WorkstationDescription::interiorFacilities, &BundleTables::interior);
}
Inquiry<LineFacilities> Phigs::inquireEdgeFacilities(const std::string& type) const {
  return facilities(describedType(type, ErrorCode::WorkstationNoOutput, true), &WorkstationDescription::edgeFacilities,
                    &BundleTables::edge);
}

Inquiry<TextExtent> Phigs::inquireTextExtent(const std::string& type, const TextExtentRequest& request) const {
  const auto r = describedType(type, ErrorCode::WorkstationNoOutput, true);
  if (!r) return {r.error, {}};
  const WorkstationDescription& d = *r.value;
  const auto& pairs = d.textFacilities.fontPrecisions;
  if (std::ranges::none_of(pairs, [&](const TextFontPrecision& p) { return p.font == request.font; }))
    return {ErrorCode::FontNotAvailable, {}};
  if (request.text.empty()) return {ErrorCode::None, {}};
  if (!d.textExtent) return {ErrorCode::NoFontMetrics, {}};
  return {ErrorCode::None, d.textExtent(request)};
}

Inquiry<PolylineBundle> Phigs::inquirePredefinedPolylineRepresentation(const std::string& type, int index) const {
  return predefined(describedType(type, ErrorCode::WorkstationNoOutput, false), &BundleTables::polyline, index);
}
Inquiry<PolymarkerBundle> Phigs::inquirePredefinedPolymarkerRepresentation(const std::string& type, int index) const {
  return predefined(describedType(type, ErrorCode::WorkstationNoOutput, false), &BundleTables::polymarker, index);
}
Inquiry<TextBundle> Phigs::inquirePredefinedTextRepresentation(const std::string& type, int index) const {
  return predefined(describedType(type, ErrorCode::WorkstationNoOutput, false), &BundleTables::text, index);
}
Inquiry<InteriorBundle> Phigs::inquirePredefinedInteriorRepresentation(const std::string& type, int index) const {
  return predefined(describedType(type, ErrorCode::WorkstationNoOutput, false), &BundleTables::interior, index);
}
Inquiry<EdgeBundle> Phigs::inquirePredefinedEdgeRepresentation(const std::string& type, int index) const {
  return predefined(describedType(type, ErrorCode::WorkstationNoOutput, false), &BundleTables::edge, index);
}

Inquiry<std::array<int, 6>> Phigs::inquireNumberOfAvailableLogicalInputDevices(const std::string& type) const {
  const auto r = describedType(type, ErrorCode::None, false);
  if (!r) return {r.error, {}};
  const WorkstationDescription* d = r.value;
  if (!hasInput(d->category)) return {ErrorCode::WorkstationNotInput, {}};
  return {ErrorCode::None, d->inputDevices};
}

Inquiry<DefaultDeviceData> Phigs::inquireDefaultDeviceData(const std::string& type, InputClass c, int device) const {
  const Inquiry<std::array<int, 6>> counts = inquireNumberOfAvailableLogicalInputDevices(type);
  if (!counts) return {counts.error, {}};
  const int index = static_cast<int>(c) - 1;
  if (index < 0 || index >= 6 || device < 1 || device > counts.value[static_cast<std::size_t>(index)])
    return {ErrorCode::InputDeviceNotAvailable, {}};
  const InputDeviceState state = initialDeviceState(c);
  return {ErrorCode::None, DefaultDeviceData{state.initial, {availablePromptEchoType}, state.echoVolume, state.data}};
}

}  // namespace phigs
