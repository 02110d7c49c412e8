#pragma once
/// \file `Phigs`: an open PHIGS session — the PHIGS state list (open structure, element
/// pointer, edit mode, error handling), the central structure store and the open workstations.
///
/// Every PHIGS function is a member named after it. Functions return the ISO error number
/// (ErrorCode::None on success) and also report it to the error handler, as ERROR HANDLING
/// does; a function that fails changes nothing. Inquiries never call the handler: they return
/// their error indicator in the result, like the C binding's `error_ind`.
#include <phigs/element.hpp>
#include <phigs/error.hpp>
#include <phigs/gdp.hpp>
#include <phigs/input.hpp>
#include <phigs/structure_store.hpp>
#include <phigs/workstation.hpp>
#include <phigs/workstation_description.hpp>

#include <functional>
#include <iosfwd>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace phigs {

enum class EditMode : int { Insert = 0, Replace = 1 };
enum class StructureStatus : int { NonExistent = 0, Empty = 1, NotEmpty = 2 };
/// DELETE STRUCTURE NETWORK reference handling (PFLAG_DEL 0, PFLAG_KEEP 1).
enum class ReferenceFlag : int { Delete = 0, Keep = 1 };
enum class SearchDirection : int { Backward = 0, Forward = 1 };
enum class ErrorHandlingMode : int { Off = 0, On = 1 };
/// SET CONFLICT RESOLUTION values (PRES_MAINTAIN 0, PRES_ABANDON 1, PRES_UPD 2).
enum class ConflictResolution : int { Maintain = 0, Abandon = 1, Update = 2 };
/// Structures as an archive holds them: identifier → elements.
using ArchivedStructures = std::map<StructureId, std::vector<Element>>;
/// What INQUIRE ... REPRESENTATION returns (Pinq_type: PINQ_SET 0, PINQ_REALIZED 1): the entry
/// as set (an undefined index is error 101), or as drawn (an undefined index gives bundle 1).
enum class ReturnedValues : int { Set = 0, Realized = 1 };

/// INQUIRE ... results: the error indicator and the value (meaningful only without error).
template <class T>
struct Inquiry {
  ErrorCode error = ErrorCode::None;
  T value{};
  explicit operator bool() const noexcept { return error == ErrorCode::None; }
};

/// INQUIRE MODELLING CLIPPING FACILITIES (the PHIGS description table).
struct ModellingClippingFacilities {
  /// The number of distinct half-spaces a volume is guaranteed to clip by. The traversal keeps
  /// any number and the VTK workstation, the exporter and the spatial search apply them all
  /// (they clip on the CPU, not with the OpenGL mapper's 6 planes): this is what is promised.
  int distinctPlanes = 0;
  std::vector<ModellingClippingOperator> operators;
  bool operator==(const ModellingClippingFacilities&) const = default;
};

/// ELEMENT SEARCH result: found element number, or nullopt for status FAILURE.
using SearchResult = std::optional<int>;

class Phigs {
 public:
  /// Receives every error a non-inquiry function raises: number and PHIGS function name.
  using ErrorHandler = std::function<void(ErrorCode, std::string_view function)>;
  /// Creates the device of a workstation type at OPEN WORKSTATION.
  using WorkstationFactory = std::function<std::unique_ptr<Workstation>(WorkstationId, const std::string& connection)>;
  static constexpr int maxOpenWorkstations = 16;
  /// Archive files open at once (the archive functions live in phigs::script and the C binding).
  static constexpr int maxOpenArchiveFiles = 8;

  /// OPEN PHIGS: an empty store, edit mode INSERT, error handling ON, errors logged to
  /// `errorFile` (OPEN PHIGS's error file; it must outlive the session).
  explicit Phigs(std::ostream& errorFile);
  /// OPEN PHIGS with errors logged to stderr.
  Phigs();
  /// CLOSE PHIGS: closes any open workstations (with their implicit update).
  ~Phigs();
  Phigs(const Phigs&) = delete;
  Phigs& operator=(const Phigs&) = delete;

  // ---- Error handling
  /// Replaces the error handler (the default one is errorLoggingHandler()); an empty handler
  /// reports to nobody.
  void setErrorHandler(ErrorHandler handler);
  /// ERROR LOGGING: writes "PHIGS error N in FUNCTION: text" to the session's error file. The
  /// default handler does just this; a program's own handler may call it too, as ISO allows.
  void errorLogging(ErrorCode code, std::string_view function) const;
  /// The default error handler (ERROR HANDLING): calls errorLogging.
  ErrorHandler errorLoggingHandler() const;
  void setErrorHandlingMode(ErrorHandlingMode mode);
  ErrorHandlingMode errorHandlingMode() const noexcept { return errorMode_; }
  /// Receives the errors that ERROR HANDLING MODE OFF keeps from the error handler: a host that
  /// promised to stop at the first error (`phigs run --strict`) must see them all the same.
  void setSilencedErrorHandler(ErrorHandler handler);

  // ---- Structure editing
  ErrorCode openStructure(StructureId id);
  ErrorCode closeStructure();
  ErrorCode setEditMode(EditMode mode);
  ErrorCode setElementPointer(int elementNumber);
  ErrorCode offsetElementPointer(int offset);
  ErrorCode setElementPointerAtLabel(int label);
  ErrorCode deleteElement();
  ErrorCode deleteElementRange(int first, int second);
  ErrorCode deleteElementsBetweenLabels(int label1, int label2);
  ErrorCode emptyStructure(StructureId id);
  ErrorCode deleteStructure(StructureId id);
  ErrorCode deleteStructureNetwork(StructureId id, ReferenceFlag flag);
  ErrorCode deleteAllStructures();
  ErrorCode copyAllElementsFromStructure(StructureId id);
  ErrorCode changeStructureIdentifier(StructureId original, StructureId result);
  ErrorCode changeStructureReferences(StructureId original, StructureId result);
  ErrorCode changeStructureIdentifierAndReferences(StructureId original, StructureId result);

