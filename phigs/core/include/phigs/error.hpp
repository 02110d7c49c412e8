#pragma once
/// \file ISO 9592 error numbers, their texts, and the error report type.
#include <string>
#include <string_view>

namespace phigs {

/// ISO 9592-1 error numbers (values are the standard's numbers). Negative values are
/// implementation-defined, as the standard allows. A function that fails with an error is
/// ignored: it changes nothing except reporting the error ("Ignoring function, ...").
enum class ErrorCode : int {
  None = 0,
  // State errors
  RequiresPhigsClosed = 1,
  RequiresPhigsOpen = 2,
  RequiresWorkstationOpen = 3,
  RequiresAllClosed = 4,
  RequiresStructureOpen = 5,
  RequiresStructureClosed = 6,
  RequiresArchiveOpen = 7,
  // Workstations
  WorkstationTypeInvalid = 52,
  WorkstationIdentifierInUse = 53,
  WorkstationNotOpen = 54,
  WorkstationCannotOpen = 55,
  WorkstationCategoryMI = 57,
  WorkstationNoOutput = 59,
  WorkstationNotOutin = 60,
  WorkstationNotInput = 61,  ///< neither INPUT nor OUTIN: no input devices
  WorkstationCategoryMO = 62,
  TooManyWorkstations = 63,
  GdpNotAvailable = 64,  ///< the workstation type cannot generate the GDP
  WorkstationIdentifierInvalid = 65,
  // Output attributes
  BundleIndexInvalid = 100,
  RepresentationNotDefined = 101,
  RepresentationNotPredefined = 102,
  TableFull = 103,  ///< a bundle, pattern or colour table
  LinetypeNotAvailable = 104,
  MarkerTypeNotAvailable = 105,
  FontNotAvailable = 106,
  EdgetypeNotAvailable = 107,
  ColourModelNotAvailable = 110,
  HlhsrModeNotAvailable = 111,
  PatternIndexInvalid = 112,
  ColourIndexInvalid = 113,
  ViewIndexInvalid = 114,
  ViewIndexNotSettable = 115,
  PatternDimensionsInvalid = 116,
  ColourArrayDimensionsInvalid = 117,
  ColourOutOfRange = 118,
  // Transformations and viewing
  ViewTableFull = 150,
  WindowInvalid = 151,
  ViewportInvalid = 152,
  ViewClippingLimitsInvalid = 153,
  ViewClippingLimitsOutsideNpc = 154,
  ProjectionViewportOutsideNpc = 155,
  WorkstationWindowOutsideNpc = 156,
  WorkstationViewportOutsideDisplay = 157,
  FrontEqualsBackPlane = 158,
  ViewPlaneNormalZero = 159,
  ViewUpVectorZero = 160,
  ViewUpParallelToNormal = 161,
  ProjectionReferencePointBetweenPlanes = 162,
  ProjectionReferencePointOnViewPlane = 163,
  BackPlaneInFrontOfFrontPlane = 164,
  // Structures
  IgnoringNonexistentStructures = 200,  ///< warning
  StructureDoesNotExist = 201,
  ElementDoesNotExist = 202,
  StartPathNotFound = 203,
  SearchCeilingOutOfRange = 204,
  LabelNotFound = 205,
  LabelsNotFound = 206,
  PathDepthInvalid = 207,
  DisplayPriorityOutOfRange = 208,
  // Input
  InputDeviceNotAvailable = 250,
  InputDeviceNotInRequestMode = 251,
  InputDeviceNotInSampleMode = 252,
  PromptEchoTypeNotAvailable = 253,  ///< warning: prompt/echo type 1 is used
  EchoVolumeInvalid = 254,
  EchoVolumeOutsideDevice = 255,
  InputQueueOverflow = 256,  ///< warning
  InputQueueNotOverflowed = 257,
  InputQueueOverflowWorkstationClosed = 258,  ///< warning
  InputClassMismatch = 259,
  InputDataRecordInvalid = 260,
  InitialValueInvalid = 261,
  StrokeBufferTooSmall = 262,
  StringBufferTooSmall = 263,
  // Archives
  ArchiveCannotOpen = 400,
  TooManyArchives = 401,
  ArchiveIdentifierInUse = 402,
  NotAnArchive = 403,
  ArchiveNotOpen = 404,
  ArchiveConflictAbandon = 405,
  ArchiveFull = 406,                 ///< warning
  ArchiveMissingStructures = 407,    ///< warning
  ArchiveMissingCreatedEmpty = 408,  ///< warning
  // System
  StorageOverflow = 900,
  StartIndexOutOfRange = 2201,
  EnumerationOutOfRange = 2202,
  // Implementation-defined (negative, as ISO 9592 reserves them)
  NetworkWouldBeCyclic = -100,  ///< an EXECUTE would make the structure network cyclic
  PointAtInfinity = -101,       ///< TRANSFORM POINT: homogeneous w is 0
  ValueNotFinite = -102,        ///< a matrix or coordinate is NaN or infinite
  NoFontMetrics = -103,         ///< INQUIRE TEXT EXTENT: the workstation type measures no text
};

/// The ISO text for an error number, starting "Ignoring function, ..." where the standard does.
std::string_view errorText(ErrorCode code) noexcept;

/// True for the numbers the standard classes as warnings: the function was executed.
bool isWarning(ErrorCode code) noexcept;

/// "205: Ignoring function, the label does not exist ..." — number and text.
std::string describe(ErrorCode code);

/// One ERROR LOGGING line, newline included: "PHIGS error 205 in SET ELEMENT POINTER AT LABEL:
/// Ignoring function, ...". The number is an int for the C binding's own (negative) numbers.
std::string errorLogLine(int number, std::string_view function, std::string_view text);

}  // namespace phigs
