#pragma once
/// \file The workstation description table: what a workstation type can do. A device target
/// gives one with Phigs::registerWorkstationType; OPEN WORKSTATION copies its predefined tables
/// into the new workstation's state list, and the state list's limits (table lengths) are read
/// from it, so the INQUIRE ... FACILITIES answers are what the workstation really does.
#include <phigs/bundles.hpp>
#include <phigs/input.hpp>
#include <phigs/workstation.hpp>

#include <array>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace phigs {

/// Pws_cat: PCAT_OUT, PCAT_IN, PCAT_OUTIN, PCAT_MO, PCAT_MI.
enum class WorkstationCategory : int { Output = 0, Input = 1, Outin = 2, Mo = 3, Mi = 4 };
/// Pws_class: PCLASS_VEC, PCLASS_RASTER, PCLASS_OTHER.
enum class WorkstationClassification : int { Vector = 0, Raster = 1, Other = 2 };
/// Pdc_units: PDC_METRES, PDC_OTHER.
enum class DeviceCoordinateUnits : int { Metres = 0, Other = 1 };
/// Pdyn_mod: a change is shown by an implicit regeneration (IRG), immediately (IMM), or can be
/// simulated (CBS).
enum class Dynamics : int { Irg = 0, Imm = 1, Cbs = 2 };
/// Pcolr_avail: PAVAIL_MONOCHR, PAVAIL_COLR.
enum class ColourAvailability : int { Monochrome = 0, Colour = 1 };

/// Pdisp_space_size3: the display space in device coordinates and in raster units.
struct DisplaySpaceSize {
  DeviceCoordinateUnits units = DeviceCoordinateUnits::Other;
  std::array<double, 3> deviceCoordinates{1.0, 1.0, 1.0};
  std::array<int, 3> rasterUnits{0, 0, 0};
  bool operator==(const DisplaySpaceSize&) const = default;
};

/// Pws_st_tables: the most entries each workstation table takes (SET ... REPRESENTATION of one
/// more reports 103, views 150).
struct StateTableLengths {
  static constexpr int bundles = static_cast<int>(maxBundleEntries);
  int polylineBundles = bundles, polymarkerBundles = bundles, textBundles = bundles, interiorBundles = bundles,
      edgeBundles = bundles;
  int patterns = 64;
  int colours = 1024;
  int views = 64;
  bool operator==(const StateTableLengths&) const = default;
};

/// Pdyns_ws_attrs: how a change of each workstation attribute reaches the picture.
struct WorkstationAttributeDynamics {
  Dynamics polylineBundle = Dynamics::Irg, polymarkerBundle = Dynamics::Irg, textBundle = Dynamics::Irg,
           interiorBundle = Dynamics::Irg, edgeBundle = Dynamics::Irg, pattern = Dynamics::Irg, colour = Dynamics::Irg,
           view = Dynamics::Irg, workstationTransformation = Dynamics::Irg, highlightingFilter = Dynamics::Irg,
           invisibilityFilter = Dynamics::Irg, hlhsrMode = Dynamics::Irg;
  bool operator==(const WorkstationAttributeDynamics&) const = default;
};

/// Pdyns_structs: how a change of structure content, a posting, an unposting, a deletion and
/// a change of references reach the picture.
struct StructureDynamics {
  Dynamics content = Dynamics::Irg, post = Dynamics::Irg, unpost = Dynamics::Irg, deletion = Dynamics::Irg,
           reference = Dynamics::Irg;
  bool operator==(const StructureDynamics&) const = default;
};

/// Pcolr_facs: the colours the display can show, and the primaries' CIE chromaticity (x, y) and
/// luminance Y.
struct ColourFacilities {
  int colours = 0;  ///< 0: a continuous range
  ColourAvailability availability = ColourAvailability::Colour;
  int predefinedIndices = 0;
  std::array<std::array<double, 3>, 3> primaries{};
  bool operator==(const ColourFacilities&) const = default;
};

/// INQUIRE ANNOTATION FACILITIES: the annotation styles, and the character heights (0: a
/// continuous range between the smallest and the largest).
struct AnnotationFacilities {
  std::vector<int> styles;
  int characterHeights = 0;
  double minCharacterHeight = 0, maxCharacterHeight = 0;
  bool operator==(const AnnotationFacilities&) const = default;
};

/// INQUIRE PHIGS FACILITIES.
struct PhigsFacilities {
  int maxOpenWorkstations = 0;
  int maxOpenArchiveFiles = 0;
  int availableNames = 0;             ///< names a name set (filters, ADD NAMES TO SET) holds
  std::vector<int> characterSets;     ///< 0: ASCII (PCS_ASCII)
  int maxNormalFilterListLength = 0;  ///< incremental spatial search filter lists
  int maxInvertedFilterListLength = 0;
  bool operator==(const PhigsFacilities&) const = default;
};