  /// Creates an element at the element pointer by the edit-mode rule (the one place it lives):
  /// INSERT, or EP = 0 → inserted after EP, EP advances onto it; REPLACE → element EP replaced.
  ErrorCode addElement(Element element);

  // Element-creating functions by their PHIGS names: each adds its element (addElement).
  ErrorCode setLocalTransformation3(const Matrix4& m, ComposeType t, std::string name = {}) {
    return addElement(SetLocalTransformation3{m, t, std::move(name)});
  }
  ErrorCode setLocalTransformation(const Matrix3& m, ComposeType t, std::string name = {}) {
    return addElement(SetLocalTransformation{m, t, std::move(name)});
  }
  ErrorCode setGlobalTransformation3(const Matrix4& m, std::string name = {}) {
    return addElement(SetGlobalTransformation3{m, std::move(name)});
  }
  ErrorCode setGlobalTransformation(const Matrix3& m, std::string name = {}) {
    return addElement(SetGlobalTransformation{m, std::move(name)});
  }
  ErrorCode executeStructure(StructureId id) { return addElement(ExecuteStructure{id}); }
  ErrorCode label(int l) { return addElement(Label{l}); }
  ErrorCode applicationData(std::string data) { return addElement(ApplicationData{std::move(data)}); }
  /// GENERALIZED STRUCTURE ELEMENT: stored, archived and traced whatever its identifier; no GSE
  /// is registered, so traversal passes over it.
  ErrorCode generalizedStructureElement(int identifier, std::string data) {
    return addElement(GeneralizedStructureElement{identifier, std::move(data)});
  }
  ErrorCode polyline3(std::vector<Point3> p) { return addElement(Polyline3{std::move(p)}); }
  ErrorCode polyline(std::vector<Point2> p) { return addElement(Polyline{std::move(p)}); }
  ErrorCode polymarker3(std::vector<Point3> p) { return addElement(Polymarker3{std::move(p)}); }
  ErrorCode polymarker(std::vector<Point2> p) { return addElement(Polymarker{std::move(p)}); }
  ErrorCode fillArea3(std::vector<Point3> p) { return addElement(FillArea3{std::move(p)}); }
  ErrorCode fillArea(std::vector<Point2> p) { return addElement(FillArea{std::move(p)}); }
  ErrorCode fillAreaSet3(std::vector<std::vector<Point3>> s) { return addElement(FillAreaSet3{std::move(s)}); }
  ErrorCode fillAreaSet(std::vector<std::vector<Point2>> s) { return addElement(FillAreaSet{std::move(s)}); }
  /// CELL ARRAY 3 / CELL ARRAY: 117 if a dimension is below 0 or the array does not hold dx · dy
  /// indices, 113 if an index is below 0.
  ErrorCode cellArray3(const Point3& p, const Point3& q, const Point3& r, ColourIndexArray c) {
    return addElement(CellArray3{p, q, r, std::move(c)});
  }
  ErrorCode cellArray(const Point2& p, const Point2& q, ColourIndexArray c) {
    return addElement(CellArray{p, q, std::move(c)});
  }
  ErrorCode generalizedDrawingPrimitive3(std::vector<Point3> points, int identifier, std::vector<double> data) {
    return addElement(GeneralizedDrawingPrimitive3{identifier, std::move(data), std::move(points)});
  }
  ErrorCode generalizedDrawingPrimitive(std::vector<Point2> points, int identifier, std::vector<double> data) {
    return addElement(GeneralizedDrawingPrimitive{identifier, std::move(data), std::move(points)});
  }
  ErrorCode text3(const Point3& p, const std::array<Vector3, 2>& d, std::string t) {
    return addElement(Text3{p, d, std::move(t)});
  }
  ErrorCode text(const Point2& p, std::string t) { return addElement(Text{p, std::move(t)}); }
  ErrorCode setPolylineColourIndex(int i) { return addElement(SetPolylineColourIndex{i}); }
  ErrorCode setLinetype(int t) { return addElement(SetLinetype{t}); }
  ErrorCode setLinewidthScaleFactor(double f) { return addElement(SetLinewidthScaleFactor{f}); }
  ErrorCode setPolymarkerColourIndex(int i) { return addElement(SetPolymarkerColourIndex{i}); }
  ErrorCode setMarkerType(int t) { return addElement(SetMarkerType{t}); }
  ErrorCode setMarkerSizeScaleFactor(double f) { return addElement(SetMarkerSizeScaleFactor{f}); }
  ErrorCode setInteriorColourIndex(int i) { return addElement(SetInteriorColourIndex{i}); }
  ErrorCode setInteriorStyle(InteriorStyle s) { return addElement(SetInteriorStyle{s}); }
  ErrorCode setEdgeColourIndex(int i) { return addElement(SetEdgeColourIndex{i}); }
  ErrorCode setEdgeFlag(EdgeFlag f) { return addElement(SetEdgeFlag{f}); }
  ErrorCode setEdgetype(int t) { return addElement(SetEdgetype{t}); }
  ErrorCode setEdgewidthScaleFactor(double f) { return addElement(SetEdgewidthScaleFactor{f}); }
  ErrorCode setTextColourIndex(int i) { return addElement(SetTextColourIndex{i}); }
  ErrorCode setCharacterHeight(double h) { return addElement(SetCharacterHeight{h}); }
  ErrorCode setCharacterUpVector(const Vector2& u) { return addElement(SetCharacterUpVector{u}); }
  ErrorCode setTextPath(TextPath p) { return addElement(SetTextPath{p}); }
  ErrorCode addNamesToSet(std::vector<int> n) { return addElement(AddNamesToSet{std::move(n)}); }
  ErrorCode removeNamesFromSet(std::vector<int> n) { return addElement(RemoveNamesFromSet{std::move(n)}); }
  ErrorCode setPickIdentifier(int p) { return addElement(SetPickIdentifier{p}); }
  ErrorCode setViewIndex(int v) { return addElement(SetViewIndex{v}); }
  ErrorCode setTextFont(int font) { return addElement(SetTextFont{font}); }
  ErrorCode setTextPrecision(TextPrecision p) { return addElement(SetTextPrecision{p}); }
  ErrorCode setCharacterExpansionFactor(double f) { return addElement(SetCharacterExpansionFactor{f}); }
  ErrorCode setCharacterSpacing(double s) { return addElement(SetCharacterSpacing{s}); }
  ErrorCode setTextAlignment(const TextAlignment& a) { return addElement(SetTextAlignment{a}); }
  ErrorCode annotationTextRelative3(const Point3& p, const Vector3& o, std::string t) {
    return addElement(AnnotationText3{p, o, std::move(t)});
  }
  ErrorCode annotationTextRelative(const Point2& p, const Vector2& o, std::string t) {
    return addElement(AnnotationText{p, o, std::move(t)});
  }
  ErrorCode setAnnotationTextCharacterHeight(double h) { return addElement(SetAnnotationTextCharacterHeight{h}); }
  ErrorCode setAnnotationTextCharacterUpVector(const Vector2& up) {
    return addElement(SetAnnotationTextCharacterUpVector{up});
  }
  ErrorCode setAnnotationTextPath(TextPath p) { return addElement(SetAnnotationTextPath{p}); }
  ErrorCode setAnnotationTextAlignment(const TextAlignment& a) { return addElement(SetAnnotationTextAlignment{a}); }
  ErrorCode setAnnotationStyle(int style) { return addElement(SetAnnotationStyle{style}); }
  ErrorCode setInteriorStyleIndex(int index) { return addElement(SetInteriorStyleIndex{index}); }
  ErrorCode setPatternSize(const Vector2& size) { return addElement(SetPatternSize{size}); }
  ErrorCode setPatternReferencePoint(const Point2& p) { return addElement(SetPatternReferencePoint{p}); }
  ErrorCode setPatternReferencePointAndVectors(const Point3& p, const std::array<Vector3, 2>& v) {
    return addElement(SetPatternReferencePointAndVectors{p, v});
  }
  ErrorCode setModellingClippingVolume3(ModellingClippingOperator op, std::vector<HalfSpace3> h) {
    return addElement(SetModellingClippingVolume3{op, std::move(h)});
  }
  ErrorCode setModellingClippingVolume(ModellingClippingOperator op, std::vector<HalfSpace> h) {
    return addElement(SetModellingClippingVolume{op, std::move(h)});
  }
  ErrorCode setModellingClippingIndicator(ClippingIndicator i) { return addElement(SetModellingClippingIndicator{i}); }
  ErrorCode restoreModellingClippingVolume() { return addElement(RestoreModellingClippingVolume{}); }
  ErrorCode setPolylineIndex(int index) { return addElement(SetPolylineIndex{index}); }
  ErrorCode setPolymarkerIndex(int index) { return addElement(SetPolymarkerIndex{index}); }
  ErrorCode setTextIndex(int index) { return addElement(SetTextIndex{index}); }
  ErrorCode setInteriorIndex(int index) { return addElement(SetInteriorIndex{index}); }
  ErrorCode setEdgeIndex(int index) { return addElement(SetEdgeIndex{index}); }
  ErrorCode setIndividualAsf(Aspect aspect, AspectSourceFlag flag) {
    return addElement(SetIndividualAsf{aspect, flag});
  }
  ErrorCode setHlhsrIdentifier(int identifier) { return addElement(SetHlhsrIdentifier{identifier}); }

