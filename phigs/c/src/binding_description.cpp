// The ISO C binding's workstation description table inquiries over Phigs's (<phigs/workstation_description.hpp>):
// a PHIGS_WS_TYPE_* value names the C++ workstation type; the C++ inquiry makes the checks.
#include <phigs/phigs.h>

#include "session.hpp"

#include <phigs/phigs.hpp>

#include <algorithm>
#include <span>
#include <vector>

using namespace phigs;
using namespace phigs::c;

namespace {

Pfloat f(double v) { return static_cast<Pfloat>(v); }

/// Runs a type inquiry: `ask(ph, name)` returns the C++ inquiry, `put` writes its value to the
/// outputs that are not NULL.
template <class Ask, class Put>
void inquireType(Pint wsType, Pint* errorInd, Ask ask, Put put) {
  runInquiry(errorInd, [&](Phigs& ph) {
    const auto r = ask(ph, std::string(workstationTypeName(wsType)));
    if (r) put(r.value);
    return r.error;
  });
}

template <class T, class V>
void set(T* out, const V& value) {
  if (out) *out = value;
}

/// A facilities inquiry whose list (`listOf` the answer) follows the list convention; `put`
/// writes the rest of the answer after the list was copied.
template <class Answer, class Ask, class ListOf, class Put>
void inquireFacilities(Pint wsType, Pint n, Pint start, Pint* errorInd, Pint_list* list, Pint* total, Ask ask,
                       ListOf listOf, Put put) {
  runInquiry(errorInd, [&](Phigs& ph) {
    const Inquiry<Answer> r = ask(ph, std::string(workstationTypeName(wsType)));
    if (!r) return r.error;
    const ErrorCode e = copyIntegerList(listOf(r.value), n, start, list, total);
    if (e == ErrorCode::None) put(r.value);
    return e;
  });
}

/// INQUIRE POLYLINE FACILITIES and INQUIRE EDGE FACILITIES (Pedge_facs is Pline_facs).
void inquireLineFacilities(Pint wsType, Pint n, Pint start, Pint* errorInd, Pline_facs* facs, Pint* total,
                           Inquiry<LineFacilities> (Phigs::*inquiry)(const std::string&) const) {
  inquireFacilities<LineFacilities>(
      wsType, n, start, errorInd, facs ? &facs->types : nullptr, total,
      [inquiry](Phigs& ph, const std::string& t) { return (ph.*inquiry)(t); },
      [](const LineFacilities& l) { return l.types; },
      [&](const LineFacilities& l) {
        if (!facs) return;
        facs->num_widths = l.widths;
        facs->nom_width = f(l.nominalWidth);
        facs->min_width = f(l.minWidth);
        facs->max_width = f(l.maxWidth);
        facs->num_pred_inds = l.predefinedIndices;
      });
}

template <class Bundle, class CBundle>
void inquirePredefined(Pint wsType, Pint index, Pint* errorInd, CBundle* rep,
                       Inquiry<Bundle> (Phigs::*inquiry)(const std::string&, int) const) {
  runInquiry(errorInd, [&](Phigs& ph) {
    const Inquiry<Bundle> r = (ph.*inquiry)(workstationTypeName(wsType), index);
    if (r) set(rep, toCBundle(r.value));
    return r.error;
  });
}

}  // namespace

