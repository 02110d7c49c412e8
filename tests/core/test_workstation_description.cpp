// The workstation description table: each inquiry's answer is what a workstation of the type
// really does (its tables at OPEN, the lengths SET ... REPRESENTATION accepts, its devices),
// and the errors are the standard's, with nothing changed.
#include <phigs/phigs.hpp>
#include <phigs/workstation_description.hpp>

#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using namespace phigs;

constexpr WorkstationId WS{1};

struct Session {
  Phigs ph;
  std::vector<ErrorCode> errors;
  Session() {
    ph.setErrorHandler([this](ErrorCode c, std::string_view) { errors.push_back(c); });
  }
  void add(const std::string& type, const WorkstationDescription& d = {}) {
    ph.registerWorkstationType(
        type, [type](WorkstationId id, const std::string&) { return std::make_unique<Workstation>(id, type); }, d);
  }
  Workstation& ws(WorkstationId id = WS) { return *ph.workstation(id); }
};

WorkstationDescription ofCategory(WorkstationCategory c) {
  WorkstationDescription d;
  d.category = c;
  if (c == WorkstationCategory::Input || c == WorkstationCategory::Outin) d.inputDevices = {1, 2, 0, 0, 1, 0};
  return d;
}

/// Every type inquiry, by name, with the error it gives for `type`.
std::vector<std::pair<std::string, ErrorCode>> errorsOf(const Phigs& ph, const std::string& type) {
  return {
      {"category", ph.inquireWorkstationCategory(type).error},
      {"classification", ph.inquireWorkstationClassification(type).error},
      {"display space", ph.inquireDisplaySpaceSize3(type).error},
      {"priorities", ph.inquireNumberOfDisplayPrioritiesSupported(type).error},
      {"table lengths", ph.inquireWorkstationStateTableLengths(type).error},
      {"attribute dynamics", ph.inquireDynamicsOfWorkstationAttributes(type).error},
      {"structure dynamics", ph.inquireDynamicsOfStructures(type).error},
      {"default update state", ph.inquireDefaultDisplayUpdateState(type).error},
      {"view facilities", ph.inquireViewFacilities(type).error},
      {"predefined view", ph.inquirePredefinedViewRepresentation(type, 0).error},
      {"colour facilities", ph.inquireColourFacilities(type).error},
      {"predefined colour", ph.inquirePredefinedColourRepresentation(type, 0).error},
      {"pattern facilities", ph.inquirePatternFacilities(type).error},
      {"predefined pattern", ph.inquirePredefinedPatternRepresentation(type, 1).error},
      {"annotation facilities", ph.inquireAnnotationFacilities(type).error},
      {"hlhsr facilities", ph.inquireHlhsrFacilities(type).error},
      {"polyline facilities", ph.inquirePolylineFacilities(type).error},
      {"polymarker facilities", ph.inquirePolymarkerFacilities(type).error},
      {"text facilities", ph.inquireTextFacilities(type).error},
      {"interior facilities", ph.inquireInteriorFacilities(type).error},
      {"edge facilities", ph.inquireEdgeFacilities(type).error},
      {"predefined polyline", ph.inquirePredefinedPolylineRepresentation(type, 1).error},
      {"predefined polymarker", ph.inquirePredefinedPolymarkerRepresentation(type, 1).error},
      {"predefined text", ph.inquirePredefinedTextRepresentation(type, 1).error},
      {"predefined interior", ph.inquirePredefinedInteriorRepresentation(type, 1).error},
      {"predefined edge", ph.inquirePredefinedEdgeRepresentation(type, 1).error},
      {"input devices", ph.inquireNumberOfAvailableLogicalInputDevices(type).error},
      {"default locator data", ph.inquireDefaultDeviceData(type, InputClass::Locator, 1).error},
      {"available gdps", ph.inquireListOfAvailableGeneralizedDrawingPrimitives3(type).error},
      {"available gses", ph.inquireListOfAvailableGeneralizedStructureElements(type).error},
  };
}

TEST(WorkstationDescription, AnUnregisteredTypeIsError52ForEveryInquiryAndReportsNothing) {
  Session s;
  s.add("plain");
  ASSERT_EQ(s.ph.openWorkstation(WS, "plain"), ErrorCode::None);
  for (const auto& [inquiry, error] : errorsOf(s.ph, "no such type"))
    EXPECT_EQ(error, ErrorCode::WorkstationTypeInvalid) << inquiry;
  EXPECT_EQ(s.ph.inquireWorkstationDescription("no such type").error, ErrorCode::WorkstationTypeInvalid);
  EXPECT_TRUE(s.errors.empty());  // inquiries never call the handler
  EXPECT_EQ(s.ph.inquireOpenWorkstations(), std::vector<WorkstationId>{WS});
}

