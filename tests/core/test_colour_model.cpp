// SET COLOUR MODEL: the model SET and INQUIRE COLOUR REPRESENTATION speak. Conversions are checked
// against hand-computed colours; the table keeps the colours it was given (in sRGB), so a change
// of model changes no entry; the errors change nothing.
#include <phigs/colour_model.hpp>
#include <phigs/phigs.hpp>
#include <phigs/workstation_description.hpp>

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

using namespace phigs;

constexpr WorkstationId WS{1};

void expectNear(const Colour& a, const Colour& b, double tolerance = 1e-12) {
  EXPECT_NEAR(a.red, b.red, tolerance);
  EXPECT_NEAR(a.green, b.green, tolerance);
  EXPECT_NEAR(a.blue, b.blue, tolerance);
}

TEST(ColourModel, HsvAndHlsNameTheColoursOfTheHexcone) {
  expectNear(toRgb(ColourModel::Hsv, {0, 1, 1}), {1, 0, 0});
  expectNear(toRgb(ColourModel::Hsv, {1.0 / 3, 1, 1}), {0, 1, 0});
  expectNear(toRgb(ColourModel::Hsv, {2.0 / 3, 1, 0.5}), {0, 0, 0.5});
  expectNear(toRgb(ColourModel::Hsv, {0.5, 1, 0.8}), {0, 0.8, 0.8});
  expectNear(toRgb(ColourModel::Hsv, {1.0 / 12, 1, 1}), {1, 0.5, 0});       // orange
  expectNear(toRgb(ColourModel::Hsv, {0.7, 0, 0.25}), {0.25, 0.25, 0.25});  // no saturation: a grey
  expectNear(toRgb(ColourModel::Hsv, {1, 1, 1}), {1, 0, 0});                // a full turn is red again
  expectNear(toRgb(ColourModel::Hls, {0, 0.5, 1}), {1, 0, 0});
  expectNear(toRgb(ColourModel::Hls, {1.0 / 6, 0.5, 1}), {1, 1, 0});
  expectNear(toRgb(ColourModel::Hls, {0.5, 0.25, 1}), {0, 0.5, 0.5});
  expectNear(toRgb(ColourModel::Hls, {0.3, 1, 0.6}), {1, 1, 1});
  expectNear(toRgb(ColourModel::Hls, {2.0 / 3, 0.75, 0.5}), {0.625, 0.625, 0.875});
  expectNear(toRgb(ColourModel::Rgb, {0.1, 0.2, 0.3}), {0.1, 0.2, 0.3});
}

TEST(ColourModel, CieluvIsTheChromaticityAndLuminanceThroughTheSrgbPrimaries) {
  // D65 white at Y = 1 is the display's white; at Y = 0.2 a grey of that luminance.
  expectNear(toRgb(ColourModel::Cie, {0.1978330, 0.4683363, 1}), {1, 1, 1}, 2e-4);
  const Colour grey = toRgb(ColourModel::Cie, {0.1978330, 0.4683363, 0.2});
  expectNear(grey, {0.4845, 0.4845, 0.4845}, 5e-4);  // sRGB encoding of linear 0.2
  // sRGB red: u' = 4X / (X + 15Y + 3Z), v' = 9Y / (...) with X, Y, Z = 0.4124564, 0.2126729, 0.0193339.
  const Colour red = fromRgb(ColourModel::Cie, {1, 0, 0});
  expectNear(red, {0.4507, 0.5229, 0.2126729}, 1e-4);
  expectNear(toRgb(ColourModel::Cie, red), {1, 0, 0}, 2e-5);
  expectNear(fromRgb(ColourModel::Cie, {0, 0, 0}), {0.1978330, 0.4683363, 0});  // black: white's chromaticity
  // Outside the gamut (the spectral green's chromaticity at full luminance) is clipped to it.
  const Colour clipped = toRgb(ColourModel::Cie, {0.05, 0.58, 1});
  for (double c : {clipped.red, clipped.green, clipped.blue}) {
    EXPECT_GE(c, 0.0);
    EXPECT_LE(c, 1.0);
  }
}

