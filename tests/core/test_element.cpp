#include <phigs/element.hpp>

#include <gtest/gtest.h>

#include <cmath>

using namespace phigs;

TEST(Element, TypeFollowsTheVariantOrder) {
  EXPECT_EQ(typeOf(Element{SetLocalTransformation3{}}), elementType<SetLocalTransformation3>);
  EXPECT_EQ(typeOf(Element{ExecuteStructure{StructureId{3}}}), elementType<ExecuteStructure>);
  EXPECT_EQ(typeOf(Element{SetViewIndex{}}), elementType<SetViewIndex>);
  EXPECT_EQ(std::variant_size_v<Element> + 2, static_cast<std::size_t>(elementTypeCount));
}

TEST(Element, FunctionNamesAreThePhigsNames) {
  EXPECT_EQ(functionName(elementType<SetLocalTransformation3>), "SET LOCAL TRANSFORMATION 3");
  EXPECT_EQ(functionName(elementType<FillAreaSet3>), "FILL AREA SET 3");
  EXPECT_EQ(functionName(ElementType::Nil), "NIL");
  for (int t = 0; t < elementTypeCount; ++t) EXPECT_NE(functionName(static_cast<ElementType>(t)), "UNKNOWN") << t;
}

TEST(Element, OnlyOutputPrimitivesArePrimitives) {
  EXPECT_TRUE(isOutputPrimitive(elementType<Polyline3>));
  EXPECT_TRUE(isOutputPrimitive(elementType<Text>));
  EXPECT_FALSE(isOutputPrimitive(elementType<Label>));
  EXPECT_FALSE(isOutputPrimitive(elementType<SetPolylineColourIndex>));
}

TEST(Element, ElementsCompareByValue) {
  const Element a = Polyline3{{{0, 0, 0}, {1, 1, 1}}};
  Element b = a;
  EXPECT_EQ(a, b);
  std::get<Polyline3>(b).points[1].z = 2;
  EXPECT_NE(a, b);
  EXPECT_NE(Element{Label{1}}, Element{Label{2}});
  EXPECT_NE(Element(SetLocalTransformation3{Matrix4(1.0), ComposeType::Replace, "A"}),
            Element(SetLocalTransformation3{Matrix4(1.0), ComposeType::Replace, "B"}));
}

TEST(Element, ValidateRejectsNegativeColourAndViewIndices) {
  EXPECT_EQ(validate(SetPolylineColourIndex{-1}), ErrorCode::ColourIndexInvalid);
  EXPECT_EQ(validate(SetPolymarkerColourIndex{-1}), ErrorCode::ColourIndexInvalid);
  EXPECT_EQ(validate(SetInteriorColourIndex{-1}), ErrorCode::ColourIndexInvalid);
  EXPECT_EQ(validate(SetEdgeColourIndex{-1}), ErrorCode::ColourIndexInvalid);
  EXPECT_EQ(validate(SetTextColourIndex{-1}), ErrorCode::ColourIndexInvalid);
  EXPECT_EQ(validate(SetTextColourIndex{0}), ErrorCode::None);
  EXPECT_EQ(validate(SetViewIndex{-1}), ErrorCode::ViewIndexInvalid);
  EXPECT_EQ(validate(SetViewIndex{0}), ErrorCode::None);
}