TEST(WorkstationDescription, TheCategoryDecidesWhichEntriesATypeHas) {
  Session s;
  s.add("out", ofCategory(WorkstationCategory::Output));
  s.add("in", ofCategory(WorkstationCategory::Input));
  s.add("outin", ofCategory(WorkstationCategory::Outin));
  s.add("mo", ofCategory(WorkstationCategory::Mo));
  s.add("mi", ofCategory(WorkstationCategory::Mi));
  const auto expect = [&](const std::string& type, const std::map<std::string, ErrorCode>& refused) {
    for (const auto& [inquiry, error] : errorsOf(s.ph, type)) {
      const auto it = refused.find(inquiry);
      EXPECT_EQ(error, it == refused.end() ? ErrorCode::None : it->second) << type << ": " << inquiry;
    }
  };
  const auto noInput = ErrorCode::WorkstationNotInput, noOutput = ErrorCode::WorkstationNoOutput,
             mi = ErrorCode::WorkstationCategoryMI, mo = ErrorCode::WorkstationCategoryMO;
  expect("out", {{"input devices", noInput}, {"default locator data", noInput}});
  expect("outin", {});
  expect("in", {{"classification", noOutput},        {"priorities", noOutput},
                {"table lengths", noOutput},         {"attribute dynamics", noOutput},
                {"structure dynamics", noOutput},    {"default update state", noOutput},
                {"colour facilities", noOutput},     {"predefined colour", noOutput},
                {"pattern facilities", noOutput},    {"predefined pattern", noOutput},
                {"annotation facilities", noOutput}, {"polyline facilities", noOutput},
                {"polymarker facilities", noOutput}, {"text facilities", noOutput},
                {"interior facilities", noOutput},   {"edge facilities", noOutput},
                {"predefined polyline", noOutput},   {"predefined polymarker", noOutput},
                {"predefined text", noOutput},       {"predefined interior", noOutput},
                {"predefined edge", noOutput},       {"available gdps", noOutput},
                {"hlhsr facilities", noOutput}});
  expect("mo", {{"priorities", mo},
                {"view facilities", mo},
                {"predefined view", mo},
                {"pattern facilities", mo},
                {"annotation facilities", mo},
                {"available gdps", mo},
                {"polyline facilities", mo},
                {"polymarker facilities", mo},
                {"text facilities", mo},
                {"interior facilities", mo},
                {"edge facilities", mo},
                {"input devices", noInput},
                {"default locator data", noInput}});
  expect("mi", {{"classification", noOutput},
                {"display space", mi},
                {"priorities", noOutput},
                {"table lengths", noOutput},
                {"attribute dynamics", noOutput},
                {"structure dynamics", noOutput},
                {"default update state", noOutput},
                {"view facilities", mi},
                {"predefined view", mi},
                {"colour facilities", noOutput},
                {"predefined colour", noOutput},
                {"pattern facilities", noOutput},
                {"predefined pattern", noOutput},
                {"annotation facilities", noOutput},
                {"available gdps", noOutput},
                {"hlhsr facilities", noOutput},
                {"polyline facilities", noOutput},
                {"polymarker facilities", noOutput},
                {"text facilities", noOutput},
                {"interior facilities", noOutput},
                {"edge facilities", noOutput},
                {"predefined polyline", noOutput},
                {"predefined polymarker", noOutput},
                {"predefined text", noOutput},
                {"predefined interior", noOutput},
                {"predefined edge", noOutput},
                {"input devices", noInput},
                {"default locator data", noInput}});
  EXPECT_EQ(s.ph.inquireWorkstationCategory("mo").value, WorkstationCategory::Mo);
  EXPECT_EQ(s.ph.workstationTypes(), (std::vector<std::string>{"in", "mi", "mo", "out", "outin"}));
}

