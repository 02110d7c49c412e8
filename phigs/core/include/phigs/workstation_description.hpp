#pragma once
/// \file The workstation description table: what a workstation type can do. A device target
/// gives one with Phigs::registerWorkstationType; OPEN WORKSTATION copies its predefined tables
/// into the new workstation's state list, and the state list's limits (table lengths) are read
/// from it, so the INQUIRE ... FACILITIES answers are what the workstation really does.
#include <phigs/input.hpp>
#include <phigs/workstation.hpp>

#include <array>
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
  /// Logical input devices of each class (index class − 1); the workstation's devices.
  std::array<int, 6> inputDevices{};

  /// The predefined colour table predefinedColour gives (indices 0 to predefinedColourCount − 1).
  static std::vector<Colour> predefinedColourTable();
};

/// Colour index 0 becomes `background`, and index 1 (the foreground) black or white, whichever
/// contrasts more with it: a workstation type whose display shows another background.
void predefineBackground(WorkstationDescription& description, const Colour& background);

}  // namespace phigs
