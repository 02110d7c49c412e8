#include <phigs/error.hpp>

#include <string>

namespace phigs {

std::string_view errorText(ErrorCode code) noexcept {
  switch (code) {
    case ErrorCode::None:
      return "no error";
    case ErrorCode::RequiresPhigsClosed:
      return "Ignoring function, function requires state (PHCL, WSCL, STCL, ARCL)";
    case ErrorCode::RequiresPhigsOpen:
      return "Ignoring function, function requires state (PHOP, *, *, *)";
    case ErrorCode::RequiresWorkstationOpen:
      return "Ignoring function, function requires state (PHOP, WSOP, *, *)";
    case ErrorCode::RequiresAllClosed:
      return "Ignoring function, function requires state (PHOP, WSCL, STCL, ARCL)";
    case ErrorCode::RequiresStructureOpen:
      return "Ignoring function, function requires state (PHOP, *, STOP, *)";
    case ErrorCode::RequiresStructureClosed:
      return "Ignoring function, function requires state (PHOP, *, STCL, *)";
    case ErrorCode::RequiresArchiveOpen:
      return "Ignoring function, function requires state (PHOP, *, *, AROP)";
    case ErrorCode::WorkstationTypeInvalid:
      return "Ignoring function, the specified workstation type is invalid";
    case ErrorCode::WorkstationIdentifierInUse:
      return "Ignoring function, the specified workstation identifier is in use";
    case ErrorCode::WorkstationNotOpen:
      return "Ignoring function, the specified workstation is not open";
    case ErrorCode::WorkstationCannotOpen:
      return "Ignoring function, the specified workstation cannot be opened";
    case ErrorCode::WorkstationCategoryMI:
      return "Ignoring function, the specified workstation is of category MI";
    case ErrorCode::WorkstationNoOutput:
      return "Ignoring function, the specified workstation does not have output capability";
    case ErrorCode::WorkstationNotOutin:
      return "Ignoring function, the specified workstation is not of category OUTIN";
    case ErrorCode::WorkstationNotInput:
      return "Ignoring function, specified workstation is neither of category INPUT nor of category OUTIN";
    case ErrorCode::WorkstationCategoryMO:
      return "Ignoring function, the specified workstation is of category MO";
    case ErrorCode::TooManyWorkstations:
      return "Ignoring function, opening this workstation would exceed the maximum number of simultaneously open "
             "workstations";
    case ErrorCode::GdpNotAvailable:
      return "Ignoring function, the specified workstation type is not able to generate the specified generalized "
             "drawing primitive";
    case ErrorCode::WorkstationIdentifierInvalid:
      return "Ignoring function, the specified workstation identifier is invalid";
    case ErrorCode::BundleIndexInvalid:
      return "Ignoring function, the bundle index value is less than one";
    case ErrorCode::RepresentationNotDefined:
      return "Ignoring function, the specified representation has not been defined";
    case ErrorCode::RepresentationNotPredefined:
      return "Ignoring function, the specified representation has not been predefined on this workstation";
    case ErrorCode::TableFull:
      return "Ignoring function, setting this bundle table entry would exceed the maximum number of entries allowed in "
             "the workstation bundle table";
    case ErrorCode::FontNotAvailable:
      return "Ignoring function, the specified font is not available for the requested text precision on the specified "
             "workstation";
    case ErrorCode::EdgetypeNotAvailable:
      return "Ignoring function, the specified edgetype is not available on the specified workstation";
    case ErrorCode::LinetypeNotAvailable:
      return "Ignoring function, the specified linetype is not available on the specified workstation";
    case ErrorCode::MarkerTypeNotAvailable:
      return "Ignoring function, the specified marker type is not available on the specified workstation";
    case ErrorCode::ColourModelNotAvailable:
      return "Ignoring function, the specified colour model is not available on the workstation";
    case ErrorCode::HlhsrModeNotAvailable:
      return "Ignoring function, the specified HLHSR mode is not available on the specified workstation";
    case ErrorCode::PatternIndexInvalid:
      return "Ignoring function, the pattern index value is less than one";
    case ErrorCode::PatternDimensionsInvalid:
      return "Ignoring function, one of the dimensions of pattern colour index array is less than one";
    case ErrorCode::ColourArrayDimensionsInvalid:
      return "Ignoring function, one of the dimensions of the colour index array is less than zero";
    case ErrorCode::ColourIndexInvalid:
      return "Ignoring function, the colour index value is less than zero";
    case ErrorCode::ViewIndexInvalid:
      return "Ignoring function, the view index value is less than zero";
    case ErrorCode::ViewIndexNotSettable:
      return "Ignoring function, the view index value is less than one";
    case ErrorCode::ColourOutOfRange:
      return "Ignoring function, one of the components of the colour specification is out of range";
    case ErrorCode::ViewTableFull:
      return "Ignoring function, setting this view table entry would exceed the maximum number of entries allowed in "
             "the workstation view table";
    case ErrorCode::WindowInvalid:
      return "Ignoring function, invalid window; XMIN >= XMAX, YMIN >= YMAX or ZMIN > ZMAX";
    case ErrorCode::ViewportInvalid:
      return "Ignoring function, invalid viewport; XMIN >= XMAX, YMIN >= YMAX or ZMIN > ZMAX";
    case ErrorCode::ViewClippingLimitsInvalid:
      return "Ignoring function, invalid view clipping limits; XMIN >= XMAX, YMIN >= YMAX or ZMIN > ZMAX";
    case ErrorCode::ViewClippingLimitsOutsideNpc:
      return "Ignoring function, the view clipping limits are not within NPC range";
    case ErrorCode::ProjectionViewportOutsideNpc:
      return "Ignoring function, the projection viewport limits are not within NPC range";
    case ErrorCode::WorkstationWindowOutsideNpc:
      return "Ignoring function, the workstation window limits are not within NPC range";
    case ErrorCode::WorkstationViewportOutsideDisplay:
      return "Ignoring function, the workstation viewport is not within display space";
    case ErrorCode::FrontEqualsBackPlane:
      return "Ignoring function, front plane and back plane distances are equal when z-extent of the projection "
             "viewport is non-zero";
    case ErrorCode::ViewPlaneNormalZero:
      return "Ignoring function, the view plane normal vector has length zero";
    case ErrorCode::ViewUpVectorZero:
      return "Ignoring function, the view up vector has length zero";
    case ErrorCode::ViewUpParallelToNormal:
      return "Ignoring function, the view up and view plane normal vectors are parallel thus the viewing coordinate "
             "system cannot be established";
    case ErrorCode::ProjectionReferencePointBetweenPlanes:
      return "Ignoring function, the projection reference point is between the front and back planes";
    case ErrorCode::ProjectionReferencePointOnViewPlane:
      return "Ignoring function, the projection reference point cannot be positioned on the view plane";
    case ErrorCode::BackPlaneInFrontOfFrontPlane:
      return "Ignoring function, the back plane is in front of the front plane";
    case ErrorCode::IgnoringNonexistentStructures:
      return "Warning, ignoring structures that do not exist";
    case ErrorCode::StructureDoesNotExist:
      return "Ignoring function, the specified structure does not exist";
    case ErrorCode::ElementDoesNotExist:
      return "Ignoring function, the specified element does not exist";
    case ErrorCode::StartPathNotFound:
      return "Ignoring function, specified starting path not found in CSS";
    case ErrorCode::SearchCeilingOutOfRange:
      return "Ignoring function, specified search ceiling index out of range";
    case ErrorCode::LabelNotFound:
      return "Ignoring function, the label does not exist in the open structure between the element pointer and the "
             "end of the structure";
    case ErrorCode::LabelsNotFound:
      return "Ignoring function, one or both of the labels does not exist in the open structure between the element "
             "pointer and the end of the structure";
    case ErrorCode::PathDepthInvalid:
      return "Ignoring function, the specified path depth is less than zero";
    case ErrorCode::DisplayPriorityOutOfRange:
      return "Ignoring function, the display priority is out of range";
    case ErrorCode::InputDeviceNotAvailable:
      return "Ignoring function, the specified device is not available on the specified workstation";
    case ErrorCode::InputDeviceNotInRequestMode:
      return "Ignoring function, the function requires the input device to be in REQUEST mode";
    case ErrorCode::InputDeviceNotInSampleMode:
      return "Ignoring function, the function requires the input device to be in SAMPLE mode";
    case ErrorCode::PromptEchoTypeNotAvailable:
      return "Warning, the specified prompt/echo type is not available on the specified workstation. Prompt/echo type "
             "one will be used in its place";
    case ErrorCode::EchoVolumeInvalid:
      return "Ignoring function, invalid echo area/volume; XMIN >= XMAX, YMIN >= YMAX or ZMIN > ZMAX";
    case ErrorCode::EchoVolumeOutsideDevice:
      return "Ignoring function, one of the echo area/volume boundary points is outside the range of the device";
    case ErrorCode::InputQueueOverflow:
      return "Warning, the input queue has overflowed";
    case ErrorCode::InputQueueNotOverflowed:
      return "Ignoring function, input queue has not overflowed";
    case ErrorCode::InputQueueOverflowWorkstationClosed:
      return "Warning, input queue has overflowed, but associated workstation has been closed";
    case ErrorCode::InputClassMismatch:
      return "Ignoring function, the input device class of the current input report does not match the class being "
             "requested";
    case ErrorCode::InputDataRecordInvalid:
      return "Ignoring function, one of the fields within the input device data record is in error";
    case ErrorCode::InitialValueInvalid:
      return "Ignoring function, initial value is invalid";
    case ErrorCode::StrokeBufferTooSmall:
      return "Ignoring function, number of points in the initial stroke is greater than the buffer size";
    case ErrorCode::StringBufferTooSmall:
      return "Ignoring function, length of the initial string is greater than the buffer size";
    case ErrorCode::ArchiveCannotOpen:
      return "Ignoring function, the archive file cannot be opened";
    case ErrorCode::TooManyArchives:
      return "Ignoring function, opening this archive file would exceed the maximum number of simultaneously open "
             "archive files";
    case ErrorCode::ArchiveIdentifierInUse:
      return "Ignoring function, archive file identifier already in use";
    case ErrorCode::NotAnArchive:
      return "Ignoring function, the archive file is not a PHIGS archive file";
    case ErrorCode::ArchiveNotOpen:
      return "Ignoring function, the specified archive file is not open";
    case ErrorCode::ArchiveConflictAbandon:
      return "Ignoring function, name conflict occurred while conflict resolution flag has value ABANDON";
    case ErrorCode::ArchiveFull:
      return "Warning, the archive file is full. Any structures that were archived were archived in total";
    case ErrorCode::ArchiveMissingStructures:
      return "Warning, some of the specified structures do not exist on the archive file";
    case ErrorCode::ArchiveMissingCreatedEmpty:
      return "Warning, some of the specified structures do not exist on the archive file. PHIGS will create empty "
             "structures in their places";
    case ErrorCode::StorageOverflow:
      return "Storage overflow has occurred in PHIGS";
    case ErrorCode::StartIndexOutOfRange:
      return "Start index is out of range";
    case ErrorCode::EnumerationOutOfRange:
      return "Ignoring function, enumeration type out of range";
    case ErrorCode::NetworkWouldBeCyclic:
      return "Ignoring function, the structure network would become cyclic (a structure would execute itself or one of "
             "its ancestors)";
    case ErrorCode::PointAtInfinity:
      return "Ignoring function, the transformed point is at infinity (homogeneous coordinate w is zero)";
    case ErrorCode::ValueNotFinite:
      return "Ignoring function, a coordinate or matrix entry is not a finite number";
    case ErrorCode::NoFontMetrics:
      return "Ignoring function, this workstation type has no font metrics to measure text with";
  }
  return "unknown error";
}

bool isWarning(ErrorCode code) noexcept {
  switch (code) {
    case ErrorCode::IgnoringNonexistentStructures:
    case ErrorCode::PromptEchoTypeNotAvailable:
    case ErrorCode::InputQueueOverflow:
    case ErrorCode::InputQueueOverflowWorkstationClosed:
    case ErrorCode::ArchiveFull:
    case ErrorCode::ArchiveMissingStructures:
    case ErrorCode::ArchiveMissingCreatedEmpty:
      return true;
    default:
      return false;
  }
}

std::string errorLogLine(int number, std::string_view function, std::string_view text) {
  std::string line = "PHIGS error " + std::to_string(number) + " in ";
  line.append(function).append(": ").append(text) += '\n';
  return line;
}

std::string describe(ErrorCode code) {
  return std::to_string(static_cast<int>(code)) + ": " + std::string(errorText(code));
}

}  // namespace phigs
