#include <phigs/element.hpp>

#include <gtest/gtest.h>

#include <cmath>

using namespace phigs;

TEST(Element, TypeFollowsTheVariantOrder) {
  EXPECT_EQ(typeOf(Element{SetLocalTransformation3{}}), ElementType::SetLocalTransformation3);
  EXPECT_EQ(typeOf(Element{ExecuteStructure{StructureId{3}}}), ElementType::ExecuteStructure);
  EXPECT_EQ(typeOf(Element{SetViewIndex{}}), ElementType::SetViewIndex);
  EXPECT_EQ(std::variant_size_v<Element> + 2, static_cast<std::size_t>(elementTypeCount));
}

TEST(Element, FunctionNamesAreThePhigsNames) {
  EXPECT_EQ(functionName(ElementType::SetLocalTransformation3), "SET LOCAL TRANSFORMATION 3");
  EXPECT_EQ(functionName(ElementType::FillAreaSet3), "FILL AREA SET 3");
  EXPECT_EQ(functionName(ElementType::Nil), "NIL");
  for (int t = 0; t < elementTypeCount; ++t)
    EXPECT_NE(functionName(static_cast<ElementType>(t)), "UNKNOWN") << t;
}

TEST(Element, OnlyOutputPrimitivesArePrimitives) {
  EXPECT_TRUE(isOutputPrimitive(ElementType::Polyline3));
  EXPECT_TRUE(isOutputPrimitive(ElementType::Text));
  EXPECT_FALSE(isOutputPrimitive(ElementType::Label));
  EXPECT_FALSE(isOutputPrimitive(ElementType::SetPolylineColourIndex));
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
}

TEST(Element, ValidateRejectsNonFiniteNumbers) {
  Matrix4 bad(1.0);
  bad[0][0] = std::nan("");
  EXPECT_EQ(validate(SetGlobalTransformation3{bad, ""}), ErrorCode::ValueNotFinite);
  EXPECT_EQ(validate(Polyline3{{{0, 0, INFINITY}}}), ErrorCode::ValueNotFinite);
  EXPECT_EQ(validate(FillAreaSet{{{{0, 0}}, {{std::nan(""), 0}}}}), ErrorCode::ValueNotFinite);
  EXPECT_EQ(validate(SetCharacterHeight{INFINITY}), ErrorCode::ValueNotFinite);
  EXPECT_EQ(validate(Text3{{0, 0, 0}, {Vector3(1, 0, 0), Vector3(0, NAN, 0)}, "x"}), ErrorCode::ValueNotFinite);
  EXPECT_EQ(validate(Polyline3{{{0, 0, 0}, {1, 2, 3}}}), ErrorCode::None);
}

TEST(Element, ComposeTypeValuesAreTheIsoCBindingValues) {
  EXPECT_EQ(static_cast<int>(ComposeType::Preconcatenate), 0);
  EXPECT_EQ(static_cast<int>(ComposeType::Postconcatenate), 1);
  EXPECT_EQ(static_cast<int>(ComposeType::Replace), 2);
  EXPECT_EQ(toString(ComposeType::Postconcatenate), "POSTCONCATENATE");
}