TEST(WorkstationDescription, ATypeListsTheGdpsItDrawsAndInquireGdpGivesTheirAttributeSetsOr64) {
  Session s;
  s.add("plain");  // draws no GDP: lists none
  WorkstationDescription d;
  d.generalizedDrawingPrimitives = {-2, -9};
  s.add("conics", d);
  EXPECT_TRUE(s.ph.inquireListOfAvailableGeneralizedDrawingPrimitives3("plain").value.empty());
  EXPECT_EQ(s.ph.inquireListOfAvailableGeneralizedDrawingPrimitives3("conics").value, (std::vector<int>{-2, -9}));
  const auto circle = s.ph.inquireGeneralizedDrawingPrimitive3("conics", -2);
  ASSERT_EQ(circle.error, ErrorCode::None);
  EXPECT_EQ(circle.value, (std::vector<GdpAttributeSet>{GdpAttributeSet::Interior, GdpAttributeSet::Edge}));
  EXPECT_EQ(s.ph.inquireGeneralizedDrawingPrimitive3("conics", -9).value,
            std::vector<GdpAttributeSet>{GdpAttributeSet::Polyline});
  // Registered but not drawn by the type, not registered at all, the type without GDPs: 64.
  EXPECT_EQ(s.ph.inquireGeneralizedDrawingPrimitive3("conics", -8).error, ErrorCode::GdpNotAvailable);
  EXPECT_EQ(s.ph.inquireGeneralizedDrawingPrimitive3("conics", 5).error, ErrorCode::GdpNotAvailable);
  EXPECT_EQ(s.ph.inquireGeneralizedDrawingPrimitive3("plain", -2).error, ErrorCode::GdpNotAvailable);
  EXPECT_TRUE(s.ph.inquireGeneralizedDrawingPrimitive3("plain", -2).value.empty());
  EXPECT_EQ(s.ph.inquireGeneralizedDrawingPrimitive3("no such type", -2).error, ErrorCode::WorkstationTypeInvalid);
  EXPECT_EQ(static_cast<int>(ErrorCode::GdpNotAvailable), 64);
  // No GSE is registered: every type lists none.
  EXPECT_TRUE(s.ph.inquireListOfAvailableGeneralizedStructureElements("conics").value.empty());
  EXPECT_TRUE(registeredGses().empty());
  EXPECT_TRUE(s.errors.empty());
}

TEST(WorkstationDescription, SetHlhsrModeTakesTheModesOfTheTypeAndTheirDynamics) {
  Session s;
  WorkstationDescription d;
  d.hlhsr = {{hlhsrIdentifierOff, hlhsrIdentifierOn}, {hlhsrModeNone, hlhsrModeZbuffer}};
  s.add("irg", d);
  d.attributeDynamics.hlhsrMode = Dynamics::Imm;
  s.add("imm", d);
  s.add("core");
  d = {};
  d.hlhsr = {{hlhsrIdentifierOff}, {hlhsrModeNone}};
  s.add("none", d);
  s.add("in", ofCategory(WorkstationCategory::Input));
  EXPECT_EQ(s.ph.inquireHlhsrFacilities("core").value,
            (HlhsrFacilities{{hlhsrIdentifierOff, hlhsrIdentifierOn}, {hlhsrModeNone, hlhsrModeZbuffer}}));
  EXPECT_EQ(s.ph.setHlhsrMode(WS, hlhsrModeNone), ErrorCode::RequiresWorkstationOpen);  // 3: none is open
  EXPECT_EQ(s.ph.inquireHlhsrMode(WS).error, ErrorCode::RequiresWorkstationOpen);
  EXPECT_EQ(s.errors, std::vector<ErrorCode>{ErrorCode::RequiresWorkstationOpen});
  s.errors.clear();
  ASSERT_EQ(s.ph.openWorkstation(WS, "irg"), ErrorCode::None);
  ASSERT_EQ(s.ph.openWorkstation(WorkstationId{2}, "imm"), ErrorCode::None);
  ASSERT_EQ(s.ph.openWorkstation(WorkstationId{3}, "none"), ErrorCode::None);
  ASSERT_EQ(s.ph.openWorkstation(WorkstationId{4}, "in"), ErrorCode::None);
  EXPECT_EQ(s.ph.inquireHlhsrMode(WS).value, HlhsrModeState{});  // NONE at OPEN WORKSTATION
  // IRG: requested now, current at the next UPDATE (or REDRAW).
  EXPECT_EQ(s.ph.setHlhsrMode(WS, hlhsrModeZbuffer), ErrorCode::None);
  EXPECT_EQ(s.ph.inquireHlhsrMode(WS).value, (HlhsrModeState{true, hlhsrModeNone, hlhsrModeZbuffer}));
  EXPECT_EQ(s.ws().hlhsrMode(), hlhsrModeNone);
  EXPECT_EQ(s.ph.inquireDisplayUpdateState(WS).value.visualState, VisualState::Deferred);
  s.ph.updateWorkstation(WS);
  EXPECT_EQ(s.ph.inquireHlhsrMode(WS).value, (HlhsrModeState{false, hlhsrModeZbuffer, hlhsrModeZbuffer}));
  s.ph.setHlhsrMode(WS, hlhsrModeNone);
  s.ph.redrawAllStructures(WS);
  EXPECT_EQ(s.ws().hlhsrMode(), hlhsrModeNone);
  // IMM: current at once.
  EXPECT_EQ(s.ph.setHlhsrMode(WorkstationId{2}, hlhsrModeZbuffer), ErrorCode::None);
  EXPECT_EQ(s.ph.inquireHlhsrMode(WorkstationId{2}).value, (HlhsrModeState{false, hlhsrModeZbuffer, hlhsrModeZbuffer}));
  ASSERT_TRUE(s.errors.empty());
  // Refused, and nothing changed: 111 a mode the type does not have, 59 no output, 54 not open.
  EXPECT_EQ(s.ph.setHlhsrMode(WorkstationId{3}, hlhsrModeZbuffer), ErrorCode::HlhsrModeNotAvailable);
  EXPECT_EQ(s.ph.setHlhsrMode(WS, -1), ErrorCode::HlhsrModeNotAvailable);
  EXPECT_EQ(s.ph.setHlhsrMode(WorkstationId{4}, hlhsrModeNone), ErrorCode::WorkstationNoOutput);
  EXPECT_EQ(s.ph.setHlhsrMode(WorkstationId{9}, hlhsrModeNone), ErrorCode::WorkstationNotOpen);
  EXPECT_EQ(s.ph.inquireHlhsrMode(WorkstationId{9}).error, ErrorCode::WorkstationNotOpen);
  EXPECT_EQ(s.errors, (std::vector<ErrorCode>{ErrorCode::HlhsrModeNotAvailable, ErrorCode::HlhsrModeNotAvailable,
                                              ErrorCode::WorkstationNoOutput, ErrorCode::WorkstationNotOpen}));
  EXPECT_EQ(s.ph.inquireHlhsrMode(WorkstationId{3}).value, HlhsrModeState{});
  EXPECT_EQ(s.ph.inquireHlhsrMode(WS).value, HlhsrModeState{});
  EXPECT_EQ(s.ph.inquireHlhsrMode(WorkstationId{4}).error, ErrorCode::WorkstationNoOutput);
}