  // ---- Archives: the file format lives in phigs::script; the CSS side lives here.
  /// SET CONFLICT RESOLUTION. ISO defaults: archival UPDATE, retrieval ABANDON.
  ErrorCode setConflictResolution(ConflictResolution archival, ConflictResolution retrieval);
  std::pair<ConflictResolution, ConflictResolution> inquireConflictResolution() const noexcept {
    return {archivalResolution_, retrievalResolution_};
  }
  /// RETRIEVE STRUCTURES: copies the `requested` structures of `archive` into the CSS. A
  /// requested identifier that also exists in the CSS is a conflict, resolved by the retrieval
  /// flag: ABANDON → error 405 and nothing is retrieved; MAINTAIN → the CSS copy stays; UPDATE →
  /// the CSS structure is emptied (keeping references to it and its postings) and refilled.
  /// Requested identifiers missing from the archive give warning 408 and an empty structure.
  /// Elements are added regardless of the edit mode; the open structure stays open, with its
  /// element pointer clamped. A retrieval that would make the network cyclic is refused (−100).
  ErrorCode retrieveStructures(const ArchivedStructures& archive, const std::vector<StructureId>& requested);
  /// RETRIEVE STRUCTURE NETWORKS: the `roots` and every structure of `archive` they execute,
  /// directly or not (a structure they execute that the archive does not hold is not retrieved:
  /// the EXECUTE creates it if needed); otherwise as RETRIEVE STRUCTURES.
  ErrorCode retrieveStructureNetworks(const ArchivedStructures& archive, const std::vector<StructureId>& roots);
  /// RETRIEVE ALL STRUCTURES.
  ErrorCode retrieveAllStructures(const ArchivedStructures& archive);