/// INQUIRE DEFAULT ... DEVICE DATA: a device's state at OPEN WORKSTATION.
struct DefaultDeviceData {
  Measure initial;
  std::vector<int> promptEchoTypes;
  Limit3 echoVolume{};
  InputDataRecord data;
};

/// The largest size a facility can name (a Pfloat's largest): "no upper limit".
inline constexpr double unlimitedSize = std::numeric_limits<float>::max();

/// Pline_facs and Pedge_facs: the line (edge) types drawn, and the widths in device coordinates
/// (`widths` 0: a continuous range). A scale factor s draws clamp(s · nominal, min, max).
struct LineFacilities {
  std::vector<int> types;
  int widths = 0;
  double nominalWidth = 1.0, minWidth = 0.0, maxWidth = unlimitedSize;
  int predefinedIndices = 0;  ///< the predefined bundles; the inquiry counts them
  bool operator==(const LineFacilities&) const = default;
};

/// Pmarker_facs: the marker types drawn and the sizes in device coordinates, as LineFacilities.
struct PolymarkerFacilities {
  std::vector<int> types;
  int sizes = 0;
  double nominalSize = 1.0, minSize = 0.0, maxSize = unlimitedSize;
  int predefinedIndices = 0;
  bool operator==(const PolymarkerFacilities&) const = default;
};

/// Ptext_font_prec: a font and a precision it is drawn in.
struct TextFontPrecision {
  int font = 1;
  TextPrecision precision = TextPrecision::String;
  bool operator==(const TextFontPrecision&) const = default;
};

/// Ptext_facs: the font-precision pairs, character heights (device coordinates) and expansion
/// factors (0 of either: a continuous range).
struct TextFacilities {
  std::vector<TextFontPrecision> fontPrecisions;
  int characterHeights = 0;
  double minCharacterHeight = 0.0, maxCharacterHeight = unlimitedSize;
  int expansionFactors = 0;
  double minExpansionFactor = 0.0, maxExpansionFactor = unlimitedSize;
  int predefinedIndices = 0;
  bool operator==(const TextFacilities&) const = default;
};

/// Pint_facs: the interior styles and hatch styles drawn.
struct InteriorFacilities {
  std::vector<InteriorStyle> styles;
  std::vector<int> hatchStyles;
  int predefinedIndices = 0;
  bool operator==(const InteriorFacilities&) const = default;
};

/// INQUIRE TEXT EXTENT's question: a string in a font with the text attributes that place it.
struct TextExtentRequest {
  int font = 1;
  double expansionFactor = 1.0;
  double spacing = 0.0;
  double height = 0.01;
  TextPath path = TextPath::Right;
  TextAlignment alignment;
  std::string text;
};

/// INQUIRE TEXT EXTENT's answer, in text local coordinates (TLC: x along the base vector, y
/// along the up vector, the text position at the origin, in the units of the height): the
/// extent rectangle (lower left, upper right) and the concatenation offset, where a string
/// continuing this one on its path would have its text position.
struct TextExtent {
  Point2 lower{0.0}, upper{0.0};
  Vector2 concatenationOffset{0.0};
  bool operator==(const TextExtent&) const = default;
};

/// The types 1 ... count.
std::vector<int> typesUpTo(int count);
/// Every font 1 ... textFontCount in every precision.
std::vector<TextFontPrecision> everyFontPrecision();

/// The colours of the standard's sRGB display primaries (CIE 1931 x, y, and luminance Y), how
/// every workstation here shows its colours.
inline constexpr std::array<std::array<double, 3>, 3> srgbPrimaries{
    {{0.64, 0.33, 0.2126}, {0.30, 0.60, 0.7152}, {0.15, 0.06, 0.0722}}};

/// The C binding's HLHSR values: identifiers PHIGS_HLHSR_ID_OFF / _ON, modes
/// PHIGS_HLHSR_MODE_NONE (what is traversed later is drawn over what was traversed earlier) and
/// PHIGS_HLHSR_MODE_ZBUFF (a depth buffer hides what lies behind, for primitives with the
/// identifier ON).
inline constexpr int hlhsrIdentifierOff = 0, hlhsrIdentifierOn = 1;
inline constexpr int hlhsrModeNone = 0, hlhsrModeZbuffer = 1;