TEST(WorkstationDescription, OpenCopiesThePredefinedTablesAndTheDefaultUpdateState) {
  Session s;
  WorkstationDescription d;
  d.predefinedColours = {{0, 0, 0}, {1, 1, 1}, {0.25, 0.5, 0.75}};
  ViewRepresentation3 second;
  second.clipLimits = {0.1, 0.9, 0.2, 0.8, 0, 1};
  d.predefinedViews = {ViewRepresentation3{}, second};
  d.predefinedPatterns = {predefinedPattern(), PatternRepresentation{1, 2, {2, 3}}};
  d.defaultDeferral = DeferralMode::Wait;
  s.add("custom", d);
  ASSERT_EQ(s.ph.openWorkstation(WS, "custom"), ErrorCode::None);
  const Workstation& ws = s.ws();
  EXPECT_EQ(ws.colourTable().size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(s.ph.inquireColourRepresentation(WS, i).value,
              s.ph.inquirePredefinedColourRepresentation("custom", i).value);
  }
  EXPECT_EQ(s.ph.inquireColourRepresentation(WS, 2).value, (Colour{0.25, 0.5, 0.75}));
  EXPECT_EQ(ws.viewTable().size(), 2u);
  EXPECT_EQ(ws.view(1), s.ph.inquirePredefinedViewRepresentation("custom", 1).value);
  EXPECT_EQ(s.ph.inquireViewFacilities("custom").value, 2);
  EXPECT_EQ(ws.patternTable().size(), 2u);
  EXPECT_EQ(s.ph.inquirePatternRepresentation(WS, 2).value,
            s.ph.inquirePredefinedPatternRepresentation("custom", 2).value);
  EXPECT_EQ(s.ph.inquirePatternFacilities("custom").value, 2);
  EXPECT_EQ(s.ph.inquireColourFacilities("custom").value.predefinedIndices, 3);
  EXPECT_EQ(ws.deferralMode(), DeferralMode::Wait);
  EXPECT_EQ(s.ph.inquireDefaultDisplayUpdateState("custom").value,
            (std::pair{DeferralMode::Wait, ModificationMode::Uqum}));
  EXPECT_EQ(ws.modificationMode(), ModificationMode::Uqum);
}