  // ---- Structure inquiries (never call the error handler)
  /// INQUIRE OPEN STRUCTURE: the open structure, or nullopt (status NONE).
  std::optional<StructureId> inquireOpenStructure() const noexcept { return open_; }
  EditMode inquireEditMode() const noexcept { return editMode_; }
  Inquiry<int> inquireElementPointer() const;
  /// INQUIRE CURRENT ELEMENT TYPE: NIL at EP = 0.
  Inquiry<ElementType> inquireCurrentElementType() const;
  /// INQUIRE CURRENT ELEMENT CONTENT: nullopt (NIL, no content) at EP = 0.
  Inquiry<std::optional<Element>> inquireCurrentElementContent() const;
  Inquiry<ElementType> inquireElementType(StructureId id, int elementNumber) const;
  Inquiry<std::optional<Element>> inquireElementContent(StructureId id, int elementNumber) const;
  StructureStatus inquireStructureStatus(StructureId id) const;
  std::vector<StructureId> inquireStructureIdentifiers() const { return store_.identifiers(); }
  Inquiry<std::vector<Path>> inquirePathsToAncestors(StructureId id, PathOrder order, int depth) const;
  Inquiry<std::vector<Path>> inquirePathsToDescendants(StructureId id, PathOrder order, int depth) const;
  /// The same, stopped after `maxPaths` distinct paths (StructureStore::PathList::complete
  /// says whether there were more): a few structures can have 2^60 paths.
  Inquiry<StructureStore::PathList> inquirePathsToAncestors(StructureId id, PathOrder order, int depth,
                                                            std::size_t maxPaths) const;
  Inquiry<StructureStore::PathList> inquirePathsToDescendants(StructureId id, PathOrder order, int depth,
                                                              std::size_t maxPaths) const;
  /// ELEMENT SEARCH: from `start` (clamped, inclusive) in `direction`, the first element whose
  /// type is in `include` and not in `exclude` (ElementType::All / Nil as in ISO).
  Inquiry<SearchResult> elementSearch(StructureId id, int start, SearchDirection direction,
                                      const std::vector<ElementType>& include,
                                      const std::vector<ElementType>& exclude) const;

  /// INQUIRE MODELLING CLIPPING FACILITIES: 64 distinct planes (the PEX-SI's number), REPLACE
  /// and INTERSECT. Nothing fails: a Phigs object is an open PHIGS.
  static ModellingClippingFacilities inquireModellingClippingFacilities() {
    return {64, {ModellingClippingOperator::Replace, ModellingClippingOperator::Intersect}};
  }

  // ---- Workstations
  /// Makes a workstation type available to OPEN WORKSTATION, with its description table (the
  /// default one describes the core's state list alone: category OUTPUT, no input devices).
  /// Throws std::invalid_argument for a description without colours 0 and 1, view 0 or pattern 1.
  void registerWorkstationType(std::string type, WorkstationFactory factory, WorkstationDescription description = {});
  /// INQUIRE LIST OF AVAILABLE WORKSTATION TYPES, by name.
  std::vector<std::string> workstationTypes() const;