extern "C" {

void pinq_list_avail_ws_types(Pint n, Pint start, Pint* error_ind, Pint_list* ws_types, Pint* total) {
  runInquiry(error_ind, [&](Phigs& ph) {
    const std::vector<std::string> registered = ph.workstationTypes();
    std::vector<int> types;
    for (Pint t : workstationTypeValues())
      if (std::find(registered.begin(), registered.end(), workstationTypeName(t)) != registered.end())
        types.push_back(t);
    return copyIntegerList(types, n, start, ws_types, total);
  });
}

void pinq_phigs_facs(Pint n, Pint start, Pint* error_ind, Pint* max_open_ws, Pint* max_open_ar, Pint* num_avail_names,
                     Pint_list* char_sets, Pint* total, Pint* max_norm_filt, Pint* max_inv_filt) {
  runInquiry(error_ind, [&](Phigs& ph) {
    const PhigsFacilities facilities = ph.inquirePhigsFacilities();
    const ErrorCode e = copyIntegerList(facilities.characterSets, n, start, char_sets, total);
    if (e != ErrorCode::None) return e;
    set(max_open_ws, facilities.maxOpenWorkstations);
    set(max_open_ar, facilities.maxOpenArchiveFiles);
    set(num_avail_names, facilities.availableNames);
    set(max_norm_filt, facilities.maxNormalFilterListLength);
    set(max_inv_filt, facilities.maxInvertedFilterListLength);
    return ErrorCode::None;
  });
}

void pinq_ws_cat(Pint ws_type, Pint* error_ind, Pws_cat* ws_cat) {
  inquireType(
      ws_type, error_ind, [](Phigs& ph, const std::string& t) { return ph.inquireWorkstationCategory(t); },
      [&](WorkstationCategory c) { set(ws_cat, static_cast<Pws_cat>(c)); });
}

void pinq_ws_class(Pint ws_type, Pint* error_ind, Pws_class* ws_class) {
  inquireType(
      ws_type, error_ind, [](Phigs& ph, const std::string& t) { return ph.inquireWorkstationClassification(t); },
      [&](WorkstationClassification c) { set(ws_class, static_cast<Pws_class>(c)); });
}

void pinq_disp_space_size3(Pint ws_type, Pint* error_ind, Pdisp_space_size3* size) {
  inquireType(
      ws_type, error_ind, [](Phigs& ph, const std::string& t) { return ph.inquireDisplaySpaceSize3(t); },
      [&](const DisplaySpaceSize& d) {
        const auto& dc = d.deviceCoordinates;
        const auto& raster = d.rasterUnits;
        set(size,
            Pdisp_space_size3{
                static_cast<Pdc_units>(d.units), {f(dc[0]), f(dc[1]), f(dc[2])}, {raster[0], raster[1], raster[2]}});
      });
}

void pinq_disp_space_size(Pint ws_type, Pint* error_ind, Pdisp_space_size* size) {
  inquireType(
      ws_type, error_ind, [](Phigs& ph, const std::string& t) { return ph.inquireDisplaySpaceSize3(t); },
      [&](const DisplaySpaceSize& d) {
        const auto& dc = d.deviceCoordinates;
        set(size, Pdisp_space_size{
                      static_cast<Pdc_units>(d.units), {f(dc[0]), f(dc[1])}, {d.rasterUnits[0], d.rasterUnits[1]}});
      });
}

void pinq_num_disp_pris(Pint ws_type, Pint* error_ind, Pint* num_pris) {
  inquireType(
      ws_type, error_ind,
      [](Phigs& ph, const std::string& t) { return ph.inquireNumberOfDisplayPrioritiesSupported(t); },
      [&](int n) { set(num_pris, n); });
}

void pinq_ws_st_table(Pint ws_type, Pint* error_ind, Pws_st_tables* lengths) {
  inquireType(
      ws_type, error_ind, [](Phigs& ph, const std::string& t) { return ph.inquireWorkstationStateTableLengths(t); },
      [&](const StateTableLengths& l) {
        set(lengths, Pws_st_tables{l.polylineBundles, l.polymarkerBundles, l.textBundles, l.interiorBundles,
                                   l.edgeBundles, l.patterns, l.colours, l.views});
      });
}

void pinq_dyns_ws_attrs(Pint ws_type, Pint* error_ind, Pdyns_ws_attrs* dyns) {
  inquireType(
      ws_type, error_ind, [](Phigs& ph, const std::string& t) { return ph.inquireDynamicsOfWorkstationAttributes(t); },
      [&](const WorkstationAttributeDynamics& d) {
        auto m = [](Dynamics x) { return static_cast<Pdyn_mod>(x); };
        set(dyns, Pdyns_ws_attrs{m(d.polylineBundle), m(d.polymarkerBundle), m(d.textBundle), m(d.interiorBundle),
                                 m(d.edgeBundle), m(d.pattern), m(d.colour), m(d.view), m(d.workstationTransformation),
                                 m(d.highlightingFilter), m(d.invisibilityFilter), m(d.hlhsrMode)});
      });
}

void pinq_dyns_structs(Pint ws_type, Pint* error_ind, Pdyns_structs* dyns) {
  inquireType(
      ws_type, error_ind, [](Phigs& ph, const std::string& t) { return ph.inquireDynamicsOfStructures(t); },
      [&](const StructureDynamics& d) {
        auto m = [](Dynamics x) { return static_cast<Pdyn_mod>(x); };
        set(dyns, Pdyns_structs{m(d.content), m(d.post), m(d.unpost), m(d.deletion), m(d.reference)});
      });
}

void pinq_def_disp_upd_st(Pint ws_type, Pint* error_ind, Pdefer_mode* def_mode, Pmod_mode* mod_mode) {
  inquireType(
      ws_type, error_ind, [](Phigs& ph, const std::string& t) { return ph.inquireDefaultDisplayUpdateState(t); },
      [&](const std::pair<DeferralMode, ModificationMode>& s) {
        set(def_mode, static_cast<Pdefer_mode>(s.first));
        set(mod_mode, static_cast<Pmod_mode>(s.second));
      });
}

void pinq_view_facs(Pint ws_type, Pint* error_ind, Pint* num_pred_views) {
  inquireType(
      ws_type, error_ind, [](Phigs& ph, const std::string& t) { return ph.inquireViewFacilities(t); },
      [&](int n) { set(num_pred_views, n); });
}

void pinq_pred_view_rep(Pint ws_type, Pint view_ind, Pint* error_ind, Pview_rep3* view_rep) {
  inquireType(
      ws_type, error_ind,
      [view_ind](Phigs& ph, const std::string& t) { return ph.inquirePredefinedViewRepresentation(t, view_ind); },
      [&](const ViewRepresentation3& v) { set(view_rep, toCView(v)); });
}

void pinq_colr_facs(Pint ws_type, Pint* error_ind, Pcolr_facs* colr_facs) {
  inquireType(
      ws_type, error_ind, [](Phigs& ph, const std::string& t) { return ph.inquireColourFacilities(t); },
      [&](const ColourFacilities& c) {
        if (!colr_facs) return;
        colr_facs->num_colrs = c.colours;
        colr_facs->colr_avail = static_cast<Pcolr_avail>(c.availability);
        colr_facs->num_pred_inds = c.predefinedIndices;
        for (std::size_t i = 0; i < 3; ++i)
          colr_facs->prim_colrs[i] = {f(c.primaries[i][0]), f(c.primaries[i][1]), f(c.primaries[i][2])};
      });
}

void pinq_pred_colr_rep(Pint ws_type, Pint colr_ind, Pint* error_ind, Pcolr_rep* colr_rep) {
  inquireType(
      ws_type, error_ind,
      [colr_ind](Phigs& ph, const std::string& t) { return ph.inquirePredefinedColourRepresentation(t, colr_ind); },
      [&](const Colour& c) {
        if (colr_rep) colr_rep->rgb = {f(c.red), f(c.green), f(c.blue)};
      });
}

void pinq_pat_facs(Pint ws_type, Pint* error_ind, Pint* num_pred_inds) {
  inquireType(
      ws_type, error_ind, [](Phigs& ph, const std::string& t) { return ph.inquirePatternFacilities(t); },
      [&](int n) { set(num_pred_inds, n); });
}

void pinq_pred_pat_rep(Pint ws_type, Pint pat_ind, Pstore store, Pint* error_ind, Ppat_rep** pat_rep) {
  runInquiry(error_ind, [&](Phigs& ph) {
    Store* s = liveStore(store);
    if (!s) return static_cast<ErrorCode>(2203);
    const Inquiry<PatternRepresentation> r =
        ph.inquirePredefinedPatternRepresentation(workstationTypeName(ws_type), pat_ind);
    if (!r) return r.error;
    set(pat_rep, copyPattern(*s, r.value));
    return ErrorCode::None;
  });
}

void pinq_anno_facs(Pint ws_type, Pint n, Pint start, Pint* error_ind, Pint_list* styles, Pint* total,
                    Pint* num_char_hts, Pfloat* min_char_ht, Pfloat* max_char_ht) {
  runInquiry(error_ind, [&](Phigs& ph) {
    const Inquiry<AnnotationFacilities> r = ph.inquireAnnotationFacilities(workstationTypeName(ws_type));
    if (!r) return r.error;
    const ErrorCode e = copyIntegerList(r.value.styles, n, start, styles, total);
    if (e != ErrorCode::None) return e;
    set(num_char_hts, r.value.characterHeights);
    set(min_char_ht, f(r.value.minCharacterHeight));
    set(max_char_ht, f(r.value.maxCharacterHeight));
    return ErrorCode::None;
  });
}

void pinq_colr_model_facs(Pint ws_type, Pint n, Pint start, Pint* error_ind, Pint_list* models, Pint* total,
                          Pint* def_model) {
  runInquiry(error_ind, [&](Phigs& ph) {
    const Inquiry<ColourModelFacilities> r = ph.inquireColourModelFacilities(workstationTypeName(ws_type));
    if (!r) return r.error;
    std::vector<int> numbers;
    for (const ColourModel m : r.value.models) numbers.push_back(static_cast<int>(m));
    if (const ErrorCode e = copyIntegerList(numbers, n, start, models, total); e != ErrorCode::None) return e;
    set(def_model, static_cast<Pint>(r.value.defaultModel));
    return ErrorCode::None;
  });
}

void pinq_hlhsr_facs(Pint ws_type, Pint n, Pint start, Pint* error_ind, Pint_list* hlhsr_ids, Pint* total_ids,
                     Pint_list* hlhsr_modes, Pint* total_modes) {
  runInquiry(error_ind, [&](Phigs& ph) {
    const Inquiry<HlhsrFacilities> r = ph.inquireHlhsrFacilities(workstationTypeName(ws_type));
    if (!r) return r.error;
    if (const ErrorCode e = copyIntegerList(r.value.identifiers, n, start, hlhsr_ids, total_ids); e != ErrorCode::None)
      return e;
    return copyIntegerList(r.value.modes, n, start, hlhsr_modes, total_modes);
  });
}

void pinq_num_avail_in(Pint ws_type, Pint* error_ind, Pnum_in* num_in) {
  inquireType(
      ws_type, error_ind,
      [](Phigs& ph, const std::string& t) { return ph.inquireNumberOfAvailableLogicalInputDevices(t); },
      [&](const std::array<int, 6>& n) {
        set(num_in, Pnum_in{n[0], n[1], n[2], n[3], n[4], n[5]});
      });
}

void pinq_list_avail_gdp3(Pint ws_type, Pint n, Pint start, Pint* error_ind, Pint_list* gdps, Pint* total) {
  runInquiry(error_ind, [&](Phigs& ph) {
    const Inquiry<std::vector<int>> r =
        ph.inquireListOfAvailableGeneralizedDrawingPrimitives3(workstationTypeName(ws_type));
    if (!r) return r.error;
    return copyIntegerList(r.value, n, start, gdps, total);
  });
}
void pinq_list_avail_gdp(Pint ws_type, Pint n, Pint start, Pint* error_ind, Pint_list* gdps, Pint* total) {
  pinq_list_avail_gdp3(ws_type, n, start, error_ind, gdps, total);
}

void pinq_gdp3(Pint ws_type, Pint gdp, Pint* error_ind, Pint* num_attrs, Pattrs attrs[5]) {
  runInquiry(error_ind, [&](Phigs& ph) {
    const Inquiry<std::vector<GdpAttributeSet>> r =
        ph.inquireGeneralizedDrawingPrimitive3(workstationTypeName(ws_type), gdp);
    if (!r) return r.error;
    set(num_attrs, static_cast<Pint>(r.value.size()));
    if (attrs)
      for (std::size_t i = 0; i < r.value.size() && i < 5; ++i) attrs[i] = static_cast<Pattrs>(r.value[i]);
    return ErrorCode::None;
  });
}
void pinq_gdp(Pint ws_type, Pint gdp, Pint* error_ind, Pint* num_attrs, Pattrs attrs[5]) {
  pinq_gdp3(ws_type, gdp, error_ind, num_attrs, attrs);
}

void pinq_list_avail_gse(Pint ws_type, Pint n, Pint start, Pint* error_ind, Pint_list* gses, Pint* total) {
  runInquiry(error_ind, [&](Phigs& ph) {
    const Inquiry<std::vector<int>> r =
        ph.inquireListOfAvailableGeneralizedStructureElements(workstationTypeName(ws_type));
    if (!r) return r.error;
    return copyIntegerList(r.value, n, start, gses, total);
  });
}

void pinq_gse_facs(Pint n, Pint start, Pint* error_ind, Pgse_id_dep_list* gses, Pint* total) {
  runInquiry(error_ind, [&](Phigs&) {
    const std::span<const RegisteredGse> all = registeredGses();
    std::vector<int> ids;
    for (const RegisteredGse& g : all) ids.push_back(g.identifier);
    Pint_list chosen{0, nullptr};
    std::vector<Pint> buffer(static_cast<std::size_t>(std::max<Pint>(n, 0)));
    chosen.ints = buffer.data();
    // The list convention of copyIntegerList (start index checks, the total), on the identifiers.
    const ErrorCode e = copyIntegerList(ids, n, start, gses ? &chosen : nullptr, total);
    if (e != ErrorCode::None) return e;
    if (gses) {
      gses->num_id_facs = chosen.num_ints;
      for (Pint i = 0; i < chosen.num_ints && gses->id_facs; ++i) {
        const RegisteredGse& g = all[static_cast<std::size_t>(start + i)];
        gses->id_facs[i] = {g.identifier, g.workstationDependent ? PWS_DEP : PWS_INDEP};
      }
    }
    return ErrorCode::None;
  });
}

void pinq_line_facs(Pint ws_type, Pint n, Pint start, Pint* error_ind, Pline_facs* facs, Pint* total) {
  inquireLineFacilities(ws_type, n, start, error_ind, facs, total, &Phigs::inquirePolylineFacilities);
}

void pinq_edge_facs(Pint ws_type, Pint n, Pint start, Pint* error_ind, Pedge_facs* facs, Pint* total) {
  inquireLineFacilities(ws_type, n, start, error_ind, facs, total, &Phigs::inquireEdgeFacilities);
}

void pinq_marker_facs(Pint ws_type, Pint n, Pint start, Pint* error_ind, Pmarker_facs* facs, Pint* total) {
  inquireFacilities<PolymarkerFacilities>(
      ws_type, n, start, error_ind, facs ? &facs->types : nullptr, total,
      [](Phigs& ph, const std::string& t) { return ph.inquirePolymarkerFacilities(t); },
      [](const PolymarkerFacilities& m) { return m.types; },
      [&](const PolymarkerFacilities& m) {
        if (!facs) return;
        facs->num_sizes = m.sizes;
        facs->nom_size = f(m.nominalSize);
        facs->min_size = f(m.minSize);
        facs->max_size = f(m.maxSize);
        facs->num_pred_inds = m.predefinedIndices;
      });
}

void pinq_int_facs(Pint ws_type, Pint n, Pint start, Pint* error_ind, Pint_facs* facs, Pint* total) {
  inquireFacilities<InteriorFacilities>(
      ws_type, n, start, error_ind, facs ? &facs->hatch_styles : nullptr, total,
      [](Phigs& ph, const std::string& t) { return ph.inquireInteriorFacilities(t); },
      [](const InteriorFacilities& i) { return i.hatchStyles; },
      [&](const InteriorFacilities& i) {
        if (!facs) return;
        const std::size_t styles = std::min<std::size_t>(i.styles.size(), 5);
        facs->num_int_styles = static_cast<Pint>(styles);
        for (std::size_t k = 0; k < styles; ++k) facs->int_styles[k] = static_cast<Pint_style>(i.styles[k]);
        facs->num_pred_inds = i.predefinedIndices;
      });
}

void pinq_text_facs(Pint ws_type, Pint n, Pint start, Pint* error_ind, Ptext_facs* facs, Pint* total) {
  runInquiry(error_ind, [&](Phigs& ph) {
    const Inquiry<TextFacilities> r = ph.inquireTextFacilities(workstationTypeName(ws_type));
    if (!r) return r.error;
    const TextFacilities& t = r.value;
    Ptext_font_prec* out = facs ? facs->font_precs : nullptr;
    const ErrorCode e = copyRange(t.fontPrecisions, n, start, out, total, [](const TextFontPrecision& p) {
      return Ptext_font_prec{p.font, static_cast<Ptext_prec>(p.precision)};
    });
    if (e != ErrorCode::None || !facs) return e;
    const long long left = static_cast<long long>(t.fontPrecisions.size()) - start;
    facs->num_font_precs = out && n > 0 && left > 0 ? static_cast<Pint>(std::min<long long>(n, left)) : 0;
    facs->num_char_hts = t.characterHeights;
    facs->min_char_ht = f(t.minCharacterHeight);
    facs->max_char_ht = f(t.maxCharacterHeight);
    facs->num_char_expans = t.expansionFactors;
    facs->min_char_expan = f(t.minExpansionFactor);
    facs->max_char_expan = f(t.maxExpansionFactor);
    facs->num_pred_inds = t.predefinedIndices;
    return ErrorCode::None;
  });
}

void pinq_text_extent(Pint ws_type, Pint font, Pfloat char_expan, Pfloat char_space, Pfloat char_ht,
                      Ptext_path text_path, Phor_text_align hor, Pvert_text_align vert, const char* str,
                      Pint* error_ind, Prect* rect, Ppoint* offset) {
  runInquiry(error_ind, [&](Phigs& ph) {
    TextExtentRequest request;
    request.font = font;
    request.expansionFactor = char_expan;
    request.spacing = char_space;
    request.height = char_ht;
    request.path = static_cast<TextPath>(text_path);
    request.alignment = {static_cast<HorizontalAlignment>(hor), static_cast<VerticalAlignment>(vert)};
    if (!isValid(request.path) || !isValid(request.alignment.horizontal) || !isValid(request.alignment.vertical))
      return ErrorCode::EnumerationOutOfRange;
    request.text = str ? str : "";
    const Inquiry<TextExtent> r = ph.inquireTextExtent(workstationTypeName(ws_type), request);
    if (!r) return r.error;
    set(rect, Prect{{f(r.value.lower.x), f(r.value.lower.y)}, {f(r.value.upper.x), f(r.value.upper.y)}});
    set(offset, Ppoint{f(r.value.concatenationOffset.x), f(r.value.concatenationOffset.y)});
    return ErrorCode::None;
  });
}

void pinq_pred_line_rep(Pint ws_type, Pint index, Pint* error_ind, Pline_bundle* rep) {
  inquirePredefined(ws_type, index, error_ind, rep, &Phigs::inquirePredefinedPolylineRepresentation);
}
void pinq_pred_marker_rep(Pint ws_type, Pint index, Pint* error_ind, Pmarker_bundle* rep) {
  inquirePredefined(ws_type, index, error_ind, rep, &Phigs::inquirePredefinedPolymarkerRepresentation);
}
void pinq_pred_text_rep(Pint ws_type, Pint index, Pint* error_ind, Ptext_bundle* rep) {
  inquirePredefined(ws_type, index, error_ind, rep, &Phigs::inquirePredefinedTextRepresentation);
}
void pinq_pred_int_rep(Pint ws_type, Pint index, Pint* error_ind, Pint_bundle* rep) {
  inquirePredefined(ws_type, index, error_ind, rep, &Phigs::inquirePredefinedInteriorRepresentation);
}
void pinq_pred_edge_rep(Pint ws_type, Pint index, Pint* error_ind, Pedge_bundle* rep) {
  inquirePredefined(ws_type, index, error_ind, rep, &Phigs::inquirePredefinedEdgeRepresentation);
}

}  // extern "C"