TEST(WorkstationDescription, TheCoreDefaultIsThePredefinedTableEveryWorkstationHad) {
  Session s;
  s.add("plain");
  ASSERT_EQ(s.ph.openWorkstation(WS, "plain"), ErrorCode::None);
  const int n = s.ph.inquireColourFacilities("plain").value.predefinedIndices;
  EXPECT_EQ(n, predefinedColourCount);
  EXPECT_EQ(static_cast<int>(s.ws().colourTable().size()), n);
  for (int i = 0; i < n; ++i)
    EXPECT_EQ(s.ph.inquirePredefinedColourRepresentation("plain", i).value, predefinedColour(i));
  EXPECT_EQ(s.ph.inquirePredefinedPatternRepresentation("plain", 1).value, predefinedPattern());
  EXPECT_EQ(s.ph.inquirePredefinedViewRepresentation("plain", 0).value, ViewRepresentation3{});
  EXPECT_EQ(s.ph.inquireColourFacilities("plain").value.primaries, srgbPrimaries);
}

TEST(WorkstationDescription, IndicesThatAreNotPredefinedAreTheirErrors) {
  Session s;
  s.add("plain");
  EXPECT_EQ(s.ph.inquirePredefinedColourRepresentation("plain", -1).error, ErrorCode::ColourIndexInvalid);
  EXPECT_EQ(s.ph.inquirePredefinedColourRepresentation("plain", predefinedColourCount).error,
            ErrorCode::RepresentationNotPredefined);
  EXPECT_EQ(s.ph.inquirePredefinedPatternRepresentation("plain", 0).error, ErrorCode::PatternIndexInvalid);
  EXPECT_EQ(s.ph.inquirePredefinedPatternRepresentation("plain", 2).error, ErrorCode::RepresentationNotPredefined);
  EXPECT_EQ(s.ph.inquirePredefinedViewRepresentation("plain", -1).error, ErrorCode::ViewIndexInvalid);
  EXPECT_EQ(s.ph.inquirePredefinedViewRepresentation("plain", 1).error, ErrorCode::RepresentationNotDefined);
  EXPECT_TRUE(s.errors.empty());
}

TEST(WorkstationDescription, OpenCopiesThePredefinedBundlesAndTheInquiriesCountThem) {
  Session s;
  WorkstationDescription d;
  d.predefinedBundles = BundleTables{};
  d.predefinedBundles.polyline = {{1, PolylineBundle{3, 2.0, 4}}, {2, PolylineBundle{1, 1.0, 2}}};
  d.predefinedBundles.polymarker = {{1, PolymarkerBundle{2, 1.5, 3}}};
  d.predefinedBundles.edge = {{1, EdgeBundle{EdgeFlag::On, 1, 1.0, 1}}};
  s.add("custom", d);
  ASSERT_EQ(s.ph.openWorkstation(WS, "custom"), ErrorCode::None);
  EXPECT_EQ(s.ws().bundleTables(), d.predefinedBundles);
  EXPECT_EQ(s.ph.inquirePredefinedPolylineRepresentation("custom", 1).value, (PolylineBundle{3, 2.0, 4}));
  EXPECT_EQ(s.ph.inquirePredefinedPolylineRepresentation("custom", 2).value,
            s.ph.inquirePolylineRepresentation(WS, 2, ReturnedValues::Set).value);
  EXPECT_EQ(s.ph.inquirePredefinedPolymarkerRepresentation("custom", 1).value, (PolymarkerBundle{2, 1.5, 3}));
  EXPECT_EQ(s.ph.inquirePolylineFacilities("custom").value.predefinedIndices, 2);
  EXPECT_EQ(s.ph.inquirePolymarkerFacilities("custom").value.predefinedIndices, 1);
  EXPECT_EQ(s.ph.inquireTextFacilities("custom").value.predefinedIndices, 0);
  EXPECT_EQ(s.ph.inquireInteriorFacilities("custom").value.predefinedIndices, 0);
  EXPECT_EQ(s.ph.inquireEdgeFacilities("custom").value.predefinedIndices, 1);
  // 100 below index 1, 102 for an index the type does not predefine (a table without entries too).
  EXPECT_EQ(s.ph.inquirePredefinedPolylineRepresentation("custom", 0).error, ErrorCode::BundleIndexInvalid);
  EXPECT_EQ(s.ph.inquirePredefinedPolylineRepresentation("custom", 3).error, ErrorCode::RepresentationNotPredefined);
  EXPECT_EQ(s.ph.inquirePredefinedPolymarkerRepresentation("custom", -1).error, ErrorCode::BundleIndexInvalid);
  EXPECT_EQ(s.ph.inquirePredefinedTextRepresentation("custom", 1).error, ErrorCode::RepresentationNotPredefined);
  EXPECT_EQ(s.ph.inquirePredefinedInteriorRepresentation("custom", 0).error, ErrorCode::BundleIndexInvalid);
  EXPECT_EQ(s.ph.inquirePredefinedInteriorRepresentation("custom", 1).error, ErrorCode::RepresentationNotPredefined);
  EXPECT_EQ(s.ph.inquirePredefinedEdgeRepresentation("custom", 2).error, ErrorCode::RepresentationNotPredefined);
  EXPECT_TRUE(s.errors.empty());
}