  // ---- Workstation description table inquiries (workstation_description.cpp). A type that
  // is not registered gives 52; a type without output gives 59 where the standard says so
  // (INPUT or MI), 57 for MI and 62 for MO where the entry needs a display.
  /// INQUIRE PHIGS FACILITIES.
  PhigsFacilities inquirePhigsFacilities() const;
  /// The whole description of `type` (52 if it is not registered).
  Inquiry<const WorkstationDescription*> inquireWorkstationDescription(const std::string& type) const;
  Inquiry<WorkstationCategory> inquireWorkstationCategory(const std::string& type) const;
  /// 59.
  Inquiry<WorkstationClassification> inquireWorkstationClassification(const std::string& type) const;
  /// INQUIRE DISPLAY SPACE SIZE 3 (57); the 2D inquiry is its x and y.
  Inquiry<DisplaySpaceSize> inquireDisplaySpaceSize3(const std::string& type) const;
  /// 59, 62.
  Inquiry<int> inquireNumberOfDisplayPrioritiesSupported(const std::string& type) const;
  /// 59.
  Inquiry<StateTableLengths> inquireWorkstationStateTableLengths(const std::string& type) const;
  /// 59.
  Inquiry<WorkstationAttributeDynamics> inquireDynamicsOfWorkstationAttributes(const std::string& type) const;
  /// 59.
  Inquiry<StructureDynamics> inquireDynamicsOfStructures(const std::string& type) const;
  /// 59.
  Inquiry<std::pair<DeferralMode, ModificationMode>> inquireDefaultDisplayUpdateState(const std::string& type) const;
  /// INQUIRE VIEW FACILITIES: the number of predefined views (57, 62).
  Inquiry<int> inquireViewFacilities(const std::string& type) const;
  /// 57, 114 if index < 0, 101 if it is not predefined.
  Inquiry<ViewRepresentation3> inquirePredefinedViewRepresentation(const std::string& type, int index) const;
  /// 59.
  Inquiry<ColourFacilities> inquireColourFacilities(const std::string& type) const;
  /// 59, 113 if index < 0, 102 if it is not predefined.
  Inquiry<Colour> inquirePredefinedColourRepresentation(const std::string& type, int index) const;
  /// INQUIRE PATTERN FACILITIES: the number of predefined patterns (59, 62).
  Inquiry<int> inquirePatternFacilities(const std::string& type) const;
  /// 59, 112 if index < 1, 102 if it is not predefined.
  Inquiry<PatternRepresentation> inquirePredefinedPatternRepresentation(const std::string& type, int index) const;
  /// INQUIRE HLHSR FACILITIES (59).
  Inquiry<HlhsrFacilities> inquireHlhsrFacilities(const std::string& type) const;
  /// INQUIRE COLOUR MODEL FACILITIES: the models and the default (59).
  Inquiry<ColourModelFacilities> inquireColourModelFacilities(const std::string& type) const;
  /// 59, 62.
  Inquiry<AnnotationFacilities> inquireAnnotationFacilities(const std::string& type) const;
  /// INQUIRE LIST OF AVAILABLE GENERALIZED DRAWING PRIMITIVES 3 (and the 2D inquiry: the same
  /// list, a GDP takes 2D points as 3D ones at z = 0): the type's description; 59, 62.
  Inquiry<std::vector<int>> inquireListOfAvailableGeneralizedDrawingPrimitives3(const std::string& type) const;
  /// INQUIRE GENERALIZED DRAWING PRIMITIVE 3 (and 2D): the attribute sets GDP `identifier` uses;
  /// 59, 62, 64 if the type does not list it.
  Inquiry<std::vector<GdpAttributeSet>> inquireGeneralizedDrawingPrimitive3(const std::string& type,
                                                                            int identifier) const;
  /// INQUIRE LIST OF AVAILABLE GENERALIZED STRUCTURE ELEMENTS: the registered GSEs
  /// (registeredGses(), none); 52 for an unknown type.
  Inquiry<std::vector<int>> inquireListOfAvailableGeneralizedStructureElements(const std::string& type) const;
  /// INQUIRE POLYLINE / POLYMARKER / TEXT / INTERIOR / EDGE FACILITIES: what the type draws and
  /// its number of predefined bundles (52, 59, 62).
  Inquiry<LineFacilities> inquirePolylineFacilities(const std::string& type) const;
  Inquiry<PolymarkerFacilities> inquirePolymarkerFacilities(const std::string& type) const;
  Inquiry<TextFacilities> inquireTextFacilities(const std::string& type) const;
  Inquiry<InteriorFacilities> inquireInteriorFacilities(const std::string& type) const;
  Inquiry<LineFacilities> inquireEdgeFacilities(const std::string& type) const;
  /// INQUIRE TEXT EXTENT: the extent of `request`'s string as the type draws it (52, 59, 62;
  /// 106 for a font the type lacks; -103 for a type without font metrics). An empty string
  /// has an empty extent at the origin.
  Inquiry<TextExtent> inquireTextExtent(const std::string& type, const TextExtentRequest& request) const;
  /// INQUIRE PREDEFINED POLYLINE / ... / EDGE REPRESENTATION: the bundle a workstation of the
  /// type opens with (52, 59, 100 if index < 1, 102 if it is not predefined).
  Inquiry<PolylineBundle> inquirePredefinedPolylineRepresentation(const std::string& type, int index) const;
  Inquiry<PolymarkerBundle> inquirePredefinedPolymarkerRepresentation(const std::string& type, int index) const;
  Inquiry<TextBundle> inquirePredefinedTextRepresentation(const std::string& type, int index) const;
  Inquiry<InteriorBundle> inquirePredefinedInteriorRepresentation(const std::string& type, int index) const;
  Inquiry<EdgeBundle> inquirePredefinedEdgeRepresentation(const std::string& type, int index) const;
  /// Devices of each class (index class − 1); 61 unless INPUT or OUTIN.
  Inquiry<std::array<int, 6>> inquireNumberOfAvailableLogicalInputDevices(const std::string& type) const;
  /// INQUIRE DEFAULT LOCATOR / ... DEVICE DATA (3): 61, 250 if the type has no such device.
  Inquiry<DefaultDeviceData> inquireDefaultDeviceData(const std::string& type, InputClass c, int device) const;
  ErrorCode openWorkstation(WorkstationId id, const std::string& type, const std::string& connection = {});
  ErrorCode closeWorkstation(WorkstationId id);
  /// The open workstation, or nullptr.
  Workstation* workstation(WorkstationId id) const;
  /// What a function addressed to workstation `id` must report first: error 3 when no
  /// workstation is open at all (ISO state (PHOP, WSOP, *, *)), 54 when this one is not, or None.
  ErrorCode workstationStateError(WorkstationId id) const noexcept;
  std::vector<WorkstationId> inquireOpenWorkstations() const;
  ErrorCode postStructure(WorkstationId ws, StructureId id, double priority);
  ErrorCode unpostStructure(WorkstationId ws, StructureId id);
  ErrorCode unpostAllStructures(WorkstationId ws);
  ErrorCode updateWorkstation(WorkstationId ws);
  ErrorCode redrawAllStructures(WorkstationId ws);
  /// SET DISPLAY UPDATE STATE: 2202 for a mode out of range. Every workstation here shows a
  /// change at the next UPDATE or REDRAW whatever the modes say (its dynamics are IRG).
  ErrorCode setDisplayUpdateState(WorkstationId ws, DeferralMode mode,
                                  ModificationMode modification = ModificationMode::Uqum);
  /// INQUIRE DISPLAY UPDATE STATE: the visual state is DEFERRED while a change of the picture
  /// (a posting, a representation, the window or viewport, a filter, an edit of a structure a
  /// posted network executes) waits for UPDATE or REDRAW, CORRECT after it.
  Inquiry<DisplayUpdateState> inquireDisplayUpdateState(WorkstationId ws) const;
  /// SET COLOUR REPRESENTATION: `colour`'s components in the workstation's colour model (RGB
  /// unless SET COLOUR MODEL says otherwise); 113 if index < 0, 118 a component outside [0, 1],
  /// 103 a full table.
  ErrorCode setColourRepresentation(WorkstationId ws, int index, const Colour& colour);
  /// SET HLHSR MODE: 3, 54, 59 (no output), 111 a mode the type's description does not list.
  /// The mode is requested; it becomes current at once if the type's HLHSR mode dynamics are
  /// IMM, else at the next UPDATE WORKSTATION or REDRAW ALL STRUCTURES.
  ErrorCode setHlhsrMode(WorkstationId ws, int mode);
  /// INQUIRE HLHSR MODE: 3, 54, 59.
  Inquiry<HlhsrModeState> inquireHlhsrMode(WorkstationId ws) const;
  /// SET COLOUR MODEL: 3, 54, 59 (no output), 110 a model the type's description does not list.
  /// SET and INQUIRE COLOUR REPRESENTATION speak `model` from now on; the table keeps its
  /// colours (it holds sRGB), so the picture does not change.
  ErrorCode setColourModel(WorkstationId ws, ColourModel model);
  /// INQUIRE COLOUR MODEL: 3, 54, 59.
  Inquiry<ColourModel> inquireColourModel(WorkstationId ws) const;
  ErrorCode setViewRepresentation3(WorkstationId ws, int index, const ViewRepresentation3& view);
  /// SET VIEW REPRESENTATION (2D): the entry expand2D(view) makes, with the errors of the 3D
  /// function (115, 150, 153, 154).
  ErrorCode setViewRepresentation(WorkstationId ws, int index, const ViewRepresentation& view);
  /// SET PATTERN REPRESENTATION: 112 if index < 1, 116 if dx or dy < 1 or the array does not
  /// hold dx · dy entries, 113 if a colour index < 0.
  ErrorCode setPatternRepresentation(WorkstationId ws, int index, const PatternRepresentation& pattern);
  /// SET POLYLINE / POLYMARKER / TEXT / INTERIOR / EDGE REPRESENTATION: after 3 and 54, error
  /// 100 if index < 1, 103 for a new index when the table holds maxBundleEntries, then the
  /// values: 104 linetype, 105 marker type, 106 font, 107 edgetype not available (bundles.hpp),
  /// 112 interior style PATTERN with a style index < 1, 2202 an enumeration out of range, 113 a
  /// colour index < 0, -102 a scale factor that is not finite.
  ErrorCode setPolylineRepresentation(WorkstationId ws, int index, const PolylineBundle& bundle);
  ErrorCode setPolymarkerRepresentation(WorkstationId ws, int index, const PolymarkerBundle& bundle);
  ErrorCode setTextRepresentation(WorkstationId ws, int index, const TextBundle& bundle);
  ErrorCode setInteriorRepresentation(WorkstationId ws, int index, const InteriorBundle& bundle);
  ErrorCode setEdgeRepresentation(WorkstationId ws, int index, const EdgeBundle& bundle);
  /// INQUIRE ... REPRESENTATION: 54, 100 if index < 1, 101 for an undefined index with SET
  /// (REALIZED gives bundle 1).
  Inquiry<PolylineBundle> inquirePolylineRepresentation(WorkstationId ws, int index, ReturnedValues type) const;
  Inquiry<PolymarkerBundle> inquirePolymarkerRepresentation(WorkstationId ws, int index, ReturnedValues type) const;
  Inquiry<TextBundle> inquireTextRepresentation(WorkstationId ws, int index, ReturnedValues type) const;
  Inquiry<InteriorBundle> inquireInteriorRepresentation(WorkstationId ws, int index, ReturnedValues type) const;
  Inquiry<EdgeBundle> inquireEdgeRepresentation(WorkstationId ws, int index, ReturnedValues type) const;
  /// MESSAGE: the workstation shows `text` to its operator (54 if it is not open; 3 if none is).
  ErrorCode message(WorkstationId ws, const std::string& text);
  ErrorCode setWorkstationWindow3(WorkstationId ws, const Limit3& window);
  ErrorCode setWorkstationViewport3(WorkstationId ws, const Limit3& viewport);
  /// SET WORKSTATION WINDOW / VIEWPORT (2D): x and y; z keeps its current range.
  ErrorCode setWorkstationWindow(WorkstationId ws, const Limit2& window);
  ErrorCode setWorkstationViewport(WorkstationId ws, const Limit2& viewport);
  ErrorCode setInvisibilityFilter(WorkstationId ws, const Filter& filter);
  ErrorCode setHighlightingFilter(WorkstationId ws, const Filter& filter);
  ErrorCode setPickFilter(WorkstationId ws, const Filter& filter);
  Inquiry<std::vector<PostedStructure>> inquirePostedStructures(WorkstationId ws) const;
  Inquiry<std::vector<WorkstationId>> inquireSetOfWorkstationsToWhichPosted(StructureId id) const;
  /// PICK (scriptable REQUEST PICK at a device position): error 54 if the workstation is not
  /// open, 60 if it has no pick device; nullopt value = status NONE (nothing picked).
  Inquiry<std::optional<PickPath>> pick(WorkstationId ws, double x, double y) const;
  // ---- Input (<phigs/input.hpp>; implemented in input.cpp). The workstation-addressed
  // functions report 54 (not open), 61 (no input devices), 250 (no such device); AWAIT EVENT
  // and GET ... report 3 when no workstation is open.
  /// INITIALIZE LOCATOR 3 (device in REQUEST mode, else 251): 114 view index < 0, 254 echo
  /// volume invalid, 255 outside [0, 1]; prompt/echo types other than 1 warn 253 and use 1.
  ErrorCode initializeLocator3(WorkstationId ws, int device, const LocatorMeasure& initial, int promptEchoType = 1,
                               const Limit3& echoVolume = {});
  /// INITIALIZE STROKE 3: 260 buffer size < 1, 262 more initial points than the buffer holds.
  ErrorCode initializeStroke3(WorkstationId ws, int device, const StrokeMeasure& initial, int promptEchoType = 1,
                              const Limit3& echoVolume = {}, int bufferSize = 64);
  /// INITIALIZE VALUATOR 3: 260 low >= high, 261 initial value outside [low, high].
  ErrorCode initializeValuator3(WorkstationId ws, int device, double initial, int promptEchoType = 1,
                                const Limit3& echoVolume = {}, double low = 0, double high = 1);
  /// INITIALIZE CHOICE 3: 261 status OK with an alternative outside 1 ... choiceAlternatives.
  ErrorCode initializeChoice3(WorkstationId ws, int device, const ChoiceMeasure& initial, int promptEchoType = 1,
                              const Limit3& echoVolume = {});
  /// INITIALIZE PICK 3: 261 status OK with an empty path; `order` applies to every measure.
  ErrorCode initializePick3(WorkstationId ws, int device, const PickMeasure& initial, int promptEchoType = 1,
                            const Limit3& echoVolume = {}, PathOrder order = PathOrder::TopFirst);
  /// INITIALIZE STRING 3: 260 buffer size < 1, 263 initial string longer than the buffer.
  ErrorCode initializeString3(WorkstationId ws, int device, const std::string& initial, int promptEchoType = 1,
                              const Limit3& echoVolume = {}, int bufferSize = 64);
  /// SET LOCATOR / STROKE / VALUATOR / CHOICE / PICK / STRING MODE: the measure restarts from
  /// the initial value; REQUEST mode stops the device taking the operator's actions.
  ErrorCode setInputMode(WorkstationId ws, InputClass c, int device, OperatingMode mode, EchoSwitch echo);
  ErrorCode setLocatorMode(WorkstationId ws, int d, OperatingMode m, EchoSwitch e) {
    return setInputMode(ws, InputClass::Locator, d, m, e);
  }
  ErrorCode setStrokeMode(WorkstationId ws, int d, OperatingMode m, EchoSwitch e) {
    return setInputMode(ws, InputClass::Stroke, d, m, e);
  }
  ErrorCode setValuatorMode(WorkstationId ws, int d, OperatingMode m, EchoSwitch e) {
    return setInputMode(ws, InputClass::Valuator, d, m, e);
  }
  ErrorCode setChoiceMode(WorkstationId ws, int d, OperatingMode m, EchoSwitch e) {
    return setInputMode(ws, InputClass::Choice, d, m, e);
  }
  ErrorCode setPickMode(WorkstationId ws, int d, OperatingMode m, EchoSwitch e) {
    return setInputMode(ws, InputClass::Pick, d, m, e);
  }
  ErrorCode setStringMode(WorkstationId ws, int d, OperatingMode m, EchoSwitch e) {
    return setInputMode(ws, InputClass::String, d, m, e);
  }
  /// REQUEST ...: 251 unless in REQUEST mode. Waits for the operator's trigger (status OK; for
  /// pick and choice the measure's status) or break (NO_IN). The operator acts through the
  /// scheduled actions first, then the workstation's waitForOperator; a workstation without an
  /// operator, or the request timeout passing, breaks.
  InputResult<LocatorMeasure> requestLocator3(WorkstationId ws, int device);
  InputResult<StrokeMeasure> requestStroke3(WorkstationId ws, int device);
  InputResult<double> requestValuator(WorkstationId ws, int device);
  InputResult<ChoiceMeasure> requestChoice(WorkstationId ws, int device);
  InputResult<PickMeasure> requestPick(WorkstationId ws, int device);
  InputResult<std::string> requestString(WorkstationId ws, int device);
  /// SAMPLE ...: 252 unless in SAMPLE mode; the current measure, without waiting.
  InputResult<LocatorMeasure> sampleLocator3(WorkstationId ws, int device);
  InputResult<StrokeMeasure> sampleStroke3(WorkstationId ws, int device);
  InputResult<double> sampleValuator(WorkstationId ws, int device);
  InputResult<ChoiceMeasure> sampleChoice(WorkstationId ws, int device);
  InputResult<PickMeasure> samplePick(WorkstationId ws, int device);
  InputResult<std::string> sampleString(WorkstationId ws, int device);
  /// AWAIT EVENT: the first queued report becomes the current event report (class NONE: the
  /// queue stayed empty for `timeoutSeconds`, and the current report is cleared). Warns 256 once
  /// after the queue overflowed. Not an inquiry: errors go to the error handler.
  Inquiry<EventIdentity> awaitEvent(double timeoutSeconds);
  /// GET ...: the current event report's measure; 259 if it is of another class (or none).
  InputResult<LocatorMeasure> getLocator3();
  InputResult<StrokeMeasure> getStroke3();
  InputResult<double> getValuator();
  InputResult<ChoiceMeasure> getChoice();
  InputResult<PickMeasure> getPick();
  InputResult<std::string> getString();
  /// FLUSH DEVICE EVENTS: removes the device's reports from the queue (not the current one).
  ErrorCode flushDeviceEvents(WorkstationId ws, InputClass c, int device);
  /// INQUIRE INPUT QUEUE OVERFLOW: the first report lost; 257 none since the last inquiry,
  /// 258 its workstation has been closed. Clears the record.
  Inquiry<EventIdentity> inquireInputQueueOverflow();
  /// INQUIRE LOCATOR / STROKE / ... DEVICE STATE.
  Inquiry<InputDeviceState> inquireInputDeviceState(WorkstationId ws, InputClass c, int device) const;
  /// SET VIEW TRANSFORMATION INPUT PRIORITY: `view` just above (HIGHER) or below (LOWER)
  /// `referenceView` in the order the locator and stroke choose views by; 114 if either index
  /// is < 0, 2202 for another relation; the same index twice changes nothing.
  ErrorCode setViewTransformationInputPriority(WorkstationId ws, int view, int referenceView,
                                               RelativePriority priority);
  /// The operator's action on `ws`, now (what a window does when the user clicks or types).
  ErrorCode performOperatorAction(WorkstationId ws, const OperatorAction& action);
  /// One action of the operator that several devices take (a click a pick and a locator see):
  /// the reports their triggers queue are simultaneous events (INQUIRE MORE SIMULTANEOUS EVENTS).
  ErrorCode performSimultaneousOperatorActions(WorkstationId ws, const std::vector<OperatorAction>& actions);
  /// INQUIRE MORE SIMULTANEOUS EVENTS: MORE while the queue's next report was queued by the same
  /// operator action as the current event report (3 if no workstation is open).
  Inquiry<SimultaneousEvents> inquireMoreSimultaneousEvents() const;
  /// Actions the operator performs, one by one, when a REQUEST or AWAIT EVENT next waits on `ws`
  /// (headless tests and scripted sessions).
  ErrorCode scheduleOperatorActions(WorkstationId ws, std::vector<OperatorAction> actions);
  /// How long a REQUEST waits for the operator before it breaks (nullopt: without limit, as
  /// ISO; tests set one so that a missed click cannot hang them).
  void setRequestTimeout(std::optional<double> seconds) { requestTimeout_ = seconds; }
  /// Alternatives of every choice device (keys 1 to 9 in the window).
  static constexpr int choiceAlternatives = 9;
  /// INQUIRE COLOUR REPRESENTATION: the entry's colour in the current colour model (as set when set
  /// in that model, up to rounding); undefined indices give index 1's entry.
  Inquiry<Colour> inquireColourRepresentation(WorkstationId ws, int index) const;
  /// INQUIRE PATTERN REPRESENTATION (REALIZED): undefined indices give pattern 1; 112 if < 1.
  Inquiry<PatternRepresentation> inquirePatternRepresentation(WorkstationId ws, int index) const;

