#include <phigs/bundles.hpp>

#include <algorithm>

namespace phigs {

namespace {

BundleTables makePredefined() {
  BundleTables t;
  for (int i = 1; i <= 4; ++i) t.polyline[i] = PolylineBundle{i, 1.0, i};
  t.polyline[5] = PolylineBundle{1, 3.0, 5};
  const int markers[] = {3, 2, 4, 5, 1};
  for (int i = 1; i <= 5; ++i) t.polymarker[i] = PolymarkerBundle{markers[i - 1], 1.0, i};
  for (int i = 1; i <= 3; ++i) t.text[i] = TextBundle{i, TextPrecision::String, 1.0, 0.0, i};
  t.interior[1] = InteriorBundle{InteriorStyle::Hollow, 1, 1};
  t.interior[2] = InteriorBundle{InteriorStyle::Solid, 1, 2};
  t.interior[3] = InteriorBundle{InteriorStyle::Solid, 1, 3};
  t.interior[4] = InteriorBundle{InteriorStyle::Hatch, 1, 4};
  t.interior[5] = InteriorBundle{InteriorStyle::Pattern, 1, 1};
  t.edge[1] = EdgeBundle{EdgeFlag::Off, 1, 1.0, 1};
  t.edge[2] = EdgeBundle{EdgeFlag::On, 1, 1.0, 1};
  t.edge[3] = EdgeBundle{EdgeFlag::On, 2, 2.0, 2};
  return t;
}

/// The bundle `index` selects: itself if defined, else bundle 1 (ISO), else none.
template <class Bundle>
const Bundle* selected(const std::map<int, Bundle>& table, int index) {
  auto it = table.find(index);
  if (it == table.end()) it = table.find(1);
  return it != table.end() ? &it->second : nullptr;
}

}  // namespace

const BundleTables& predefinedBundles() {
  static const BundleTables tables = makePredefined();
  return tables;
}

bool anyBundled(const TraversalAttributes& a) noexcept {
  return std::ranges::any_of(a.aspectSourceFlags, [](AspectSourceFlag f) { return f == AspectSourceFlag::Bundled; });
}

TraversalAttributes effectiveAttributes(const TraversalAttributes& a, const BundleTables& tables) {
  TraversalAttributes out = a;
  if (!anyBundled(a)) return out;
  const auto bundled = [&](Aspect aspect) { return a.flag(aspect) == AspectSourceFlag::Bundled; };
  if (const PolylineBundle* b = selected(tables.polyline, a.polylineIndex)) {
    if (bundled(Aspect::Linetype)) out.linetype = b->linetype;
    if (bundled(Aspect::LinewidthScaleFactor)) out.linewidthScaleFactor = b->linewidthScaleFactor;
    if (bundled(Aspect::PolylineColourIndex)) out.polylineColourIndex = b->colourIndex;
  }
  if (const PolymarkerBundle* b = selected(tables.polymarker, a.polymarkerIndex)) {
    if (bundled(Aspect::MarkerType)) out.markerType = b->markerType;
    if (bundled(Aspect::MarkerSizeScaleFactor)) out.markerSizeScaleFactor = b->markerSizeScaleFactor;
    if (bundled(Aspect::PolymarkerColourIndex)) out.polymarkerColourIndex = b->colourIndex;
  }
  if (const TextBundle* b = selected(tables.text, a.textIndex)) {
    if (bundled(Aspect::TextFont)) out.textFont = b->font;
    if (bundled(Aspect::TextPrecision)) out.textPrecision = b->precision;
    if (bundled(Aspect::CharacterExpansionFactor)) out.characterExpansionFactor = b->characterExpansionFactor;
    if (bundled(Aspect::CharacterSpacing)) out.characterSpacing = b->characterSpacing;
    if (bundled(Aspect::TextColourIndex)) out.textColourIndex = b->colourIndex;
  }
  if (const InteriorBundle* b = selected(tables.interior, a.interiorIndex)) {
    if (bundled(Aspect::InteriorStyle)) out.interiorStyle = b->style;
    if (bundled(Aspect::InteriorStyleIndex)) out.interiorStyleIndex = b->styleIndex;
    if (bundled(Aspect::InteriorColourIndex)) out.interiorColourIndex = b->colourIndex;
  }
  if (const EdgeBundle* b = selected(tables.edge, a.edgeIndex)) {
    if (bundled(Aspect::EdgeFlag)) out.edgeFlag = b->flag;
    if (bundled(Aspect::Edgetype)) out.edgetype = b->edgetype;
    if (bundled(Aspect::EdgewidthScaleFactor)) out.edgewidthScaleFactor = b->edgewidthScaleFactor;
    if (bundled(Aspect::EdgeColourIndex)) out.edgeColourIndex = b->colourIndex;
  }
  return out;
}

}  // namespace phigs