TEST(WorkstationDescription, TheCoreDefaultFacilitiesAreWhatSetRepresentationAccepts) {
  Session s;
  s.add("plain");
  const auto line = s.ph.inquirePolylineFacilities("plain").value;
  EXPECT_EQ(line.types, (std::vector<int>{1, 2, 3, 4}));
  EXPECT_EQ(line.widths, 0);
  EXPECT_EQ(line.nominalWidth, 1.0);
  EXPECT_EQ(line.predefinedIndices, static_cast<int>(predefinedBundles().polyline.size()));
  EXPECT_EQ(s.ph.inquirePolymarkerFacilities("plain").value.types, (std::vector<int>{1, 2, 3, 4, 5}));
  EXPECT_EQ(s.ph.inquireEdgeFacilities("plain").value.types, (std::vector<int>{1, 2, 3, 4}));
  const auto text = s.ph.inquireTextFacilities("plain").value;
  EXPECT_EQ(text.fontPrecisions.size(), 9u);  // fonts 1-3, each in STRING, CHAR and STROKE
  EXPECT_EQ(text.predefinedIndices, static_cast<int>(predefinedBundles().text.size()));
  const auto interior = s.ph.inquireInteriorFacilities("plain").value;
  EXPECT_EQ(interior.styles.size(), 5u);
  EXPECT_EQ(interior.hatchStyles, (std::vector<int>{1, 2, 3, 4, 5, 6}));
  for (int i = 1; i <= static_cast<int>(predefinedBundles().interior.size()); ++i)
    EXPECT_EQ(s.ph.inquirePredefinedInteriorRepresentation("plain", i).value, predefinedBundles().interior.at(i));
}

TEST(WorkstationDescription, SetRepresentationAcceptsOnlyTheTypesTheFacilitiesList) {
  Session s;
  WorkstationDescription d;
  d.polylineFacilities.types = {1, 3};
  d.polymarkerFacilities.types = {2};
  d.textFacilities.fontPrecisions = {{1, TextPrecision::Stroke}, {2, TextPrecision::String}};
  d.edgeFacilities.types = {1};
  s.add("narrow", d);
  ASSERT_EQ(s.ph.openWorkstation(WS, "narrow"), ErrorCode::None);
  const BundleTables before = s.ws().bundleTables();
  EXPECT_EQ(s.ph.setPolylineRepresentation(WS, 2, {2, 1.0, 1}), ErrorCode::LinetypeNotAvailable);
  EXPECT_EQ(s.ph.setPolymarkerRepresentation(WS, 2, {3, 1.0, 1}), ErrorCode::MarkerTypeNotAvailable);
  EXPECT_EQ(s.ph.setTextRepresentation(WS, 2, {1, TextPrecision::String, 1.0, 0.0, 1}), ErrorCode::FontNotAvailable);
  EXPECT_EQ(s.ph.setTextRepresentation(WS, 2, {3, TextPrecision::Stroke, 1.0, 0.0, 1}), ErrorCode::FontNotAvailable);
  EXPECT_EQ(s.ph.setEdgeRepresentation(WS, 2, {EdgeFlag::On, 2, 1.0, 1}), ErrorCode::EdgetypeNotAvailable);
  EXPECT_EQ(s.errors, (std::vector<ErrorCode>{ErrorCode::LinetypeNotAvailable, ErrorCode::MarkerTypeNotAvailable,
                                              ErrorCode::FontNotAvailable, ErrorCode::FontNotAvailable,
                                              ErrorCode::EdgetypeNotAvailable}));
  EXPECT_EQ(s.ws().bundleTables(), before);  // nothing changed
  EXPECT_EQ(s.ph.setPolylineRepresentation(WS, 2, {3, 1.0, 1}), ErrorCode::None);
  EXPECT_EQ(s.ph.setPolymarkerRepresentation(WS, 2, {2, 1.0, 1}), ErrorCode::None);
  EXPECT_EQ(s.ph.setTextRepresentation(WS, 2, {1, TextPrecision::Stroke, 1.0, 0.0, 1}), ErrorCode::None);
  EXPECT_EQ(s.ph.setTextRepresentation(WS, 3, {2, TextPrecision::String, 1.0, 0.0, 1}), ErrorCode::None);
  EXPECT_EQ(s.ph.setEdgeRepresentation(WS, 2, {EdgeFlag::On, 1, 1.0, 1}), ErrorCode::None);
  EXPECT_EQ(s.ws().bundleTables().polyline.at(2).linetype, 3);
}