/// INQUIRE HLHSR FACILITIES: the HLHSR identifiers and modes a workstation type tells apart.
struct HlhsrFacilities {
  std::vector<int> identifiers;
  std::vector<int> modes;
  bool operator==(const HlhsrFacilities&) const = default;
};

/// INQUIRE COLOUR MODEL FACILITIES: the colour models SET COLOUR MODEL takes, and the one a
/// workstation opens with.
struct ColourModelFacilities {
  std::vector<ColourModel> models;
  ColourModel defaultModel = ColourModel::Rgb;
  bool operator==(const ColourModelFacilities&) const = default;
};

/// A workstation type's description table. The defaults describe the core's own workstation
/// state list (category OUTPUT: no input devices); a device target fills in what it adds.
struct WorkstationDescription {
  WorkstationCategory category = WorkstationCategory::Output;
  WorkstationClassification classification = WorkstationClassification::Other;
  DisplaySpaceSize displaySpace;
  /// Display priorities told apart (0: a continuous range, as POST STRUCTURE's [0, 1] is).
  int displayPriorities = 0;
  StateTableLengths tableLengths;
  WorkstationAttributeDynamics attributeDynamics;
  StructureDynamics structureDynamics;
  DeferralMode defaultDeferral = DeferralMode::Asap;
  ModificationMode defaultModification = ModificationMode::Uqum;
  /// The views a workstation starts with, index 0 first (index 0 alone by default).
  std::vector<ViewRepresentation3> predefinedViews{ViewRepresentation3{}};
  /// The colours a workstation starts with, index 0 first.
  std::vector<Colour> predefinedColours = predefinedColourTable();
  /// The number of colours the display shows (0: continuous).
  int colours = 1 << 24;
  ColourAvailability colourAvailability = ColourAvailability::Colour;
  /// The colour models (SET COLOUR MODEL of another is error 110) and the one at OPEN: the
  /// core converts every model to RGB (realizedColour), so every type can list all four.
  std::vector<ColourModel> colourModels{ColourModel::Rgb, ColourModel::Cie, ColourModel::Hsv, ColourModel::Hls};
  ColourModel defaultColourModel = ColourModel::Rgb;
  /// The patterns a workstation starts with, index 1 first.
  std::vector<PatternRepresentation> predefinedPatterns{predefinedPattern()};
  AnnotationFacilities annotation;
  /// The generalized drawing primitives the type draws (identifiers of <phigs/gdp.hpp>'s
  /// registered GDPs); none by default: a type that draws nothing for a GDP does not list it.
  std::vector<int> generalizedDrawingPrimitives;
  /// The HLHSR identifiers and modes (SET HLHSR MODE of another mode is error 111). The core's
  /// state list keeps both modes and identifiers: a device that shows no picture (the trace
  /// workstation) hides nothing in either; one that draws lists what it draws.
  HlhsrFacilities hlhsr{{hlhsrIdentifierOff, hlhsrIdentifierOn}, {hlhsrModeNone, hlhsrModeZbuffer}};
  /// The bundle tables a workstation starts with (bundles.hpp's by default).
  BundleTables predefinedBundles = phigs::predefinedBundles();
  /// What the workstation draws; SET ... REPRESENTATION accepts the types listed (104, 105,
  /// 106, 107 for others). The defaults are the core's: the values are kept, whatever they are.
  LineFacilities polylineFacilities{typesUpTo(linetypeCount)};
  PolymarkerFacilities polymarkerFacilities{typesUpTo(markerTypeCount)};
  TextFacilities textFacilities{everyFontPrecision()};
  InteriorFacilities interiorFacilities{
      {InteriorStyle::Hollow, InteriorStyle::Solid, InteriorStyle::Pattern, InteriorStyle::Hatch, InteriorStyle::Empty},
      typesUpTo(hatchStyleCount)};
  LineFacilities edgeFacilities{typesUpTo(edgetypeCount)};
  /// The font metrics of the type's text (a device target measures with the fonts it draws
  /// with); empty: INQUIRE TEXT EXTENT has no answer for the type (-103).
  std::function<TextExtent(const TextExtentRequest&)> textExtent;
  /// Logical input devices of each class (index class − 1); the workstation's devices.
  std::array<int, 6> inputDevices{};

  /// The predefined colour table predefinedColour gives (indices 0 to predefinedColourCount − 1).
  static std::vector<Colour> predefinedColourTable();
};

/// Colour index 0 becomes `background`, and index 1 (the foreground) black or white, whichever
/// contrasts more with it: a workstation type whose display shows another background.
void predefineBackground(WorkstationDescription& description, const Colour& background);

}  // namespace phigs