  /// Read access to the central structure store (for traversal and archiving).
  const StructureStore& store() const noexcept { return store_; }

 private:
  /// RETRIEVE STRUCTURES under the name of the function that asked (for its errors).
  ErrorCode retrieve(const ArchivedStructures& archive, const std::vector<StructureId>& requested,
                     std::string_view function);
  ErrorCode setView(WorkstationId ws, int index, const ViewRepresentation3& view, std::string_view function);
  /// SET ... REPRESENTATION for every bundle type: `table` of the workstation's BundleTables.
  template <class Bundle>
  ErrorCode setBundle(WorkstationId ws, int index, const Bundle& bundle, std::map<int, Bundle> BundleTables::*table,
                      std::string_view function);
  template <class Bundle>
  Inquiry<Bundle> inquireBundle(WorkstationId ws, int index, ReturnedValues type,
                                std::map<int, Bundle> BundleTables::*table) const;
  ErrorCode setWindow(WorkstationId ws, const Limit3& window, std::string_view function);
  ErrorCode setViewport(WorkstationId ws, const Limit3& viewport, std::string_view function);
  /// The workstation window or viewport (`member`): `invalid` for min ≥ max, `outside` beyond [0, 1].
  ErrorCode setLimits(WorkstationId ws, const Limit3& limits, Limit3 Workstation::*member, ErrorCode invalid,
                      ErrorCode outside, std::string_view function);
  ErrorCode report(ErrorCode code, std::string_view function) const;
  int openSize() const;
  /// Position (1-based) of the first LABEL `label` after element `after`, or 0.
  int findLabel(int label, int after) const;
  void removeStructure(StructureId id);
  void unpostEverywhere(StructureId id);
  void movePostings(StructureId from, StructureId to);
  void changed(StructureId id);
  void postingsChanged(Workstation& ws);
  /// UPDATE and REDRAW: the requested HLHSR mode becomes current.
  static void makeRequestsCurrent(Workstation& ws);
  /// A table, the window, viewport or a filter of `ws` changed.
  void representationChanged(Workstation& ws);
  Workstation* openWorkstationOrNull(WorkstationId id) const;
  /// The open workstation `id` for a workstation function: error 3 when no workstation is open
  /// at all, 54 when this one is not.
  ErrorCode requireOpenWorkstation(WorkstationId id, Workstation*& ws) const;