TEST(Element, ValidateRejectsEnumerationsOutOfRange) {
  EXPECT_EQ(validate(SetLocalTransformation3{Matrix4(1.0), static_cast<ComposeType>(3), ""}),
            ErrorCode::EnumerationOutOfRange);
  EXPECT_EQ(validate(SetLocalTransformation{Matrix3(1.0), static_cast<ComposeType>(-1), ""}),
            ErrorCode::EnumerationOutOfRange);
  EXPECT_EQ(validate(SetInteriorStyle{static_cast<InteriorStyle>(5)}), ErrorCode::EnumerationOutOfRange);
  EXPECT_EQ(validate(SetEdgeFlag{static_cast<EdgeFlag>(2)}), ErrorCode::EnumerationOutOfRange);
  EXPECT_EQ(validate(SetTextPath{static_cast<TextPath>(4)}), ErrorCode::EnumerationOutOfRange);
  EXPECT_EQ(validate(SetTextPrecision{static_cast<TextPrecision>(3)}), ErrorCode::EnumerationOutOfRange);
  EXPECT_EQ(validate(SetTextPrecision{static_cast<TextPrecision>(-1)}), ErrorCode::EnumerationOutOfRange);
  EXPECT_EQ(validate(SetTextPrecision{TextPrecision::Stroke}), ErrorCode::None);
  EXPECT_EQ(validate(SetTextAlignment{{static_cast<HorizontalAlignment>(4), VerticalAlignment::Base}}),
            ErrorCode::EnumerationOutOfRange);
  EXPECT_EQ(validate(SetTextAlignment{{HorizontalAlignment::Left, static_cast<VerticalAlignment>(6)}}),
            ErrorCode::EnumerationOutOfRange);
  EXPECT_EQ(validate(SetTextAlignment{{static_cast<HorizontalAlignment>(-1), VerticalAlignment::Top}}),
            ErrorCode::EnumerationOutOfRange);
  EXPECT_EQ(validate(SetTextAlignment{{HorizontalAlignment::Right, VerticalAlignment::Bottom}}), ErrorCode::None);
}

TEST(Element, AnnotationTextIsAPrimitiveAndItsAttributesAreChecked) {
  EXPECT_TRUE(isOutputPrimitive(elementType<AnnotationText3>));
  EXPECT_TRUE(isOutputPrimitive(elementType<AnnotationText>));
  EXPECT_FALSE(isOutputPrimitive(elementType<SetAnnotationStyle>));
  EXPECT_FALSE(isOutputPrimitive(elementType<SetTextAlignment>));
  EXPECT_EQ(functionName(elementType<AnnotationText3>), "ANNOTATION TEXT RELATIVE 3");
  EXPECT_EQ(validate(AnnotationText3{{0, 0, 0}, {0, NAN, 0}, "a"}), ErrorCode::ValueNotFinite);
  EXPECT_EQ(validate(AnnotationText{{INFINITY, 0}, {0, 0}, "a"}), ErrorCode::ValueNotFinite);
  EXPECT_EQ(validate(AnnotationText{{0, 0}, {0.1, 0.1}, "a"}), ErrorCode::None);
  EXPECT_EQ(validate(SetAnnotationTextPath{static_cast<TextPath>(4)}), ErrorCode::EnumerationOutOfRange);
  EXPECT_EQ(validate(SetAnnotationTextAlignment{{HorizontalAlignment::Left, static_cast<VerticalAlignment>(6)}}),
            ErrorCode::EnumerationOutOfRange);
  EXPECT_EQ(validate(SetAnnotationTextCharacterHeight{NAN}), ErrorCode::ValueNotFinite);
  EXPECT_EQ(validate(SetAnnotationTextCharacterUpVector{{INFINITY, 1}}), ErrorCode::ValueNotFinite);
  EXPECT_EQ(validate(SetAnnotationStyle{7}), ErrorCode::None);  // unavailable styles draw style 1
}

TEST(Element, TextFontNumbersAreNotCheckedAtCreation) {
  // ISO: a font the workstation lacks is a workstation matter (it draws font 1), not an error.
  EXPECT_EQ(validate(SetTextFont{0}), ErrorCode::None);
  EXPECT_EQ(validate(SetTextFont{-7}), ErrorCode::None);
  EXPECT_EQ(validate(SetTextFont{99}), ErrorCode::None);
}