TEST(ColourModel, FromRgbInvertsToRgbInEveryModel) {
  const std::vector<Colour> colours{{1, 0.5, 0}, {0.2, 0.4, 0.9}, {0.5, 0.5, 0.5},
                                    {0, 0, 0},   {1, 1, 1},       {0.9, 0.1, 0.6}};
  for (ColourModel m : {ColourModel::Rgb, ColourModel::Cie, ColourModel::Hsv, ColourModel::Hls})
    for (const Colour& c : colours) {
      SCOPED_TRACE(std::string(toString(m)));
      const Colour components = fromRgb(m, c);
      EXPECT_TRUE(inRange(m, components));
      expectNear(toRgb(m, components), c, 2e-5);
    }
  EXPECT_FALSE(inRange(ColourModel::Hsv, {1.5, 0, 0}));
  EXPECT_FALSE(inRange(ColourModel::Cie, {0.2, -0.1, 0.5}));
}

struct Session {
  Phigs ph;
  std::vector<ErrorCode> errors;
  Session() {
    ph.setErrorHandler([this](ErrorCode c, std::string_view) { errors.push_back(c); });
    add("all");
  }
  void add(const std::string& type, const WorkstationDescription& d = {}) {
    ph.registerWorkstationType(
        type, [type](WorkstationId id, const std::string&) { return std::make_unique<Workstation>(id, type); }, d);
  }
  const Workstation& ws(WorkstationId id = WS) { return *ph.workstation(id); }
};

TEST(ColourModel, SetAndInquireColourRepresentationSpeakTheModelWhileTheTableKeepsItsColours) {
  Session s;
  ASSERT_EQ(s.ph.openWorkstation(WS, "all"), ErrorCode::None);
  EXPECT_EQ(s.ph.inquireColourModel(WS).value, ColourModel::Rgb);  // at OPEN: the description's default
  ASSERT_EQ(s.ph.setColourRepresentation(WS, 2, {1, 0.5, 0}), ErrorCode::None);
  ASSERT_EQ(s.ph.setColourModel(WS, ColourModel::Hsv), ErrorCode::None);
  EXPECT_EQ(s.ph.inquireColourModel(WS).value, ColourModel::Hsv);
  // The entries keep their colours: orange is inquired in HSV, white (predefined 1) stays white.
  expectNear(s.ph.inquireColourRepresentation(WS, 2).value, {1.0 / 12, 1, 1});
  EXPECT_EQ(s.ws().realizedColour(2), (Colour{1, 0.5, 0}));
  EXPECT_EQ(s.ws().realizedColour(1), (Colour{1, 1, 1}));
  // A colour given in HSV is drawn as its RGB and inquired as given.
  ASSERT_EQ(s.ph.setColourRepresentation(WS, 20, {0.5, 1, 0.8}), ErrorCode::None);
  expectNear(s.ws().realizedColour(20), {0, 0.8, 0.8});
  expectNear(s.ph.inquireColourRepresentation(WS, 20).value, {0.5, 1, 0.8});
  ASSERT_EQ(s.ph.setColourModel(WS, ColourModel::Hls), ErrorCode::None);
  expectNear(s.ph.inquireColourRepresentation(WS, 20).value, {0.5, 0.4, 1});
  ASSERT_EQ(s.ph.setColourModel(WS, ColourModel::Rgb), ErrorCode::None);
  expectNear(s.ph.inquireColourRepresentation(WS, 20).value, {0, 0.8, 0.8});
  EXPECT_TRUE(s.errors.empty());
}