  StructureStore store_;
  std::optional<StructureId> open_;
  int elementPointer_ = 0;
  EditMode editMode_ = EditMode::Insert;
  ErrorHandlingMode errorMode_ = ErrorHandlingMode::On;
  ConflictResolution archivalResolution_ = ConflictResolution::Update;
  ConflictResolution retrievalResolution_ = ConflictResolution::Abandon;
  std::ostream* errorFile_;
  ErrorHandler handler_;
  ErrorHandler silencedHandler_;
  struct WorkstationType {
    WorkstationFactory factory;
    std::shared_ptr<const WorkstationDescription> description;
  };
  std::map<std::string, WorkstationType> factories_;
  /// The description of a registered type (52) that has what an inquiry needs: `noOutput` (59,
  /// or 57 for MI alone) unless the category has output, 62 for MO when `needsDisplay`.
  Inquiry<const WorkstationDescription*> describedType(const std::string& type, ErrorCode noOutput,
                                                       bool needsDisplay) const;
  std::map<WorkstationId, std::unique_ptr<Workstation>> workstations_;
  // ---- Input (input.cpp)
  /// The checks every workstation-addressed input function makes; the device, or nullptr
  /// with `error` set.
  InputDevices* inputDevicesFor(WorkstationId ws, InputClass c, int device, ErrorCode& error) const;
  InputResult<Measure> request(WorkstationId ws, InputClass c, int device, std::string_view function);
  InputResult<Measure> sample(WorkstationId ws, InputClass c, int device, std::string_view function);
  InputResult<Measure> get(InputClass c, std::string_view function);
  ErrorCode initialize(WorkstationId ws, InputClass c, int device, Measure initial, int promptEchoType,
                       const Limit3& echoVolume, const InputDataRecord& data, std::string_view function);
  std::shared_ptr<InputQueue> inputQueue_ = std::make_shared<InputQueue>();
  std::optional<double> requestTimeout_;
};

}  // namespace phigs