TEST(Element, TextAttributeEnumerationsAreTheIsoCBindingValues) {
  EXPECT_EQ(static_cast<int>(TextPrecision::String), 0);
  EXPECT_EQ(static_cast<int>(TextPrecision::Stroke), 2);
  EXPECT_EQ(static_cast<int>(HorizontalAlignment::Centre), 2);
  EXPECT_EQ(static_cast<int>(VerticalAlignment::Half), 3);
  EXPECT_EQ(static_cast<int>(VerticalAlignment::Bottom), 5);
  EXPECT_EQ(toString(TextPrecision::Char), "CHAR");
  EXPECT_EQ(toString(HorizontalAlignment::Centre), "CENTRE");
  EXPECT_EQ(toString(VerticalAlignment::Cap), "CAP");
  EXPECT_EQ(functionName(elementType<SetCharacterExpansionFactor>), "SET CHARACTER EXPANSION FACTOR");
  // Appended at the end: the types released before keep their numbers.
  EXPECT_EQ(static_cast<int>(elementType<SetViewIndex>), 38);
  EXPECT_EQ(static_cast<int>(elementType<SetTextFont>), 39);
  EXPECT_EQ(typeOf(Element{SetTextAlignment{}}), elementType<SetTextAlignment>);
}

TEST(Element, ValidateRejectsNonFiniteNumbers) {
  Matrix4 bad(1.0);
  bad[0][0] = std::nan("");
  EXPECT_EQ(validate(SetGlobalTransformation3{bad, ""}), ErrorCode::ValueNotFinite);
  EXPECT_EQ(validate(Polyline3{{{0, 0, INFINITY}}}), ErrorCode::ValueNotFinite);
  EXPECT_EQ(validate(FillAreaSet{{{{0, 0}}, {{std::nan(""), 0}}}}), ErrorCode::ValueNotFinite);
  EXPECT_EQ(validate(SetCharacterHeight{INFINITY}), ErrorCode::ValueNotFinite);
  EXPECT_EQ(validate(SetCharacterExpansionFactor{std::nan("")}), ErrorCode::ValueNotFinite);
  EXPECT_EQ(validate(SetCharacterSpacing{-INFINITY}), ErrorCode::ValueNotFinite);
  EXPECT_EQ(validate(SetCharacterSpacing{-0.5}), ErrorCode::None);  // negative spacing overlaps, legally
  EXPECT_EQ(validate(Text3{{0, 0, 0}, {Vector3(1, 0, 0), Vector3(0, NAN, 0)}, "x"}), ErrorCode::ValueNotFinite);
  EXPECT_EQ(validate(Polyline3{{{0, 0, 0}, {1, 2, 3}}}), ErrorCode::None);
}

TEST(Element, ComposeTypeValuesAreTheIsoCBindingValues) {
  EXPECT_EQ(static_cast<int>(ComposeType::Preconcatenate), 0);
  EXPECT_EQ(static_cast<int>(ComposeType::Postconcatenate), 1);
  EXPECT_EQ(static_cast<int>(ComposeType::Replace), 2);
  EXPECT_EQ(toString(ComposeType::Postconcatenate), "POSTCONCATENATE");
}

TEST(Element, InteriorStyleIndexAndPatternElementsAreAppendedAfterTheTextOnes) {
  EXPECT_EQ(static_cast<int>(elementType<SetAnnotationStyle>), 50);
  EXPECT_EQ(static_cast<int>(elementType<SetInteriorStyleIndex>), 51);
  EXPECT_EQ(static_cast<int>(elementType<SetPatternSize>), 52);
  EXPECT_EQ(static_cast<int>(elementType<SetPatternReferencePoint>), 53);
  EXPECT_EQ(static_cast<int>(elementType<SetPatternReferencePointAndVectors>), 54);
  EXPECT_GE(elementTypeCount, 55);  // later types are appended after these
  EXPECT_EQ(typeOf(Element{SetPatternReferencePointAndVectors{}}), elementType<SetPatternReferencePointAndVectors>);
  EXPECT_EQ(functionName(elementType<SetInteriorStyleIndex>), "SET INTERIOR STYLE INDEX");
  EXPECT_EQ(functionName(elementType<SetPatternReferencePointAndVectors>), "SET PATTERN REFERENCE POINT AND VECTORS");
  for (ElementType t : {elementType<SetInteriorStyleIndex>, elementType<SetPatternSize>,
                        elementType<SetPatternReferencePoint>, elementType<SetPatternReferencePointAndVectors>})
    EXPECT_FALSE(isOutputPrimitive(t));
  EXPECT_EQ(validate(SetInteriorStyleIndex{-7}), ErrorCode::None);  // hatch styles < 1: workstation-dependent
  EXPECT_EQ(validate(SetPatternSize{{INFINITY, 1}}), ErrorCode::ValueNotFinite);
}