TEST(WorkstationDescription, TableLengthsAreWhatSetRepresentationAcceptsThenTheTableIsFull) {
  Session s;
  WorkstationDescription d;
  d.predefinedColours = {{0, 0, 0}, {1, 1, 1}};
  d.tableLengths.colours = 3;
  d.tableLengths.patterns = 2;
  d.tableLengths.views = 3;
  s.add("small", d);
  ASSERT_EQ(s.ph.inquireWorkstationStateTableLengths("small").value, d.tableLengths);
  ASSERT_EQ(s.ph.openWorkstation(WS, "small"), ErrorCode::None);

  EXPECT_EQ(s.ph.setColourRepresentation(WS, 40, {1, 0, 0}), ErrorCode::None);  // the third entry
  EXPECT_EQ(s.ph.setColourRepresentation(WS, 41, {0, 1, 0}), ErrorCode::TableFull);
  EXPECT_EQ(s.ph.setColourRepresentation(WS, 40, {0, 0, 1}), ErrorCode::None);  // redefining is no new entry
  EXPECT_EQ(s.ws().colourTable().size(), 3u);
  EXPECT_FALSE(s.ws().colourTable().contains(41));

  const PatternRepresentation p{1, 1, {2}};
  EXPECT_EQ(s.ph.setPatternRepresentation(WS, 9, p), ErrorCode::None);
  EXPECT_EQ(s.ph.setPatternRepresentation(WS, 10, p), ErrorCode::TableFull);
  EXPECT_EQ(s.ws().patternTable().size(), 2u);

  const ViewRepresentation3 v;
  EXPECT_EQ(s.ph.setViewRepresentation3(WS, 5, v), ErrorCode::None);
  EXPECT_EQ(s.ph.setViewRepresentation3(WS, 6, v), ErrorCode::None);
  EXPECT_EQ(s.ph.setViewRepresentation3(WS, 7, v), ErrorCode::ViewTableFull);
  EXPECT_EQ(s.ws().viewTable().size(), 3u);
  EXPECT_EQ(s.errors, (std::vector<ErrorCode>{ErrorCode::TableFull, ErrorCode::TableFull, ErrorCode::ViewTableFull}));
}

TEST(WorkstationDescription, TheDefaultTableLengthsAreReachedExactly) {
  Session s;
  s.add("plain");
  ASSERT_EQ(s.ph.openWorkstation(WS, "plain"), ErrorCode::None);
  const StateTableLengths l = s.ph.inquireWorkstationStateTableLengths("plain").value;
  int index = 1000;
  while (static_cast<int>(s.ws().colourTable().size()) < l.colours)
    ASSERT_EQ(s.ph.setColourRepresentation(WS, index++, {0.5, 0.5, 0.5}), ErrorCode::None);
  EXPECT_EQ(s.ph.setColourRepresentation(WS, index, {0.5, 0.5, 0.5}), ErrorCode::TableFull);
  for (int i = 2; i <= l.patterns; ++i)
    ASSERT_EQ(s.ph.setPatternRepresentation(WS, i, predefinedPattern()), ErrorCode::None);
  EXPECT_EQ(s.ph.setPatternRepresentation(WS, l.patterns + 1, predefinedPattern()), ErrorCode::TableFull);
  for (int i = 1; i < l.views; ++i)
    ASSERT_EQ(s.ph.setViewRepresentation3(WS, i, ViewRepresentation3{}), ErrorCode::None);
  EXPECT_EQ(s.ph.setViewRepresentation3(WS, l.views, ViewRepresentation3{}), ErrorCode::ViewTableFull);
  EXPECT_EQ(static_cast<int>(s.ws().viewTable().size()), l.views);
  // Bundle tables: filled to their lengths, one more new index is 103.
  EXPECT_EQ(l.polylineBundles, 20);
  for (int i = 1; i <= l.polylineBundles; ++i)
    ASSERT_EQ(s.ph.setPolylineRepresentation(WS, i, PolylineBundle{}), ErrorCode::None) << i;
  EXPECT_EQ(s.ph.setPolylineRepresentation(WS, l.polylineBundles + 1, PolylineBundle{}), ErrorCode::TableFull);
  for (int i = 1; i <= l.edgeBundles; ++i) ASSERT_EQ(s.ph.setEdgeRepresentation(WS, i, EdgeBundle{}), ErrorCode::None);
  EXPECT_EQ(s.ph.setEdgeRepresentation(WS, 100, EdgeBundle{}), ErrorCode::TableFull);
  EXPECT_EQ(l.polymarkerBundles, 20);
  EXPECT_EQ(l.textBundles, 20);
  EXPECT_EQ(l.interiorBundles, 20);
}