TEST(ColourModel, ErrorsChangeNeitherTheModelNorTheTable) {
  Session s;
  WorkstationDescription rgbOnly;
  rgbOnly.colourModels = {ColourModel::Rgb};
  s.add("rgb", rgbOnly);
  WorkstationDescription input;
  input.category = WorkstationCategory::Input;
  input.inputDevices = {1, 0, 0, 0, 0, 0};
  s.add("in", input);
  EXPECT_EQ(s.ph.setColourModel(WS, ColourModel::Hsv), ErrorCode::RequiresWorkstationOpen);  // 3
  EXPECT_EQ(s.ph.inquireColourModel(WS).error, ErrorCode::RequiresWorkstationOpen);
  ASSERT_EQ(s.ph.openWorkstation(WS, "rgb"), ErrorCode::None);
  ASSERT_EQ(s.ph.openWorkstation(WorkstationId{2}, "in"), ErrorCode::None);
  const auto table = s.ws().colourTable();
  EXPECT_EQ(s.ph.setColourModel(WorkstationId{9}, ColourModel::Hsv), ErrorCode::WorkstationNotOpen);   // 54
  EXPECT_EQ(s.ph.setColourModel(WorkstationId{2}, ColourModel::Hsv), ErrorCode::WorkstationNoOutput);  // 59
  EXPECT_EQ(s.ph.inquireColourModel(WorkstationId{2}).error, ErrorCode::WorkstationNoOutput);
  EXPECT_EQ(s.ph.setColourModel(WS, ColourModel::Hsv), ErrorCode::ColourModelNotAvailable);  // 110
  EXPECT_EQ(s.ph.setColourModel(WS, static_cast<ColourModel>(7)), ErrorCode::ColourModelNotAvailable);
  EXPECT_EQ(static_cast<int>(ErrorCode::ColourModelNotAvailable), 110);
  EXPECT_EQ(s.ph.inquireColourModel(WS).value, ColourModel::Rgb);
  // 118 in any model: the table is unchanged.
  ASSERT_EQ(s.ph.openWorkstation(WorkstationId{3}, "all"), ErrorCode::None);
  ASSERT_EQ(s.ph.setColourModel(WorkstationId{3}, ColourModel::Hls), ErrorCode::None);
  const auto before = s.ws(WorkstationId{3}).colourTable();
  EXPECT_EQ(s.ph.setColourRepresentation(WorkstationId{3}, 5, {1.5, 0.5, 0.5}), ErrorCode::ColourOutOfRange);
  EXPECT_EQ(s.ws(WorkstationId{3}).colourTable(), before);
  EXPECT_EQ(s.ws().colourTable(), table);
  EXPECT_EQ(s.errors, (std::vector<ErrorCode>{ErrorCode::RequiresWorkstationOpen, ErrorCode::WorkstationNotOpen,
                                              ErrorCode::WorkstationNoOutput, ErrorCode::ColourModelNotAvailable,
                                              ErrorCode::ColourModelNotAvailable, ErrorCode::ColourOutOfRange}));
}

TEST(ColourModel, TheFacilitiesAreTheDescriptionsModelsAndDefault) {
  Session s;
  WorkstationDescription hsv;
  hsv.colourModels = {ColourModel::Rgb, ColourModel::Hsv};
  hsv.defaultColourModel = ColourModel::Hsv;
  s.add("hsv", hsv);
  const auto all = s.ph.inquireColourModelFacilities("all");
  ASSERT_EQ(all.error, ErrorCode::None);
  EXPECT_EQ(all.value.models,
            (std::vector<ColourModel>{ColourModel::Rgb, ColourModel::Cie, ColourModel::Hsv, ColourModel::Hls}));
  EXPECT_EQ(all.value.defaultModel, ColourModel::Rgb);
  EXPECT_EQ(s.ph.inquireColourModelFacilities("hsv").value,
            (ColourModelFacilities{hsv.colourModels, ColourModel::Hsv}));
  EXPECT_EQ(s.ph.inquireColourModelFacilities("no such type").error, ErrorCode::WorkstationTypeInvalid);
  ASSERT_EQ(s.ph.openWorkstation(WS, "hsv"), ErrorCode::None);
  EXPECT_EQ(s.ph.inquireColourModel(WS).value, ColourModel::Hsv);  // the type's default at OPEN
}

}  // namespace