TEST(Element, CellArraysAreAppendedPrimitivesNamedAfterTheirFunctions) {
  EXPECT_EQ(static_cast<int>(elementType<CellArray3>), 55);
  EXPECT_EQ(static_cast<int>(elementType<CellArray>), 56);
  EXPECT_EQ(functionName(elementType<CellArray3>), "CELL ARRAY 3");
  EXPECT_EQ(traceName(elementType<CellArray3>), "cell_array3");
  EXPECT_EQ(traceName(elementType<CellArray>), "cell_array");
  EXPECT_TRUE(isOutputPrimitive(elementType<CellArray3>));
  EXPECT_TRUE(isOutputPrimitive(elementType<CellArray>));
}

TEST(Element, GdpsAndTheGseAreAppendedElementsNamedAfterTheirFunctions) {
  EXPECT_EQ(static_cast<int>(elementType<GeneralizedDrawingPrimitive3>), 67);
  EXPECT_EQ(static_cast<int>(elementType<GeneralizedDrawingPrimitive>), 68);
  EXPECT_EQ(static_cast<int>(elementType<GeneralizedStructureElement>), 69);
  EXPECT_EQ(functionName(elementType<GeneralizedDrawingPrimitive3>), "GENERALIZED DRAWING PRIMITIVE 3");
  EXPECT_EQ(traceName(elementType<GeneralizedDrawingPrimitive3>), "generalized_drawing_primitive3");
  EXPECT_EQ(traceName(elementType<GeneralizedStructureElement>), "generalized_structure_element");
  EXPECT_TRUE(isOutputPrimitive(elementType<GeneralizedDrawingPrimitive3>));
  EXPECT_TRUE(isOutputPrimitive(elementType<GeneralizedDrawingPrimitive>));
  EXPECT_EQ(kindOf(elementType<GeneralizedStructureElement>), ElementKind::Passive);  // traversal passes over it
  // Any identifier, any points and data are valid (stored; drawing ignores what it cannot
  // interpret), except values that are not finite.
  EXPECT_EQ(validate(GeneralizedDrawingPrimitive3{77, {1, 2, 3}, {}}), ErrorCode::None);
  EXPECT_EQ(validate(GeneralizedDrawingPrimitive3{-2, {NAN}, {{0, 0, 0}}}), ErrorCode::ValueNotFinite);
  EXPECT_EQ(validate(GeneralizedDrawingPrimitive{-2, {1}, {{INFINITY, 0}}}), ErrorCode::ValueNotFinite);
  EXPECT_EQ(validate(GeneralizedStructureElement{-5, "any bytes"}), ErrorCode::None);
}

TEST(Element, CellArrayValidationIs117ForDimensionsAnd113ForIndices) {
  const Point3 p(0, 0, 0), q(1, 0, 0), r(0, 1, 0);
  EXPECT_EQ(validate(CellArray3{p, q, r, {2, 1, {1, 2}}}), ErrorCode::None);
  EXPECT_EQ(validate(CellArray3{p, q, r, {0, 3, {}}}), ErrorCode::None);  // empty: stored, draws nothing
  EXPECT_EQ(validate(CellArray3{p, q, r, {-1, 1, {}}}), ErrorCode::ColourArrayDimensionsInvalid);
  EXPECT_EQ(validate(CellArray{{0, 0}, {1, 1}, {1, -2, {}}}), ErrorCode::ColourArrayDimensionsInvalid);
  EXPECT_EQ(validate(CellArray{{0, 0}, {1, 1}, {2, 2, {1, 2, 3}}}), ErrorCode::ColourArrayDimensionsInvalid);
  EXPECT_EQ(validate(CellArray{{0, 0}, {1, 1}, {2, 1, {1, -1}}}), ErrorCode::ColourIndexInvalid);
  EXPECT_EQ(validate(CellArray3{p, q, Point3(0, NAN, 0), {1, 1, {1}}}), ErrorCode::ValueNotFinite);
  EXPECT_EQ(static_cast<int>(ErrorCode::ColourArrayDimensionsInvalid), 117);
}