TEST(WorkstationDescription, DisplayPrioritiesAreAContinuousRange) {
  Session s;
  s.add("plain");
  ASSERT_EQ(s.ph.inquireNumberOfDisplayPrioritiesSupported("plain").value, 0);
  ASSERT_EQ(s.ph.openWorkstation(WS, "plain"), ErrorCode::None);
  // The later posting has the (barely) lower priority, and is traversed first all the same.
  s.ph.postStructure(WS, StructureId{1}, 0.5 + 1e-12);
  s.ph.postStructure(WS, StructureId{2}, 0.5);
  const auto posted = s.ph.inquirePostedStructures(WS).value;
  ASSERT_EQ(posted.size(), 2u);
  EXPECT_EQ(posted[0].structure, StructureId{2});
}

TEST(WorkstationDescription, InputDevicesAreTheOpenWorkstationsDevices) {
  Session s;
  s.add("outin", ofCategory(WorkstationCategory::Outin));
  const auto counts = s.ph.inquireNumberOfAvailableLogicalInputDevices("outin");
  ASSERT_TRUE(counts);
  ASSERT_EQ(s.ph.openWorkstation(WS, "outin"), ErrorCode::None);
  EXPECT_EQ(s.ws().inputDeviceCounts(), counts.value);
  for (int c = 1; c <= 6; ++c) {
    const auto inputClass = static_cast<InputClass>(c);
    const int n = counts.value[static_cast<std::size_t>(c - 1)];
    for (int device = 1; device <= n; ++device) {
      const auto state = s.ph.inquireInputDeviceState(WS, inputClass, device);
      ASSERT_TRUE(state) << c << " " << device;
      const auto data = s.ph.inquireDefaultDeviceData("outin", inputClass, device);
      ASSERT_TRUE(data);
      // The default data is the state a device has before INITIALIZE.
      EXPECT_EQ(data.value.initial, state.value.initial);
      EXPECT_EQ(data.value.echoVolume, state.value.echoVolume);
      EXPECT_EQ(data.value.data, state.value.data);
      EXPECT_EQ(data.value.promptEchoTypes, std::vector<int>{state.value.promptEchoType});
    }
    EXPECT_EQ(s.ph.inquireInputDeviceState(WS, inputClass, n + 1).error, ErrorCode::InputDeviceNotAvailable);
    EXPECT_EQ(s.ph.inquireDefaultDeviceData("outin", inputClass, n + 1).error, ErrorCode::InputDeviceNotAvailable);
  }
}

TEST(WorkstationDescription, PhigsFacilitiesAreTheSessionsLimits) {
  Session s;
  s.add("plain");
  const PhigsFacilities f = s.ph.inquirePhigsFacilities();
  for (int i = 0; i < f.maxOpenWorkstations; ++i)
    ASSERT_EQ(s.ph.openWorkstation(WorkstationId{i}, "plain"), ErrorCode::None);
  EXPECT_EQ(s.ph.openWorkstation(WorkstationId{f.maxOpenWorkstations}, "plain"), ErrorCode::TooManyWorkstations);
  // Names 0 to availableNames - 1 are kept; the next is ignored, as PHIGS permits.
  NameSet names;
  names.insert(f.availableNames - 1);
  names.insert(f.availableNames);
  EXPECT_EQ(names.names(), std::vector<int>{f.availableNames - 1});
  EXPECT_EQ(f.characterSets, std::vector<int>{0});
  EXPECT_EQ(f.maxOpenArchiveFiles, Phigs::maxOpenArchiveFiles);
}

TEST(WorkstationDescription, ADescriptionWithoutTheRequiredEntriesIsRefused) {
  Session s;
  WorkstationDescription d;
  d.predefinedColours.resize(1);
  EXPECT_THROW(s.add("bad", d), std::invalid_argument);
  d = {};
  d.predefinedViews.clear();
  EXPECT_THROW(s.add("bad", d), std::invalid_argument);
  d = {};
  d.predefinedPatterns.clear();
  EXPECT_THROW(s.add("bad", d), std::invalid_argument);
  EXPECT_TRUE(s.ph.workstationTypes().empty());
}

}  // namespace