TEST(Element, ACellArraysParallelogramGivesItsCellCorners) {
  // 2D: P and Q are diagonal corners; columns along x, rows along y from P.
  const CellParallelogram r = cellParallelogram(CellArray{{1, 2}, {5, 4}, {2, 2, {1, 2, 3, 4}}});
  EXPECT_EQ(r.p, Point3(1, 2, 0));
  EXPECT_EQ(r.q, Point3(5, 2, 0));
  EXPECT_EQ(r.r, Point3(1, 4, 0));
  const ColourIndexArray a{2, 2, {1, 2, 3, 4}};
  EXPECT_EQ(r.corner(a, 1, 0), Point3(3, 2, 0));
  EXPECT_EQ(r.corner(a, 2, 2), Point3(5, 4, 0));
  EXPECT_EQ(a.at(1, 0), 2);  // row by row from P
  EXPECT_EQ(a.at(0, 1), 3);
  // 3D: the fourth corner is Q + R − P.
  const CellParallelogram t = cellParallelogram(CellArray3{{0, 0, 1}, {2, 0, 1}, {0, 0, 3}, a});
  EXPECT_EQ(t.corner(a, 2, 2), Point3(2, 0, 3));
}

TEST(Element, ModellingClippingElementsAreAppendedAfterTheCellArrays) {
  EXPECT_EQ(static_cast<int>(elementType<SetModellingClippingVolume3>), 57);
  EXPECT_EQ(static_cast<int>(elementType<SetModellingClippingVolume>), 58);
  EXPECT_EQ(static_cast<int>(elementType<SetModellingClippingIndicator>), 59);
  EXPECT_EQ(static_cast<int>(elementType<RestoreModellingClippingVolume>), 60);
  EXPECT_EQ(functionName(elementType<SetModellingClippingVolume3>), "SET MODELLING CLIPPING VOLUME 3");
  EXPECT_EQ(traceName(elementType<SetModellingClippingVolume3>), "modelling_clipping_volume3");
  EXPECT_EQ(traceName(elementType<RestoreModellingClippingVolume>), "restore_modelling_clipping_volume");
  EXPECT_EQ(kindOf(elementType<SetModellingClippingVolume3>), ElementKind::ModellingClipping);
  EXPECT_EQ(kindOf(elementType<SetModellingClippingVolume>), ElementKind::ModellingClipping);
  EXPECT_EQ(kindOf(elementType<RestoreModellingClippingVolume>), ElementKind::ModellingClipping);
  EXPECT_EQ(kindOf(elementType<SetModellingClippingIndicator>), ElementKind::Attribute);
}

TEST(Element, ModellingClippingOperatorAndIndicatorHaveTheIsoCBindingValuesAndAreValidated) {
  EXPECT_EQ(static_cast<int>(ModellingClippingOperator::Replace), 1);    // PMC_REPLACE
  EXPECT_EQ(static_cast<int>(ModellingClippingOperator::Intersect), 2);  // PMC_INTERSECT
  EXPECT_EQ(static_cast<int>(ClippingIndicator::NoClip), 0);             // PIND_NO_CLIP
  EXPECT_EQ(static_cast<int>(ClippingIndicator::Clip), 1);               // PIND_CLIP
  for (int op : {0, 3, -1})
    EXPECT_EQ(validate(SetModellingClippingVolume3{static_cast<ModellingClippingOperator>(op), {}}),
              ErrorCode::EnumerationOutOfRange)
        << op;
  EXPECT_EQ(validate(SetModellingClippingVolume{static_cast<ModellingClippingOperator>(0), {}}),
            ErrorCode::EnumerationOutOfRange);
  EXPECT_EQ(validate(SetModellingClippingIndicator{static_cast<ClippingIndicator>(2)}),
            ErrorCode::EnumerationOutOfRange);
  EXPECT_EQ(validate(SetModellingClippingVolume3{ModellingClippingOperator::Intersect, {{{0, 0, NAN}, {1, 0, 0}}}}),
            ErrorCode::ValueNotFinite);
  EXPECT_EQ(validate(SetModellingClippingVolume{ModellingClippingOperator::Replace, {{{0, 0}, {INFINITY, 0}}}}),
            ErrorCode::ValueNotFinite);
  EXPECT_EQ(validate(SetModellingClippingVolume3{ModellingClippingOperator::Replace, {}}), ErrorCode::None);
  EXPECT_EQ(validate(RestoreModellingClippingVolume{}), ErrorCode::None);
}

TEST(Element, SetHlhsrIdentifierIsAppendedAndTakesAnyInteger) {
  EXPECT_EQ(static_cast<int>(elementType<SetHlhsrIdentifier>), 70);
  EXPECT_EQ(functionName(elementType<SetHlhsrIdentifier>), "SET HLHSR IDENTIFIER");
  EXPECT_EQ(traceName(elementType<SetHlhsrIdentifier>), "hlhsr_identifier");
  EXPECT_EQ(validate(SetHlhsrIdentifier{-5}), ErrorCode::None);  // ISO leaves the values to the workstation
}

TEST(Element, BundleElementsAreAppendedAndRejectBundleIndicesBelowOne) {
  EXPECT_EQ(static_cast<int>(elementType<SetPolylineIndex>), 61);
  EXPECT_EQ(static_cast<int>(elementType<SetIndividualAsf>), 66);
  EXPECT_EQ(functionName(elementType<SetIndividualAsf>), "SET INDIVIDUAL ASF");
  EXPECT_EQ(traceName(elementType<SetPolymarkerIndex>), "polymarker_index");
  EXPECT_EQ(validate(SetPolylineIndex{0}), ErrorCode::BundleIndexInvalid);
  EXPECT_EQ(validate(SetPolymarkerIndex{-1}), ErrorCode::BundleIndexInvalid);
  EXPECT_EQ(validate(SetTextIndex{0}), ErrorCode::BundleIndexInvalid);
  EXPECT_EQ(validate(SetInteriorIndex{0}), ErrorCode::BundleIndexInvalid);
  EXPECT_EQ(validate(SetEdgeIndex{0}), ErrorCode::BundleIndexInvalid);
  EXPECT_EQ(validate(SetEdgeIndex{1}), ErrorCode::None);
  EXPECT_EQ(validate(SetIndividualAsf{static_cast<Aspect>(18), AspectSourceFlag::Bundled}),
            ErrorCode::EnumerationOutOfRange);
  EXPECT_EQ(validate(SetIndividualAsf{Aspect::EdgeColourIndex, static_cast<AspectSourceFlag>(2)}),
            ErrorCode::EnumerationOutOfRange);
  // The ISO C binding's values: PASPECT_LINETYPE 0 ... PASPECT_EDGE_COLR_IND 17, PASF_BUNDLED 0, PASF_INDIV 1.
  EXPECT_EQ(static_cast<int>(Aspect::TextPrecision), 7);
  EXPECT_EQ(static_cast<int>(Aspect::EdgeColourIndex), 17);
  EXPECT_EQ(static_cast<int>(AspectSourceFlag::Individual), 1);
  for (ElementType t : {elementType<SetPolylineIndex>, elementType<SetIndividualAsf>})
    EXPECT_FALSE(isOutputPrimitive(t));
}
