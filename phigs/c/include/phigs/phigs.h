/*
 * phigs.h -- the ISO C binding of PHIGS (ISO/IEC 9593-4) over the phigs library.
 *
 * Pure C99. Names, types, constants and argument orders are the binding's; only the functions
 * the library implements are declared (docs/c-binding.md lists the others and why they are
 * missing). Pfloat is float, as in the binding; the library computes in double.
 *
 * Matrices: Pmatrix3 is Pfloat[4][4] indexed [row][col]; points are column vectors, p' = M.p,
 * so a translation is in the last column (m[0][3], m[1][3], m[2][3]).
 *
 * Errors: a function that fails changes nothing and calls the error handler (perr_hand by
 * default, which calls perr_log: one line "PHIGS error N in FUNCTION NAME: text" appended to
 * the error file named at popen_phigs, stderr when NULL). Inquiries and utilities return their error in *error_ind instead. No C++ exception
 * leaves the library: memory exhaustion is error 900.
 */
#ifndef PHIGS_PHIGS_H
#define PHIGS_PHIGS_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

#if defined(__GNUC__)
#define PHIGS_C_API __attribute__((visibility("default")))
#else
#define PHIGS_C_API
#endif

/* In C++ the enumerations are int-based, so that any int a C caller passes is a valid value
 * (the library reports the out-of-range ones as error 2202). */
#ifdef __cplusplus
#define PHIGS_ENUM_BASE : int
#else
#define PHIGS_ENUM_BASE
#endif

/* ---- Basic types */
typedef int Pint;
typedef long Plong;
typedef float Pfloat;
/** A store: memory the library owns for the variable-size results of inquiries (a handle, not
 *  an address: handles are never reused, so a deleted store is recognised). */
typedef void *Pstore;
/** A connection identifier (popen_ws): for the workstation types below, a file path or NULL. */
typedef void *Pconnid;
typedef Pfloat Pmatrix3[4][4];
typedef Pfloat Pmatrix[3][3];

/* ---- Workstation types (popen_ws). Values are this library's. */
/** An X window (VTK), 600x600; OPEN WORKSTATION fails with error 55 when no display can be
 *  opened. Its connection identifier is not read (an X11 program's means nothing here). */
#define PHIGS_WS_TYPE_WINDOW    ((Pint)1)
/** Offscreen (VTK): conn_id is the PNG path ("out.png", optionally "out.png@WxH"; default
 *  600x600, 3x3 supersampled as `phigs render`), written at each pupd_ws and at pclose_ws;
 *  NULL or "" draws without writing. */
#define PHIGS_WS_TYPE_OFFSCREEN ((Pint)2)
/** Trace: each pupd_ws traverses what is posted and writes the textbook table of L, G and
 *  C = G.L (numeric) to the file conn_id (replaced at each update), or to stdout when NULL. */
#define PHIGS_WS_TYPE_TRACE     ((Pint)3)
/** The X11R5/PEX-SI type names: both are the window type here. */
extern PHIGS_C_API Pint phigs_ws_type_x_tool;
extern PHIGS_C_API Pint phigs_ws_type_x_drawable;

/* ---- popen_phigs arguments */
#define PDEF_MEM_SIZE ((size_t)(-1))
#define PDEF_ERR_FILE ((const char *)0)

/* ---- Error numbers this binding adds (implementation-defined, negative as ISO reserves) */
/** A list argument has a negative count or a NULL array with a positive count, or a pointer
 *  argument is NULL. */
#define PHIGS_ERR_BAD_LIST  (-200)
/** The library failed unexpectedly (an internal exception, caught at the binding). */
#define PHIGS_ERR_INTERNAL  (-201)

/* ---- Enumerations */
typedef enum PHIGS_ENUM_BASE { PSYS_ST_PHCL, PSYS_ST_PHOP } Psys_st;
typedef enum PHIGS_ENUM_BASE { PWS_ST_WSCL, PWS_ST_WSOP } Pws_st;
typedef enum PHIGS_ENUM_BASE { PSTRUCT_ST_STCL, PSTRUCT_ST_STOP } Pstruct_st;
typedef enum PHIGS_ENUM_BASE { PST_ARCL, PST_AROP } Par_st;
typedef enum PHIGS_ENUM_BASE { PRES_MAINTAIN, PRES_ABANDON, PRES_UPD } Pconf_res;
typedef enum PHIGS_ENUM_BASE { PSTRUCT_STATUS_NON_EXISTENT, PSTRUCT_STATUS_EMPTY, PSTRUCT_STATUS_NOT_EMPTY } Pstruct_status;
typedef enum PHIGS_ENUM_BASE { PSTRUCT_NONE, PSTRUCT_OPEN } Popen_struct_status;
typedef enum PHIGS_ENUM_BASE { PEDIT_INSERT, PEDIT_REPLACE } Pedit_mode;
typedef enum PHIGS_ENUM_BASE { PFLAG_DEL, PFLAG_KEEP } Pref_flag;
typedef enum PHIGS_ENUM_BASE { PERR_OFF, PERR_ON } Perr_mode;
typedef enum PHIGS_ENUM_BASE { PDIR_BACKWARD, PDIR_FORWARD } Psearch_dir;
typedef enum PHIGS_ENUM_BASE { PSEARCH_STATUS_FAILURE, PSEARCH_STATUS_SUCCESS } Psearch_status;
typedef enum PHIGS_ENUM_BASE { PORDER_TOP_FIRST, PORDER_BOTTOM_FIRST } Ppath_order;
typedef enum PHIGS_ENUM_BASE { PTYPE_PRECONCAT, PTYPE_POSTCONCAT, PTYPE_REPLACE } Pcompose_type;
typedef enum PHIGS_ENUM_BASE { PTYPE_PARAL, PTYPE_PERSPECT } Pproj_type;
typedef enum PHIGS_ENUM_BASE { PIND_NO_CLIP, PIND_CLIP } Pclip_ind;
typedef enum PHIGS_ENUM_BASE { PFLAG_COND, PFLAG_ALWAYS } Pctrl_flag;
typedef enum PHIGS_ENUM_BASE { PFLAG_POSTPONE, PFLAG_PERFORM } Pregen_flag;
typedef enum PHIGS_ENUM_BASE { PDEFER_ASAP, PDEFER_BNIG, PDEFER_BNIL, PDEFER_ASTI, PDEFER_WAIT } Pdefer_mode;
typedef enum PHIGS_ENUM_BASE { PMODE_NIVE, PMODE_UWOR, PMODE_UQUM } Pmod_mode;
typedef enum PHIGS_ENUM_BASE { PSURF_NOT_EMPTY, PSURF_EMPTY } Pdisp_surf_empty;
typedef enum PHIGS_ENUM_BASE { PVISUAL_ST_CORRECT, PVISUAL_ST_DEFER, PVISUAL_ST_SIMULATED } Pvisual_st;
typedef enum PHIGS_ENUM_BASE { PNET_CSS, PNET_AR } Pstruct_net_source;
typedef enum PHIGS_ENUM_BASE { PINQ_SET, PINQ_REALIZED } Pinq_type;
typedef enum PHIGS_ENUM_BASE { PUPD_NOT_PEND, PUPD_PEND } Pupd_st;
typedef enum PHIGS_ENUM_BASE { PPREC_STRING, PPREC_CHAR, PPREC_STROKE } Ptext_prec;
typedef enum PHIGS_ENUM_BASE { PPATH_RIGHT, PPATH_LEFT, PPATH_UP, PPATH_DOWN } Ptext_path;
typedef enum PHIGS_ENUM_BASE { PHOR_NORM, PHOR_LEFT, PHOR_CTR, PHOR_RIGHT } Phor_text_align;
typedef enum PHIGS_ENUM_BASE { PVERT_NORM, PVERT_TOP, PVERT_CAP, PVERT_HALF, PVERT_BASE, PVERT_BOTTOM } Pvert_text_align;
typedef enum PHIGS_ENUM_BASE { PSTYLE_HOLLOW, PSTYLE_SOLID, PSTYLE_PAT, PSTYLE_HATCH, PSTYLE_EMPTY } Pint_style;
typedef enum PHIGS_ENUM_BASE { PEDGE_OFF, PEDGE_ON } Pedge_flag;
typedef enum PHIGS_ENUM_BASE { PASF_BUNDLED, PASF_INDIV } Pasf;
typedef enum PHIGS_ENUM_BASE {
  PASPECT_LINETYPE, PASPECT_LINEWIDTH, PASPECT_LINE_COLR_IND, PASPECT_MARKER_TYPE, PASPECT_MARKER_SIZE,
  PASPECT_MARKER_COLR_IND, PASPECT_TEXT_FONT, PASPECT_TEXT_PREC, PASPECT_CHAR_EXPAN, PASPECT_CHAR_SPACE,
  PASPECT_TEXT_COLR_IND, PASPECT_INT_STYLE, PASPECT_INT_STYLE_IND, PASPECT_INT_COLR_IND, PASPECT_EDGE_FLAG,
  PASPECT_EDGETYPE, PASPECT_EDGEWIDTH, PASPECT_EDGE_COLR_IND
} Paspect;

/** Element types, in the binding's order. The library creates the ones its functions make;
 *  the others (GDPs, GSEs, HLHSR identifiers, ...) never occur in its structures. */
typedef enum PHIGS_ENUM_BASE {
  PELEM_ALL, PELEM_NIL,
  PELEM_POLYLINE3, PELEM_POLYLINE, PELEM_POLYMARKER3, PELEM_POLYMARKER, PELEM_TEXT3, PELEM_TEXT,
  PELEM_ANNO_TEXT_REL3, PELEM_ANNO_TEXT_REL, PELEM_FILL_AREA3, PELEM_FILL_AREA,
  PELEM_FILL_AREA_SET3, PELEM_FILL_AREA_SET, PELEM_CELL_ARRAY3, PELEM_CELL_ARRAY, PELEM_GDP3,
  PELEM_GDP, PELEM_LINE_IND, PELEM_MARKER_IND, PELEM_TEXT_IND, PELEM_INT_IND, PELEM_EDGE_IND,
  PELEM_LINETYPE, PELEM_LINEWIDTH, PELEM_LINE_COLR_IND, PELEM_MARKER_TYPE, PELEM_MARKER_SIZE,
  PELEM_MARKER_COLR_IND, PELEM_TEXT_FONT, PELEM_TEXT_PREC, PELEM_CHAR_EXPAN, PELEM_CHAR_SPACE,
  PELEM_TEXT_COLR_IND, PELEM_CHAR_HT, PELEM_CHAR_UP_VEC, PELEM_TEXT_PATH, PELEM_TEXT_ALIGN,
  PELEM_ANNO_CHAR_HT, PELEM_ANNO_CHAR_UP_VEC, PELEM_ANNO_PATH, PELEM_ANNO_ALIGN,
  PELEM_ANNO_STYLE, PELEM_INT_STYLE, PELEM_INT_STYLE_IND, PELEM_INT_COLR_IND, PELEM_EDGE_FLAG,
  PELEM_EDGETYPE, PELEM_EDGEWIDTH, PELEM_EDGE_COLR_IND, PELEM_PAT_SIZE,
  PELEM_PAT_REF_POINT_VECS, PELEM_PAT_REF_POINT, PELEM_ADD_NAMES_SET, PELEM_REMOVE_NAMES_SET,
  PELEM_INDIV_ASF, PELEM_HLHSR_ID, PELEM_LOCAL_MODEL_TRAN3, PELEM_LOCAL_MODEL_TRAN,
  PELEM_GLOBAL_MODEL_TRAN3, PELEM_GLOBAL_MODEL_TRAN, PELEM_MODEL_CLIP_VOL3,
  PELEM_MODEL_CLIP_VOL, PELEM_MODEL_CLIP_IND, PELEM_RESTORE_MODEL_CLIP_VOL, PELEM_VIEW_IND,
  PELEM_EXEC_STRUCT, PELEM_LABEL, PELEM_APPL_DATA, PELEM_GSE, PELEM_PICK_ID,
  PELEM_NUM_EL_TYPES
} Pelem_type;

/* ---- Modelling clipping operators (pset_model_clip_vol3's op) */
#define PMC_REPLACE   (1)
#define PMC_INTERSECT (2)

/* ---- Line and marker types, annotation styles */
#define PLINE_SOLID     (1)
#define PLINE_DASH      (2)
#define PLINE_DOT       (3)
#define PLINE_DASH_DOT  (4)
#define PMARKER_DOT      (1)
#define PMARKER_PLUS     (2)
#define PMARKER_ASTERISK (3)
#define PMARKER_CIRCLE   (4)
#define PMARKER_CROSS    (5)
#define PANNO_STYLE_UNCONNECTED (1)
#define PANNO_STYLE_LEAD_LINE   (2)
/* ---- Colour models (pset_colr_model): how the colour table's components are read; every
 * workstation type has all four and opens in RGB. */
#define PMODEL_RGB    (1)
#define PMODEL_CIELUV (2)
#define PMODEL_HSV    (3)
#define PMODEL_HLS    (4)
/* ---- HLHSR (pset_hlhsr_id, pset_hlhsr_mode): OFF primitives are drawn over what was drawn
 * before them, ON ones are hidden by nearer ones in mode ZBUFF; mode NONE draws in traversal
 * order. */
#define PHIGS_HLHSR_ID_OFF     (0)
#define PHIGS_HLHSR_ID_ON      (1)
#define PHIGS_HLHSR_MODE_NONE  (0)
#define PHIGS_HLHSR_MODE_ZBUFF (1)

/* ---- Structured types */
typedef struct { Pfloat x, y; } Ppoint;
typedef struct { Pfloat x, y, z; } Ppoint3;
typedef struct { Pfloat delta_x, delta_y; } Pvec;
typedef struct { Pfloat delta_x, delta_y, delta_z; } Pvec3;
typedef struct { Pfloat size_x, size_y; } Pfloat_size;
typedef struct { Pint size_x, size_y; } Pint_size;
typedef struct { Pfloat x_min, x_max, y_min, y_max; } Plimit;
typedef struct { Pfloat x_min, x_max, y_min, y_max, z_min, z_max; } Plimit3;
typedef struct { Pint num_points; Ppoint *points; } Ppoint_list;
typedef struct { Pint num_points; Ppoint3 *points; } Ppoint_list3;
typedef struct { Pint num_point_lists; Ppoint_list *point_lists; } Ppoint_list_list;
typedef struct { Pint num_point_lists; Ppoint_list3 *point_lists; } Ppoint_list_list3;
typedef struct { Pint num_ints; Pint *ints; } Pint_list;
/** A modelling clipping half-space: the points x with (x - point) . norm >= 0. */
typedef struct { Ppoint3 point; Pvec3 norm; } Phalf_space3;
typedef struct { Ppoint point; Pvec norm; } Phalf_space;
typedef struct { Pint num_half_spaces; Phalf_space3 *half_spaces; } Phalf_space_list3;
typedef struct { Pint num_half_spaces; Phalf_space *half_spaces; } Phalf_space_list;
typedef struct { size_t size; void *data; } Pdata;
typedef struct { Phor_text_align hor; Pvert_text_align vert; } Ptext_align;
typedef struct { Pfloat red, green, blue; } Prgb;
typedef struct { Pfloat cieluv_x, cieluv_y, cieluv_y_lum; } Pcieluv;
typedef struct { Pfloat hue, satur, value; } Phsv;
typedef struct { Pfloat hue, lightness, satur; } Phls;
/** A colour; this library's workstations use the RGB model (rgb). */
typedef union { Prgb rgb; Pcieluv cieluv; Phls hls; Phsv hsv; Pdata unsupp; } Pcolr_rep;
typedef struct { Pint_size dims; Pint *colr_array; } Ppat_rep;
/** A cell array's parallelogram: the corners P, Q, R (the fourth is Q + R - P). */
typedef struct { Ppoint3 p, q, r; } Pparal;
/** A cell array's rectangle: the diagonal corners P and Q. */
typedef struct { Ppoint p, q; } Prect;
/** The generalized drawing primitives this library registers (SunPHIGS's identifiers; angles in
 *  radians, counter-clockwise; docs/c-binding.md). A circle or circular arc takes its centre as
 *  its one point; an ellipse or elliptical arc its centre and the ends of two conjugate semi-axes. */
#define PGDP_CIRCLE (-2)
#define PGDP_CIRC_ARC (-3)
#define PGDP_CIRC_ARC_CLOSE (-4)
#define PGDP_ELLIPSE (-8)
#define PGDP_ELL_ARC (-9)
#define PGDP_ELL_ARC_CLOSE (-10)
/** How a closed arc is closed: through the centre, or by the chord. */
#define PGDP_CLOSE_PIE (0)
#define PGDP_CLOSE_CHORD (1)
typedef struct { Pint num_floats; Pfloat *floats; } Pfloat_list;
/** A GDP data record: the member named after a registered GDP (none for PGDP_ELLIPSE); for any
 *  other identifier the library keeps the record as a list of reals, unsupp. */
typedef union {
  struct { Pfloat radius; } circle;
  struct { Pfloat radius, start_ang, end_ang; } circ_arc;
  struct { Pfloat radius, start_ang, end_ang; Pint close; } circ_arc_close;
  struct { Pfloat start_ang, end_ang; } ell_arc;
  struct { Pfloat start_ang, end_ang; Pint close; } ell_arc_close;
  Pfloat_list unsupp;
} Pgdp_data3;
typedef Pgdp_data3 Pgdp_data;
/** A GSE data record: the library registers no GSE, so every record is unsupp (its bytes). */
typedef union { Pdata unsupp; } Pgse_data;
typedef struct { Pint struct_id; Pint elem_pos; } Pelem_ref;
typedef struct { Pint num_elem_refs; Pelem_ref *elem_refs; } Pelem_ref_list;
typedef struct { Pint num_elem_ref_lists; Pelem_ref_list *elem_ref_lists; } Pelem_ref_list_list;
typedef struct { Pint num_elem_types; Pelem_type *elem_types; } Pelem_type_list;
typedef struct { Pint id; char *name; } Par_file;
typedef struct { Pint num_ar_files; Par_file *ar_files; } Par_file_list;
typedef struct { Pint_list incl_set; Pint_list excl_set; } Pfilter;
typedef struct { Pint num_filters; Pfilter *filters; } Pfilter_list;
typedef struct { Pint id; Pfloat disp_pri; } Pposted_struct;
typedef struct { Pint num_postings; Pposted_struct *postings; } Pposted_struct_list;
typedef struct {
  Pmatrix3 ori_matrix;
  Pmatrix3 map_matrix;
  Plimit3 clip_limit;
  Pclip_ind xy_clip, back_clip, front_clip;
} Pview_rep3;
typedef struct {
  Plimit win;
  Plimit3 proj_vp;
  Pproj_type proj_type;
  Ppoint3 proj_ref_point;
  Pfloat view_plane, back_plane, front_plane;
} Pview_map3;
/** SET VIEW REPRESENTATION (2D): z passes through, z clipping limits [0, 1], no front or back clipping. */
typedef struct {
  Pmatrix ori_matrix;
  Pmatrix map_matrix;
  Plimit clip_limit;
  Pclip_ind xy_clip;
} Pview_rep;
typedef struct {
  Plimit win;
  Plimit proj_vp;
} Pview_map;

/** Bundle representations (SET / INQUIRE ... REPRESENTATION); the library's predefined bundles are in docs/vtk.md. */
typedef struct { Pint type; Pfloat width; Pint colr_ind; } Pline_bundle;
typedef struct { Pint type; Pfloat size; Pint colr_ind; } Pmarker_bundle;
typedef struct { Pint font; Ptext_prec prec; Pfloat char_expan; Pfloat char_space; Pint colr_ind; } Ptext_bundle;
typedef struct { Pint_style style; Pint style_ind; Pint colr_ind; } Pint_bundle;
typedef struct { Pedge_flag flag; Pint type; Pfloat width; Pint colr_ind; } Pedge_bundle;

/** Element content (pinq_elem_content): the member named after the element type is valid. */
typedef union {
  Pint int_data;       /* colour indices, types, label, EXECUTE target, pick id, view index, ... */
  Pfloat float_data;   /* scale factors, character heights, expansion, spacing */
  Ppoint_list3 point_list3;
  Ppoint_list point_list;
  Ppoint_list_list3 point_list_list3;
  Ppoint_list_list point_list_list;
  struct { Ppoint3 pos; Pvec3 dir[2]; char *char_string; } text3;
  struct { Ppoint pos; char *char_string; } text;
  struct { Ppoint3 ref_point; Pvec3 offset; char *char_string; } anno_text_rel3;
  struct { Ppoint ref_point; Pvec offset; char *char_string; } anno_text_rel;
  struct { Pparal paral; Ppat_rep colr_array; } cell_array3;
  struct { Prect rect; Ppat_rep colr_array; } cell_array;
  struct { Pint id; Ppoint_list3 point_list; Pgdp_data3 data; } gdp3;
  struct { Pint id; Ppoint_list point_list; Pgdp_data data; } gdp;
  struct { Pint id; Pgse_data data; } gse;
  Ptext_prec text_prec;
  Pvec char_up_vec;    /* also the annotation text up vector */
  Ptext_path text_path;
  Ptext_align text_align;
  Pint_style int_style;
  Pedge_flag edge_flag;
  Ppoint pat_ref_point;
  Pfloat_size pat_size;
  struct { Ppoint3 ref_point; Pvec3 ref_vec[2]; } pat_ref_point_vecs;
  Pint_list names;
  struct { Pcompose_type compose_type; Pmatrix3 matrix; } local_tran3;
  struct { Pcompose_type compose_type; Pmatrix matrix; } local_tran;
  Pmatrix3 global_tran3;
  Pmatrix global_tran;
  Pdata appl_data;
  struct { Pint op; Phalf_space_list3 half_spaces; } model_clip3;
  struct { Pint op; Phalf_space_list half_spaces; } model_clip;
  Pclip_ind clip_ind;
  struct { Paspect id; Pasf source; } asf;  /* PELEM_INDIV_ASF; the bundle indices are int_data */
} Pelem_data;

/* ---- Function identifiers (the error handler's second argument) */
#define Pfn_open_phigs            (0)
#define Pfn_close_phigs           (1)
#define Pfn_open_ws               (2)
#define Pfn_close_ws              (3)
#define Pfn_redraw_all_structs    (4)
#define Pfn_upd_ws                (5)
#define Pfn_set_disp_upd_st       (6)
#define Pfn_message               (7)
#define Pfn_polyline3             (8)
#define Pfn_polyline              (9)
#define Pfn_polymarker3           (10)
#define Pfn_polymarker            (11)
#define Pfn_text3                 (12)
#define Pfn_text                  (13)
#define Pfn_anno_text_rel3        (14)
#define Pfn_anno_text_rel         (15)
#define Pfn_fill_area3            (16)
#define Pfn_fill_area             (17)
#define Pfn_fill_area_set3        (18)
#define Pfn_fill_area_set         (19)
#define Pfn_cell_array3           (20)
#define Pfn_cell_array            (21)
#define Pfn_gdp3                  (22)
#define Pfn_gdp                   (23)
#define Pfn_set_line_ind          (24)
#define Pfn_set_marker_ind        (25)
#define Pfn_set_text_ind          (26)
#define Pfn_set_int_ind           (27)
#define Pfn_set_edge_ind          (28)
#define Pfn_set_linetype          (29)
#define Pfn_set_linewidth         (30)
#define Pfn_set_line_colr_ind     (31)
#define Pfn_set_marker_type       (32)
#define Pfn_set_marker_size       (33)
#define Pfn_set_marker_colr_ind   (34)
#define Pfn_set_text_font         (35)
#define Pfn_set_text_prec         (36)
#define Pfn_set_char_expan        (37)
#define Pfn_set_char_space        (38)
#define Pfn_set_text_colr_ind     (39)
#define Pfn_set_char_ht           (40)
#define Pfn_set_char_up_vec       (41)
#define Pfn_set_text_path         (42)
#define Pfn_set_text_align        (43)
#define Pfn_set_anno_char_ht      (44)
#define Pfn_set_anno_char_up_vec  (45)
#define Pfn_set_anno_path         (46)
#define Pfn_set_anno_align        (47)
#define Pfn_set_anno_style        (48)
#define Pfn_set_int_style         (49)
#define Pfn_set_int_style_ind     (50)
#define Pfn_set_int_colr_ind      (51)
#define Pfn_set_edge_flag         (52)
#define Pfn_set_edgetype          (53)
#define Pfn_set_edgewidth         (54)
#define Pfn_set_edge_colr_ind     (55)
#define Pfn_set_pat_size          (56)
#define Pfn_set_pat_ref_point_vecs (57)
#define Pfn_set_pat_ref_point     (58)
#define Pfn_add_names_set         (59)
#define Pfn_remove_names_set      (60)
#define Pfn_set_indiv_asf         (61)
#define Pfn_set_line_rep          (62)
#define Pfn_set_marker_rep        (63)
#define Pfn_set_text_rep          (64)
#define Pfn_set_int_rep           (65)
#define Pfn_set_edge_rep          (66)
#define Pfn_set_pat_rep           (67)
#define Pfn_set_colr_rep          (68)
#define Pfn_set_highl_filter      (69)
#define Pfn_set_invis_filter      (70)
#define Pfn_set_colr_model        (71)
#define Pfn_set_hlhsr_id          (72)
#define Pfn_set_hlhsr_mode        (73)
#define Pfn_set_local_tran3       (74)
#define Pfn_set_local_tran        (75)
#define Pfn_set_global_tran3      (76)
#define Pfn_set_global_tran       (77)
#define Pfn_set_model_clip_vol3   (78)
#define Pfn_set_model_clip_vol    (79)
#define Pfn_set_model_clip_ind    (80)
#define Pfn_restore_model_clip_vol (81)
#define Pfn_set_view_ind          (82)
#define Pfn_set_view_rep3         (83)
#define Pfn_set_view_rep          (84)
#define Pfn_set_ws_win3           (86)
#define Pfn_set_ws_win            (87)
#define Pfn_set_ws_vp3            (88)
#define Pfn_set_ws_vp             (89)
#define Pfn_open_struct           (90)
#define Pfn_close_struct          (91)
#define Pfn_exec_struct           (92)
#define Pfn_label                 (93)
#define Pfn_appl_data             (94)
#define Pfn_gse                   (95)
#define Pfn_set_edit_mode         (96)
#define Pfn_copy_all_elems_struct (97)
#define Pfn_set_elem_ptr          (98)
#define Pfn_offset_elem_ptr       (99)
#define Pfn_set_elem_ptr_label    (100)
#define Pfn_del_elem              (101)
#define Pfn_del_elem_range        (102)
#define Pfn_del_elems_labels      (103)
#define Pfn_empty_struct          (104)
#define Pfn_del_struct            (105)
#define Pfn_del_struct_net        (106)
#define Pfn_del_all_structs       (107)
#define Pfn_change_struct_id      (108)
#define Pfn_change_struct_refs    (109)
#define Pfn_change_struct_id_refs (110)
#define Pfn_post_struct           (111)
#define Pfn_unpost_struct         (112)
#define Pfn_unpost_all_structs    (113)
#define Pfn_open_ar_file          (114)
#define Pfn_close_ar_file         (115)
#define Pfn_ar_structs            (116)
#define Pfn_ar_struct_nets        (117)
#define Pfn_ar_all_structs        (118)
#define Pfn_set_conf_res          (119)
#define Pfn_ret_struct_ids        (120)
#define Pfn_ret_structs           (121)
#define Pfn_ret_struct_nets       (122)
#define Pfn_ret_all_structs       (123)
#define Pfn_ret_paths_ances       (124)
#define Pfn_ret_paths_descs       (125)
#define Pfn_del_structs_ar        (126)
#define Pfn_del_struct_nets_ar    (127)
#define Pfn_del_all_structs_ar    (128)
#define Pfn_set_pick_id           (129)
#define Pfn_set_pick_filter       (130)
#define Pfn_set_err_hand_mode     (179)

/* ---- Control and error handling */
/** OPEN PHIGS. error_file: the file perr_log appends to (NULL: stderr); memory is ignored. */
PHIGS_C_API void popen_phigs(const char *error_file, size_t memory);
/** CLOSE PHIGS: requires every workstation, the structure and every archive file closed
 *  (error 4); frees the stores. */
PHIGS_C_API void pclose_phigs(void);
/** EMERGENCY CLOSE PHIGS: closes the open structure, the archive files, the workstations (as
 *  pclose_ws does) and PHIGS; reports nothing. */
PHIGS_C_API void pemergency_close_phigs(void);
typedef void (*Perr_hand_func)(Pint error_num, Pint funct_num, const char *error_file);
/** The default error handler: calls perr_log. */
PHIGS_C_API void perr_hand(Pint error_num, Pint funct_num, const char *error_file);
/** ERROR LOGGING: appends "PHIGS error N in FUNCTION NAME: text" to error_file (stderr when
 *  NULL or when the file cannot be opened). */
PHIGS_C_API void perr_log(Pint error_num, Pint funct_num, const char *error_file);
/** SET ERROR HANDLER: new_err_hand is called for every error (NULL restores perr_hand); the
 *  previous one is stored in *old_err_hand when that is not NULL. */
PHIGS_C_API void pset_err_hand(Perr_hand_func new_err_hand, Perr_hand_func *old_err_hand);
PHIGS_C_API void pset_err_hand_mode(Perr_mode mode);
PHIGS_C_API void pinq_err_hand_mode(Pint *error_ind, Perr_mode *mode);
PHIGS_C_API void pinq_sys_st(Psys_st *sys_st);
PHIGS_C_API void pinq_ws_st(Pws_st *ws_st);
PHIGS_C_API void pinq_struct_st(Pstruct_st *struct_st);

/* ---- Workstations */
PHIGS_C_API void popen_ws(Pint ws_id, const void *conn_id, Pint ws_type);
PHIGS_C_API void pclose_ws(Pint ws_id);
PHIGS_C_API void predraw_all_structs(Pint ws_id, Pctrl_flag control_flag);
PHIGS_C_API void pupd_ws(Pint ws_id, Pregen_flag regen_flag);
PHIGS_C_API void pset_disp_upd_st(Pint ws_id, Pdefer_mode def_mode, Pmod_mode mod_mode);
/** MESSAGE: the workstation shows msg to its operator (the VTK types draw it over the picture's
 *  lower left corner until the next message, the trace type writes it into its next trace);
 *  3, 54. */
PHIGS_C_API void pmessage(Pint ws_id, const char *msg);
PHIGS_C_API void ppost_struct(Pint ws_id, Pint struct_id, Pfloat priority);
PHIGS_C_API void punpost_struct(Pint ws_id, Pint struct_id);
PHIGS_C_API void punpost_all_structs(Pint ws_id);
PHIGS_C_API void pset_colr_rep(Pint ws_id, Pint colr_ind, const Pcolr_rep *colr_rep);
/** 59 without output, 110 a model the type does not list (pinq_colr_model_facs); the table keeps
 *  its components, which are read in the new model from now on. */
PHIGS_C_API void pset_colr_model(Pint ws_id, Pint colr_model);
/** 59 without output, 111 a mode the type does not list (pinq_hlhsr_facs); the mode becomes
 *  current at the next pupd_ws or predraw_all_structs. */
PHIGS_C_API void pset_hlhsr_mode(Pint ws_id, Pint hlhsr_mode);
PHIGS_C_API void pset_line_rep(Pint ws_id, Pint line_ind, const Pline_bundle *line_bundle);
PHIGS_C_API void pset_marker_rep(Pint ws_id, Pint marker_ind, const Pmarker_bundle *marker_bundle);
PHIGS_C_API void pset_text_rep(Pint ws_id, Pint text_ind, const Ptext_bundle *text_bundle);
PHIGS_C_API void pset_int_rep(Pint ws_id, Pint int_ind, const Pint_bundle *int_bundle);
PHIGS_C_API void pset_edge_rep(Pint ws_id, Pint edge_ind, const Pedge_bundle *edge_bundle);
PHIGS_C_API void pinq_line_rep(Pint ws_id, Pint line_ind, Pinq_type type, Pint *error_ind, Pline_bundle *line_rep);
PHIGS_C_API void pinq_marker_rep(Pint ws_id, Pint marker_ind, Pinq_type type, Pint *error_ind, Pmarker_bundle *marker_rep);
PHIGS_C_API void pinq_text_rep(Pint ws_id, Pint text_ind, Pinq_type type, Pint *error_ind, Ptext_bundle *text_rep);
PHIGS_C_API void pinq_int_rep(Pint ws_id, Pint int_ind, Pinq_type type, Pint *error_ind, Pint_bundle *int_rep);
PHIGS_C_API void pinq_edge_rep(Pint ws_id, Pint edge_ind, Pinq_type type, Pint *error_ind, Pedge_bundle *edge_rep);
PHIGS_C_API void pinq_list_line_inds(Pint ws_id, Pint num_elems_appl_list, Pint start_ind, Pint *error_ind,
                                     Pint_list *def_line_ind, Pint *num_elems_impl_list);
PHIGS_C_API void pinq_list_marker_inds(Pint ws_id, Pint num_elems_appl_list, Pint start_ind, Pint *error_ind,
                                       Pint_list *def_marker_ind, Pint *num_elems_impl_list);
PHIGS_C_API void pinq_list_text_inds(Pint ws_id, Pint num_elems_appl_list, Pint start_ind, Pint *error_ind,
                                     Pint_list *def_text_ind, Pint *num_elems_impl_list);
PHIGS_C_API void pinq_list_int_inds(Pint ws_id, Pint num_elems_appl_list, Pint start_ind, Pint *error_ind,
                                    Pint_list *def_int_ind, Pint *num_elems_impl_list);
PHIGS_C_API void pinq_list_edge_inds(Pint ws_id, Pint num_elems_appl_list, Pint start_ind, Pint *error_ind,
                                     Pint_list *def_edge_ind, Pint *num_elems_impl_list);
PHIGS_C_API void pset_pat_rep(Pint ws_id, Pint pat_ind, const Ppat_rep *pat_rep);
PHIGS_C_API void pset_view_rep3(Pint ws_id, Pint view_ind, const Pview_rep3 *view_rep);
PHIGS_C_API void pset_view_rep(Pint ws_id, Pint view_ind, const Pview_rep *view_rep);
PHIGS_C_API void pset_ws_win3(Pint ws_id, const Plimit3 *window);
PHIGS_C_API void pset_ws_vp3(Pint ws_id, const Plimit3 *viewport);
/** The 2D forms: x and y as given, z as it was. */
PHIGS_C_API void pset_ws_win(Pint ws_id, const Plimit *window);
PHIGS_C_API void pset_ws_vp(Pint ws_id, const Plimit *viewport);
PHIGS_C_API void pset_invis_filter(Pint ws_id, const Pfilter *filter);
PHIGS_C_API void pset_highl_filter(Pint ws_id, const Pfilter *filter);
/** SET PICK FILTER: the workstation's one pick device; pick_num is not checked. */
PHIGS_C_API void pset_pick_filter(Pint ws_id, Pint pick_num, const Pfilter *filter);

/* ---- Structures */
PHIGS_C_API void popen_struct(Pint struct_id);
PHIGS_C_API void pclose_struct(void);
PHIGS_C_API void pset_edit_mode(Pedit_mode edit_mode);
PHIGS_C_API void pset_elem_ptr(Pint elem_ptr_value);
PHIGS_C_API void poffset_elem_ptr(Pint elem_ptr_offset);
PHIGS_C_API void pset_elem_ptr_label(Pint label);
PHIGS_C_API void pdel_elem(void);
PHIGS_C_API void pdel_elem_range(Pint elem_ptr1_value, Pint elem_ptr2_value);
PHIGS_C_API void pdel_elems_labels(Pint label1_id, Pint label2_id);
PHIGS_C_API void pempty_struct(Pint struct_id);
PHIGS_C_API void pdel_struct(Pint struct_id);
PHIGS_C_API void pdel_struct_net(Pint struct_id, Pref_flag ref_flag);
PHIGS_C_API void pdel_all_structs(void);
PHIGS_C_API void pcopy_all_elems_struct(Pint struct_id);
PHIGS_C_API void pchange_struct_id(Pint orig_struct_id, Pint result_struct_id);
PHIGS_C_API void pchange_struct_refs(Pint orig_struct_id, Pint result_struct_id);
PHIGS_C_API void pchange_struct_id_refs(Pint orig_struct_id, Pint result_struct_id);

/* ---- Archive files: the library's sealed archive format (docs/script.md), read at
 * popen_ar_file and written back at every function that changes it; locked against other
 * processes while open. At most 8 open at once (error 401). */
PHIGS_C_API void popen_ar_file(Pint archive_id, const char *archive_file);
PHIGS_C_API void pclose_ar_file(Pint archive_id);
/** ARCHIVE STRUCTURES: conflicts by the archival flag of pset_conf_res; warning 200 for
 *  structures that do not exist (the others are archived). */
PHIGS_C_API void par_structs(Pint archive_id, const Pint_list *struct_ids);
PHIGS_C_API void par_struct_nets(Pint archive_id, const Pint_list *struct_ids);
PHIGS_C_API void par_all_structs(Pint archive_id);
/** SET CONFLICT RESOLUTION. Defaults: archival PRES_UPD, retrieval PRES_ABANDON. */
PHIGS_C_API void pset_conf_res(Pconf_res archive_res, Pconf_res retrieve_res);
/** RETRIEVE STRUCTURES: conflicts by the retrieval flag (ABANDON: 405, nothing retrieved);
 *  identifiers the archive lacks give warning 408 and empty structures. */
PHIGS_C_API void pret_structs(Pint archive_id, const Pint_list *struct_ids);
PHIGS_C_API void pret_struct_nets(Pint archive_id, const Pint_list *struct_ids);
PHIGS_C_API void pret_all_structs(Pint archive_id);
/** RETRIEVE STRUCTURE IDENTIFIERS: the archive's identifiers, ascending, by the list convention
 *  of pinq_struct_ids (a start outside the list is error 2201, reported to the handler). */
PHIGS_C_API void pret_struct_ids(Pint archive_id, Pint num_elems_appl_list, Pint start_ind, Pint_list *ids,
                                 Pint *num_elems_impl_list);
/** DELETE STRUCTURES FROM ARCHIVE: warning 407 when some are not in the archive. */
PHIGS_C_API void pdel_structs_ar(Pint archive_id, const Pint_list *struct_ids);
/** DELETE STRUCTURE NETWORKS FROM ARCHIVE: each root's network as the archive holds it;
 *  warning 407 when a root is not in the archive (the others' networks are deleted). */
PHIGS_C_API void pdel_struct_nets_ar(Pint archive_id, const Pint_list *struct_ids);
PHIGS_C_API void pdel_all_structs_ar(Pint archive_id);
PHIGS_C_API void pinq_ar_st(Par_st *archive_state);
PHIGS_C_API void pinq_conf_res(Pint *error_ind, Pconf_res *archive_res, Pconf_res *retrieve_res);
/** RETRIEVE PATHS TO ANCESTORS / DESCENDANTS: INQUIRE PATHS over the network the archive's
 *  structures form; *paths points into store (replaced by its next use). A structure the
 *  archive lacks has no paths. Errors to the handler: 7, 404, 207 (depth < 0), 2202, 2203. */
PHIGS_C_API void pret_paths_ances(Pint archive_id, Pint struct_id, Ppath_order order, Pint depth,
                                  Pstore store, Pelem_ref_list_list **paths);
PHIGS_C_API void pret_paths_descs(Pint archive_id, Pint struct_id, Ppath_order order, Pint depth,
                                  Pstore store, Pelem_ref_list_list **paths);
/** The open archive files, ascending by identifier; names (as popen_ar_file was given them)
 *  live in store. */
PHIGS_C_API void pinq_ar_files(Pstore store, Pint *error_ind, Par_file_list **ar_files);
/** The archive's identifiers that also exist in the structure store, ascending, by the list
 *  convention of pinq_struct_ids. Errors in *error_ind: 7, 404, 2201. */
PHIGS_C_API void pinq_all_conf_structs(Pint archive_id, Pint num_elems_appl_list, Pint start_ind,
                                       Pint *error_ind, Pint_list *ids, Pint *num_elems_impl_list);
/** The conflicting structures of struct_id's network in the store (PNET_CSS) or in the archive
 *  (PNET_AR), ascending; 201 when struct_id is not in that source. */
PHIGS_C_API void pinq_conf_structs_net(Pint archive_id, Pint struct_id, Pstruct_net_source source,
                                       Pint num_elems_appl_list, Pint start_ind, Pint *error_ind,
                                       Pint_list *ids, Pint *num_elems_impl_list);

/* ---- Structure elements: transformations, references, labels */
PHIGS_C_API void pset_local_tran3(Pmatrix3 local_tran, Pcompose_type compose_type);
PHIGS_C_API void pset_local_tran(Pmatrix local_tran, Pcompose_type compose_type);
PHIGS_C_API void pset_global_tran3(Pmatrix3 global_tran);
PHIGS_C_API void pset_global_tran(Pmatrix global_tran);
PHIGS_C_API void pexec_struct(Pint struct_id);
PHIGS_C_API void plabel(Pint label_id);
PHIGS_C_API void pappl_data(const Pdata *data);
/** GENERALIZED STRUCTURE ELEMENT: stored, archived and traced; no GSE is registered, so traversal
 *  passes over it. */
PHIGS_C_API void pgse(Pint id, const Pgse_data *gse_data);

/* ---- Output primitives */
PHIGS_C_API void ppolyline3(const Ppoint_list3 *point_list);
PHIGS_C_API void ppolyline(const Ppoint_list *point_list);
PHIGS_C_API void ppolymarker3(const Ppoint_list3 *point_list);
PHIGS_C_API void ppolymarker(const Ppoint_list *point_list);
PHIGS_C_API void pfill_area3(const Ppoint_list3 *point_list);
PHIGS_C_API void pfill_area(const Ppoint_list *point_list);
PHIGS_C_API void pfill_area_set3(const Ppoint_list_list3 *point_list_list);
PHIGS_C_API void pfill_area_set(const Ppoint_list_list *point_list_list);
/** colr_array->dims.size_x columns from P towards Q by size_y rows from P towards R, row by
 *  row; 117 if a dimension is below 0 (a zero dimension draws nothing), 113 for an index below 0. */
PHIGS_C_API void pcell_array3(const Pparal *paral, const Ppat_rep *colr_array);
/** The rectangle at z = 0, columns along x and rows along y from P. */
PHIGS_C_API void pcell_array(const Prect *rect, const Ppat_rep *colr_array);
/** GENERALIZED DRAWING PRIMITIVE 3: stored whatever its identifier; the workstations draw the
 *  registered ones (PGDP_...) and nothing for others or for data they cannot interpret. gdp_data
 *  may be NULL for PGDP_ELLIPSE. */
PHIGS_C_API void pgdp3(const Ppoint_list3 *point_list, Pint gdp3_id, const Pgdp_data3 *gdp_data);
/** GENERALIZED DRAWING PRIMITIVE: the points at z = 0. */
PHIGS_C_API void pgdp(const Ppoint_list *point_list, Pint gdp_id, const Pgdp_data *gdp_data);
PHIGS_C_API void ptext3(const Ppoint3 *text_pos, const Pvec3 text_dir[2], const char *char_string);
PHIGS_C_API void ptext(const Ppoint *text_pos, const char *char_string);
PHIGS_C_API void panno_text_rel3(const Ppoint3 *ref_point, const Pvec3 *offset, const char *char_string);
PHIGS_C_API void panno_text_rel(const Ppoint *ref_point, const Pvec *offset, const char *char_string);

/* ---- Attributes */
PHIGS_C_API void pset_line_colr_ind(Pint line_colr_ind);
PHIGS_C_API void pset_linetype(Pint linetype);
PHIGS_C_API void pset_linewidth(Pfloat linewidth);
PHIGS_C_API void pset_marker_colr_ind(Pint marker_colr_ind);
PHIGS_C_API void pset_marker_type(Pint marker_type);
PHIGS_C_API void pset_marker_size(Pfloat marker_size);
PHIGS_C_API void pset_int_colr_ind(Pint int_colr_ind);
PHIGS_C_API void pset_int_style(Pint_style int_style);
PHIGS_C_API void pset_int_style_ind(Pint int_style_ind);
PHIGS_C_API void pset_pat_size(const Pfloat_size *pat_size);
PHIGS_C_API void pset_pat_ref_point(const Ppoint *ref_point);
PHIGS_C_API void pset_pat_ref_point_vecs(const Ppoint3 *ref_point, const Pvec3 pat_ref_vec[2]);
PHIGS_C_API void pset_edge_colr_ind(Pint edge_colr_ind);
PHIGS_C_API void pset_edge_flag(Pedge_flag edge_flag);
PHIGS_C_API void pset_edgetype(Pint edgetype);
PHIGS_C_API void pset_edgewidth(Pfloat edgewidth);
PHIGS_C_API void pset_text_colr_ind(Pint text_colr_ind);
PHIGS_C_API void pset_char_ht(Pfloat char_ht);
PHIGS_C_API void pset_char_up_vec(const Pvec *char_up_vec);
PHIGS_C_API void pset_text_path(Ptext_path text_path);
PHIGS_C_API void pset_text_font(Pint font);
PHIGS_C_API void pset_text_prec(Ptext_prec prec);
PHIGS_C_API void pset_char_expan(Pfloat char_expan);
PHIGS_C_API void pset_char_space(Pfloat char_space);
PHIGS_C_API void pset_text_align(const Ptext_align *text_align);
PHIGS_C_API void pset_anno_char_ht(Pfloat char_ht);
PHIGS_C_API void pset_anno_char_up_vec(const Pvec *char_up_vec);
PHIGS_C_API void pset_anno_path(Ptext_path text_path);
PHIGS_C_API void pset_anno_align(const Ptext_align *text_align);
PHIGS_C_API void pset_anno_style(Pint anno_style);
PHIGS_C_API void padd_names_set(const Pint_list *set);
PHIGS_C_API void premove_names_set(const Pint_list *set);
PHIGS_C_API void pset_pick_id(Pint pick_id);
PHIGS_C_API void pset_view_ind(Pint view_ind);
/** op: PMC_REPLACE or PMC_INTERSECT (else error 2202). */
PHIGS_C_API void pset_model_clip_vol3(Pint op, const Phalf_space_list3 *half_spaces);
PHIGS_C_API void pset_model_clip_vol(Pint op, const Phalf_space_list *half_spaces);
PHIGS_C_API void pset_model_clip_ind(Pclip_ind ind);
PHIGS_C_API void prestore_model_clip_vol(void);
PHIGS_C_API void pset_line_ind(Pint line_ind);
PHIGS_C_API void pset_marker_ind(Pint marker_ind);
PHIGS_C_API void pset_text_ind(Pint text_ind);
PHIGS_C_API void pset_int_ind(Pint int_ind);
PHIGS_C_API void pset_edge_ind(Pint edge_ind);
PHIGS_C_API void pset_indiv_asf(Paspect asf_id, Pasf asf_source);
PHIGS_C_API void pset_hlhsr_id(Pint hlhsr_id);

/* ---- Transformation utilities (angles in radians; errors in *error_ind, no handler call) */
PHIGS_C_API void ptranslate3(const Pvec3 *trans_vector, Pint *error_ind, Pmatrix3 tran_matrix);
PHIGS_C_API void ptranslate(const Pvec *trans_vector, Pint *error_ind, Pmatrix tran_matrix);
PHIGS_C_API void pscale3(const Pvec3 *scale_vector, Pint *error_ind, Pmatrix3 tran_matrix);
PHIGS_C_API void pscale(const Pvec *scale_vector, Pint *error_ind, Pmatrix tran_matrix);
PHIGS_C_API void protate_x(Pfloat rot_angle, Pint *error_ind, Pmatrix3 tran_matrix);
PHIGS_C_API void protate_y(Pfloat rot_angle, Pint *error_ind, Pmatrix3 tran_matrix);
PHIGS_C_API void protate_z(Pfloat rot_angle, Pint *error_ind, Pmatrix3 tran_matrix);
PHIGS_C_API void protate(Pfloat rot_angle, Pint *error_ind, Pmatrix tran_matrix);
/** COMPOSE MATRIX 3: result = a.b (b applied first); result may be a or b. */
PHIGS_C_API void pcompose_matrix3(Pmatrix3 a, Pmatrix3 b, Pint *error_ind, Pmatrix3 result);
PHIGS_C_API void pcompose_matrix(Pmatrix a, Pmatrix b, Pint *error_ind, Pmatrix result);
/** BUILD TRANSFORMATION MATRIX 3: T(shift).T(pt).Rz.Ry.Rx.S.T(-pt). */
PHIGS_C_API void pbuild_tran_matrix3(const Ppoint3 *pt, const Pvec3 *shift, Pfloat x_angle,
                                     Pfloat y_angle, Pfloat z_angle, const Pvec3 *scale,
                                     Pint *error_ind, Pmatrix3 tran_matrix);
PHIGS_C_API void pbuild_tran_matrix(const Ppoint *pt, const Pvec *shift, Pfloat angle,
                                    const Pvec *scale, Pint *error_ind, Pmatrix tran_matrix);
/** COMPOSE TRANSFORMATION MATRIX 3: BUILD(...).matrix. */
PHIGS_C_API void pcompose_tran_matrix3(Pmatrix3 matrix, const Ppoint3 *pt, const Pvec3 *shift,
                                       Pfloat x_angle, Pfloat y_angle, Pfloat z_angle,
                                       const Pvec3 *scale, Pint *error_ind, Pmatrix3 result);
PHIGS_C_API void pcompose_tran_matrix(Pmatrix matrix, const Ppoint *pt, const Pvec *shift,
                                      Pfloat angle, const Pvec *scale, Pint *error_ind,
                                      Pmatrix result);
/** TRANSFORM POINT 3: error -101 when the homogeneous w is 0. */
PHIGS_C_API void ptran_point3(const Ppoint3 *point, Pmatrix3 tran_matrix, Pint *error_ind, Ppoint3 *result);
PHIGS_C_API void ptran_point(const Ppoint *point, Pmatrix tran_matrix, Pint *error_ind, Ppoint *result);
PHIGS_C_API void peval_view_ori_matrix3(const Ppoint3 *view_ref_point, const Pvec3 *view_norm_vec,
                                        const Pvec3 *view_up_vec, Pint *error_ind,
                                        Pmatrix3 view_ori_matrix);
PHIGS_C_API void peval_view_map_matrix3(const Pview_map3 *map, Pint *error_ind, Pmatrix3 view_map_matrix);
/** EVALUATE VIEW ORIENTATION MATRIX (2D): error 160 for a zero view up vector. */
PHIGS_C_API void peval_view_ori_matrix(const Ppoint *view_ref_point, const Pvec *view_up_vec, Pint *error_ind,
                                       Pmatrix view_ori_matrix);
/** EVALUATE VIEW MAPPING MATRIX (2D): errors 151, 152, 155. */
PHIGS_C_API void peval_view_map_matrix(const Pview_map *map, Pint *error_ind, Pmatrix view_map_matrix);

/* ---- Stores: each inquiry that fills a store replaces what the store held before */
PHIGS_C_API void pcreate_store(Pint *error_ind, Pstore *store);
PHIGS_C_API void pdel_store(Pstore store);

/* ---- Inquiries (errors in *error_ind, never the handler) */
PHIGS_C_API void pinq_edit_mode(Pint *error_ind, Pedit_mode *edit_mode);
PHIGS_C_API void pinq_open_struct(Pint *error_ind, Popen_struct_status *status, Pint *struct_id);
PHIGS_C_API void pinq_elem_ptr(Pint *error_ind, Pint *elem_ptr_value);
PHIGS_C_API void pinq_struct_status(Pint struct_id, Pint *error_ind, Pstruct_status *status);
/** Identifiers ascending. The application's list struct_ids->ints holds num_elems_appl_list
 *  entries; from start_ind on as many as fit are copied; *num_elems_impl_list is the total. */
PHIGS_C_API void pinq_struct_ids(Pint num_elems_appl_list, Pint start_ind, Pint *error_ind,
                                 Pint_list *struct_ids, Pint *num_elems_impl_list);
/** INQUIRE MODELLING CLIPPING FACILITIES: *num_planes distinct half-spaces promised (64; every
 *  half-space is applied), the operators (PMC_REPLACE, PMC_INTERSECT) copied into ops->ints as
 *  pinq_struct_ids copies its list; *num_elems_impl_list is their number (2). */
PHIGS_C_API void pinq_model_clip_facs(Pint num_elems_appl_list, Pint start_ind, Pint *error_ind, Pint *num_planes,
                                      Pint_list *ops, Pint *num_elems_impl_list);
/** elem_size: the bytes pinq_elem_content needs in a store for this element. */
PHIGS_C_API void pinq_elem_type_size(Pint struct_id, Pint elem_num, Pint *error_ind,
                                     Pelem_type *elem_type, size_t *elem_size);
PHIGS_C_API void pinq_cur_elem_type_size(Pint *error_ind, Pelem_type *elem_type, size_t *elem_size);
/** *elem_data points into store, valid until the store is used again or deleted. */
PHIGS_C_API void pinq_elem_content(Pint struct_id, Pint elem_num, Pstore store, Pint *error_ind,
                                   Pelem_data **elem_data);
PHIGS_C_API void pinq_cur_elem_content(Pstore store, Pint *error_ind, Pelem_data **elem_data);
PHIGS_C_API void pinq_paths_ances(Pint struct_id, Ppath_order order, Pint depth, Pstore store,
                                  Pint *error_ind, Pelem_ref_list_list **paths);
PHIGS_C_API void pinq_paths_descs(Pint struct_id, Ppath_order order, Pint depth, Pstore store,
                                  Pint *error_ind, Pelem_ref_list_list **paths);
PHIGS_C_API void pelem_search(Pint struct_id, Pint start_elem, Psearch_dir dir,
                              const Pelem_type_list *incl, const Pelem_type_list *excl,
                              Pint *error_ind, Psearch_status *status, Pint *found_elem);
/** INCREMENTAL SPATIAL SEARCH 3: the next primitive after start_path within dist of ref (WC).
 *  The found path (root first) is copied into found->elem_refs, which holds len entries, from
 *  index start on; found->num_elem_refs is how many were copied and *total the path's length
 *  (0: nothing found). norm / inv may be NULL (no filters). Errors in *error_ind: 203 start
 *  path not in the store, 204 ceiling outside [1, path length], 2201 start outside the found
 *  path, 2202 mclip out of range, -200 a malformed list. */
PHIGS_C_API void pincr_spa_search3(const Ppoint3 *ref, Pfloat dist, const Pelem_ref_list *start_path, Pclip_ind mclip,
                                   Pint ceiling, const Pfilter_list *norm, const Pfilter_list *inv, Pint len,
                                   Pint start, Pint *error_ind, Pelem_ref_list *found, Pint *total);
/** INCREMENTAL SPATIAL SEARCH (2D): the reference point (x, y, 0). */
PHIGS_C_API void pincr_spa_search(const Ppoint *ref, Pfloat dist, const Pelem_ref_list *start_path, Pclip_ind mclip,
                                  Pint ceiling, const Pfilter_list *norm, const Pfilter_list *inv, Pint len,
                                  Pint start, Pint *error_ind, Pelem_ref_list *found, Pint *total);
/** Postings in traversal order; list->postings holds num_elems_appl_list entries. */
PHIGS_C_API void pinq_posted_structs(Pint ws_id, Pint num_elems_appl_list, Pint start_ind,
                                     Pint *error_ind, Pposted_struct_list *list,
                                     Pint *num_elems_impl_list);
PHIGS_C_API void pinq_wss_posted(Pint struct_id, Pint num_elems_appl_list, Pint start_ind,
                                 Pint *error_ind, Pint_list *ws, Pint *num_elems_impl_list);
/** The connection identifier and type: for the path types a string in store ("" for NULL);
 *  for the window type the pointer popen_ws was given. */
PHIGS_C_API void pinq_ws_conn_type(Pint ws_id, Pstore store, Pint *error_ind, void **conn_id, Pint *ws_type);
/** The defined table indices, ascending, by the list convention of pinq_struct_ids. */
PHIGS_C_API void pinq_list_colr_inds(Pint ws_id, Pint num_elems_appl_list, Pint start_ind, Pint *error_ind,
                                     Pint_list *indices, Pint *num_elems_impl_list);
PHIGS_C_API void pinq_list_pat_inds(Pint ws_id, Pint num_elems_appl_list, Pint start_ind, Pint *error_ind,
                                    Pint_list *indices, Pint *num_elems_impl_list);
PHIGS_C_API void pinq_list_view_inds(Pint ws_id, Pint num_elems_appl_list, Pint start_ind, Pint *error_ind,
                                     Pint_list *view_inds, Pint *num_elems_impl_list);
PHIGS_C_API void pinq_open_wss(Pint num_elems_appl_list, Pint start_ind, Pint *error_ind,
                               Pint_list *open_ws_ids, Pint *num_elems_impl_list);
/** Requested and current are the same here (changes apply at once): *upd_st is PUPD_NOT_PEND. */
PHIGS_C_API void pinq_ws_tran3(Pint ws_id, Pint *error_ind, Pupd_st *upd_st, Plimit3 *req_win_lim,
                               Plimit3 *cur_win_lim, Plimit3 *req_vp_lim, Plimit3 *cur_vp_lim);
PHIGS_C_API void pinq_ws_tran(Pint ws_id, Pint *error_ind, Pupd_st *upd_st, Plimit *req_win_lim,
                              Plimit *cur_win_lim, Plimit *req_vp_lim, Plimit *cur_vp_lim);
/** 114 for an index below 0, 101 for one that was never set (0 is always defined). */
PHIGS_C_API void pinq_view_rep(Pint ws_id, Pint view_ind, Pint *error_ind, Pupd_st *upd_st,
                               Pview_rep3 *cur_view_rep, Pview_rep3 *req_view_rep);
/** The colour array lives in store. PINQ_SET: 101 for an index never set; 112 below 1. */
PHIGS_C_API void pinq_pat_rep(Pint ws_id, Pint pat_ind, Pinq_type type, Pstore store, Pint *error_ind,
                              Ppat_rep **pat_rep);
/** The filter's name sets live in store. */
PHIGS_C_API void pinq_highl_filter(Pint ws_id, Pstore store, Pint *error_ind, Pfilter **highl_filter);
PHIGS_C_API void pinq_invis_filter(Pint ws_id, Pstore store, Pint *error_ind, Pfilter **invis_filter);
/** PINQ_SET: error 101 for an index that was never defined; PINQ_REALIZED: index 1's colour. */
/** INQUIRE DISPLAY UPDATE STATE: the modes pset_disp_upd_st set; the surface is empty when the
 *  last update drew nothing; the visual state is PVISUAL_ST_DEFER while a change of the picture
 *  waits for pupd_ws or predraw_all_structs (every change does, whatever the modes), CORRECT after. */
PHIGS_C_API void pinq_disp_upd_st(Pint ws_id, Pint *error_ind, Pdefer_mode *def_mode, Pmod_mode *mod_mode,
                                  Pdisp_surf_empty *disp_surf_empty, Pvisual_st *vis_rep);
/** PUPD_PEND while the requested mode waits for an update. */
PHIGS_C_API void pinq_hlhsr_mode(Pint ws_id, Pint *error_ind, Pupd_st *upd_st, Pint *cur_mode, Pint *req_mode);
PHIGS_C_API void pinq_colr_model(Pint ws_id, Pint *error_ind, Pint *colr_model);
PHIGS_C_API void pinq_colr_rep(Pint ws_id, Pint colr_ind, Pinq_type type, Pint *error_ind,
                               Pcolr_rep *colr_rep);

/* ---- Input (ISO 9592 input model: logical devices per workstation, REQUEST / SAMPLE / EVENT,
 * one input queue). The VTK workstation types have device 1 of each class; a vtk-window's mouse
 * and keys drive them (left click: pick and locator, drag: stroke, keys 1-9: choice, text and
 * Return: string, wheel or Up/Down: valuator, Escape: break). Results whose size varies go into
 * the application's memory, as the ISO binding has it: stroke->points holds the stroke buffer
 * size, pick->path_list holds `depth` elements, a string buffer the string buffer size + 1. */
typedef enum PHIGS_ENUM_BASE { PIN_NONE, PIN_LOC, PIN_STROKE, PIN_VAL, PIN_CHOICE, PIN_PICK, PIN_STRING } Pin_class;
typedef enum PHIGS_ENUM_BASE { POP_REQ, POP_SAMPLE, POP_EVENT } Pop_mode;
typedef enum PHIGS_ENUM_BASE { PSWITCH_NO_ECHO, PSWITCH_ECHO } Pecho_switch;
typedef enum PHIGS_ENUM_BASE { PIN_STATUS_NONE, PIN_STATUS_OK, PIN_STATUS_NO_IN } Pin_status;
typedef enum PHIGS_ENUM_BASE { PSIMULT_NO_MORE, PSIMULT_MORE } Pmore_simult_events;
typedef enum PHIGS_ENUM_BASE { PPRI_HIGHER, PPRI_LOWER } Prel_pri;
typedef struct { Pint struct_id; Pint pick_id; Pint elem_pos; } Ppick_path_elem;
typedef struct { Pint depth; Ppick_path_elem *path_list; } Ppick_path;
typedef struct { Pint view_ind; Ppoint position; } Ploc;
typedef struct { Pint view_ind; Ppoint3 position; } Ploc3;
typedef struct { Pint view_ind; Pint num_points; Ppoint *points; } Pstroke;
typedef struct { Pint view_ind; Pint num_points; Ppoint3 *points; } Pstroke3;
typedef struct { Pin_status status; Pint choice; } Pchoice;
typedef struct { Pin_status status; Ppick_path pick_path; } Ppick;
/* Data records: prompt/echo type 1 of each class, the only one available (others warn 253). */
typedef struct { union { struct { Pint unused; } pet_r1; } pets; } Ploc_data;
typedef Ploc_data Ploc_data3;
typedef struct { Pint buffer_size; Pint init_pos; Pfloat x_interval, y_interval, time_interval;
                 union { struct { Pint unused; } pet_r1; } pets; } Pstroke_data;
typedef struct { Pint buffer_size; Pint init_pos; Pfloat x_interval, y_interval, z_interval, time_interval;
                 union { struct { Pint unused; } pet_r1; } pets; } Pstroke_data3;
typedef struct { Pfloat low, high; union { struct { Pint unused; } pet_r1; } pets; } Pval_data;
typedef Pval_data Pval_data3;
typedef struct { union { struct { Pint unused; } pet_r1; } pets; } Pchoice_data;
typedef Pchoice_data Pchoice_data3;
typedef struct { union { struct { Pint unused; } pet_r1; } pets; } Ppick_data;
typedef Ppick_data Ppick_data3;
typedef struct { Pint buffer_size; Pint init_pos; union { struct { Pint unused; } pet_r1; } pets; } Pstring_data;
typedef Pstring_data Pstring_data3;

#define Pfn_set_view_tran_in_pri  (131)
#define Pfn_init_loc3             (132)
#define Pfn_init_loc              (133)
#define Pfn_init_stroke3          (134)
#define Pfn_init_stroke           (135)
#define Pfn_init_val3             (136)
#define Pfn_init_val              (137)
#define Pfn_init_choice3          (138)
#define Pfn_init_choice           (139)
#define Pfn_init_pick3            (140)
#define Pfn_init_pick             (141)
#define Pfn_init_string3          (142)
#define Pfn_init_string           (143)
#define Pfn_set_loc_mode          (144)
#define Pfn_set_stroke_mode       (145)
#define Pfn_set_val_mode          (146)
#define Pfn_set_choice_mode       (147)
#define Pfn_set_pick_mode         (148)
#define Pfn_set_string_mode       (149)
#define Pfn_req_loc3              (150)
#define Pfn_req_loc               (151)
#define Pfn_req_stroke3           (152)
#define Pfn_req_stroke            (153)
#define Pfn_req_val               (154)
#define Pfn_req_choice            (155)
#define Pfn_req_pick              (156)
#define Pfn_req_string            (157)
#define Pfn_sample_loc3           (158)
#define Pfn_sample_loc            (159)
#define Pfn_sample_stroke3        (160)
#define Pfn_sample_stroke         (161)
#define Pfn_sample_val            (162)
#define Pfn_sample_choice         (163)
#define Pfn_sample_pick           (164)
#define Pfn_sample_string         (165)
#define Pfn_await_event           (166)
#define Pfn_flush_events          (167)
#define Pfn_get_loc3              (168)
#define Pfn_get_loc               (169)
#define Pfn_get_stroke3           (170)
#define Pfn_get_stroke            (171)
#define Pfn_get_val               (172)
#define Pfn_get_choice            (173)
#define Pfn_get_pick              (174)
#define Pfn_get_string            (175)

/** SET VIEW TRANSFORMATION INPUT PRIORITY: the order in which the locator and stroke choose the
 *  view whose inverse gives world coordinates (initially view 0 highest, then ascending). */
PHIGS_C_API void pset_view_tran_in_pri(Pint ws_id, Pint view_ind, Pint ref_view_ind, Prel_pri rel_pri);
/** INITIALIZE ...: the device must be in REQUEST mode (251). Echo volumes are in DC, the
 *  display surface being [0, 1] in x, y and z; the 2D forms take z as [0, 1]. */
PHIGS_C_API void pinit_loc3(Pint ws_id, Pint loc_num, Pint init_view_ind, const Ppoint3 *init_loc_pos, Pint pet,
                            const Plimit3 *echo_vol, const Ploc_data3 *loc_data);
PHIGS_C_API void pinit_loc(Pint ws_id, Pint loc_num, Pint init_view_ind, const Ppoint *init_loc_pos, Pint pet,
                           const Plimit *echo_area, const Ploc_data *loc_data);
PHIGS_C_API void pinit_stroke3(Pint ws_id, Pint stroke_num, Pint init_view_ind, const Ppoint_list3 *init_stroke,
                               Pint pet, const Plimit3 *echo_vol, const Pstroke_data3 *stroke_data);
PHIGS_C_API void pinit_stroke(Pint ws_id, Pint stroke_num, Pint init_view_ind, const Ppoint_list *init_stroke,
                              Pint pet, const Plimit *echo_area, const Pstroke_data *stroke_data);
PHIGS_C_API void pinit_val3(Pint ws_id, Pint val_num, Pfloat init_value, Pint pet, const Plimit3 *echo_vol,
                            const Pval_data3 *val_data);
PHIGS_C_API void pinit_val(Pint ws_id, Pint val_num, Pfloat init_value, Pint pet, const Plimit *echo_area,
                           const Pval_data *val_data);
PHIGS_C_API void pinit_choice3(Pint ws_id, Pint choice_num, Pin_status init_status, Pint init_choice, Pint pet,
                               const Plimit3 *echo_vol, const Pchoice_data3 *choice_data);
PHIGS_C_API void pinit_choice(Pint ws_id, Pint choice_num, Pin_status init_status, Pint init_choice, Pint pet,
                              const Plimit *echo_area, const Pchoice_data *choice_data);
PHIGS_C_API void pinit_pick3(Pint ws_id, Pint pick_num, Pin_status init_status, const Ppick_path *init_pick,
                             Pint pet, const Plimit3 *echo_vol, const Ppick_data3 *pick_data, Ppath_order order);
PHIGS_C_API void pinit_pick(Pint ws_id, Pint pick_num, Pin_status init_status, const Ppick_path *init_pick,
                            Pint pet, const Plimit *echo_area, const Ppick_data *pick_data, Ppath_order order);
PHIGS_C_API void pinit_string3(Pint ws_id, Pint string_num, const char *init_string, Pint pet,
                               const Plimit3 *echo_vol, const Pstring_data3 *string_data);
PHIGS_C_API void pinit_string(Pint ws_id, Pint string_num, const char *init_string, Pint pet,
                              const Plimit *echo_area, const Pstring_data *string_data);
PHIGS_C_API void pset_loc_mode(Pint ws_id, Pint loc_num, Pop_mode op_mode, Pecho_switch echo_switch);
PHIGS_C_API void pset_stroke_mode(Pint ws_id, Pint stroke_num, Pop_mode op_mode, Pecho_switch echo_switch);
PHIGS_C_API void pset_val_mode(Pint ws_id, Pint val_num, Pop_mode op_mode, Pecho_switch echo_switch);
PHIGS_C_API void pset_choice_mode(Pint ws_id, Pint choice_num, Pop_mode op_mode, Pecho_switch echo_switch);
PHIGS_C_API void pset_pick_mode(Pint ws_id, Pint pick_num, Pop_mode op_mode, Pecho_switch echo_switch);
PHIGS_C_API void pset_string_mode(Pint ws_id, Pint string_num, Pop_mode op_mode, Pecho_switch echo_switch);
/** REQUEST ...: waits until the operator triggers the device (PIN_STATUS_OK; pick and choice:
 *  the measure's OK or NONE) or breaks (PIN_STATUS_NO_IN: Escape, closing the window; a
 *  workstation without an operator, such as vtk-offscreen, breaks at once). */
PHIGS_C_API void preq_loc3(Pint ws_id, Pint loc_num, Pin_status *in_status, Pint *view_ind, Ppoint3 *loc_pos);
PHIGS_C_API void preq_loc(Pint ws_id, Pint loc_num, Pin_status *in_status, Pint *view_ind, Ppoint *loc_pos);
PHIGS_C_API void preq_stroke3(Pint ws_id, Pint stroke_num, Pin_status *in_status, Pint *view_ind, Ppoint_list3 *stroke);
PHIGS_C_API void preq_stroke(Pint ws_id, Pint stroke_num, Pin_status *in_status, Pint *view_ind, Ppoint_list *stroke);
PHIGS_C_API void preq_val(Pint ws_id, Pint val_num, Pin_status *in_status, Pfloat *value);
PHIGS_C_API void preq_choice(Pint ws_id, Pint choice_num, Pin_status *in_status, Pint *choice);
/** The path in the device's order, cut to `depth` elements (pick->depth says how many). */
PHIGS_C_API void preq_pick(Pint ws_id, Pint pick_num, Pint depth, Pin_status *in_status, Ppick_path *pick);
PHIGS_C_API void preq_string(Pint ws_id, Pint string_num, Pin_status *in_status, char *string);
/** SAMPLE ...: the device must be in SAMPLE mode (252). */
PHIGS_C_API void psample_loc3(Pint ws_id, Pint loc_num, Pint *view_ind, Ppoint3 *loc_pos);
PHIGS_C_API void psample_loc(Pint ws_id, Pint loc_num, Pint *view_ind, Ppoint *loc_pos);
PHIGS_C_API void psample_stroke3(Pint ws_id, Pint stroke_num, Pint *view_ind, Ppoint_list3 *stroke);
PHIGS_C_API void psample_stroke(Pint ws_id, Pint stroke_num, Pint *view_ind, Ppoint_list *stroke);
PHIGS_C_API void psample_val(Pint ws_id, Pint val_num, Pfloat *value);
PHIGS_C_API void psample_choice(Pint ws_id, Pint choice_num, Pin_status *choice_in_status, Pint *choice);
PHIGS_C_API void psample_pick(Pint ws_id, Pint pick_num, Pint depth, Pin_status *pick_in_status, Ppick_path *pick);
PHIGS_C_API void psample_string(Pint ws_id, Pint string_num, char *string);
/** AWAIT EVENT: *in_class PIN_NONE when nothing came within `timeout` seconds. */
PHIGS_C_API void pawait_event(Pfloat timeout, Pint *ws_id, Pin_class *in_class, Pint *in_num);
PHIGS_C_API void pflush_events(Pint ws_id, Pin_class in_class, Pint in_num);
/** GET ...: the current event report; 259 if it is of another class. */
PHIGS_C_API void pget_loc3(Pint *view_ind, Ppoint3 *loc_pos);
PHIGS_C_API void pget_loc(Pint *view_ind, Ppoint *loc_pos);
PHIGS_C_API void pget_stroke3(Pint *view_ind, Ppoint_list3 *stroke);
PHIGS_C_API void pget_stroke(Pint *view_ind, Ppoint_list *stroke);
PHIGS_C_API void pget_val(Pfloat *value);
PHIGS_C_API void pget_choice(Pin_status *in_status, Pint *choice);
PHIGS_C_API void pget_pick(Pint depth, Pin_status *in_status, Ppick_path *pick);
PHIGS_C_API void pget_string(char *string);
/** INQUIRE INPUT QUEUE OVERFLOW: 257 none since the last inquiry, 258 its workstation closed. */
PHIGS_C_API void pinq_in_overf(Pint *error_ind, Pint *ws_id, Pin_class *in_class, Pint *in_num);
/** PSIMULT_MORE while the queue's next report came from the operator action that queued the
 *  current event report (a click a pick and a locator in EVENT mode both take); 3. */
PHIGS_C_API void pinq_more_simult_events(Pint *error_ind, Pmore_simult_events *simult_events);

/** INQUIRE ... DEVICE STATE: 2202 for another inquiry type, 2203 for a store pcreate_store did
 *  not make, 3/54 for the workstation, 61 without input devices, 250 for another device number.
 *  The lists, strings and data records live in `store` until its next use; NULL outputs are
 *  skipped. PINQ_SET and PINQ_REALIZED give the same state (the prompt/echo type kept is the
 *  one realized, 1). The pick filter is the workstation's (pset_pick_filter). The stroke's
 *  editing position is after its initial points and its intervals are 0 (each position the
 *  operator gives is a point); the string's is 1 (the operator's text replaces it). */
PHIGS_C_API void pinq_loc_st3(Pint ws_id, Pint loc_num, Pinq_type type, Pstore store, Pint *error_ind,
                              Pop_mode *op_mode, Pecho_switch *echo_switch, Pint *init_view_ind,
                              Ppoint3 *init_loc_pos, Pint *prompt_echo, Plimit3 *echo_vol, Ploc_data3 **loc_data);
PHIGS_C_API void pinq_loc_st(Pint ws_id, Pint loc_num, Pinq_type type, Pstore store, Pint *error_ind,
                             Pop_mode *op_mode, Pecho_switch *echo_switch, Pint *init_view_ind,
                             Ppoint *init_loc_pos, Pint *prompt_echo, Plimit *echo_area, Ploc_data **loc_data);
PHIGS_C_API void pinq_stroke_st3(Pint ws_id, Pint stroke_num, Pinq_type type, Pstore store, Pint *error_ind,
                                 Pop_mode *op_mode, Pecho_switch *echo_switch, Pint *init_view_ind,
                                 Ppoint_list3 **init_stroke, Pint *prompt_echo, Plimit3 *echo_vol,
                                 Pstroke_data3 **stroke_data);
PHIGS_C_API void pinq_stroke_st(Pint ws_id, Pint stroke_num, Pinq_type type, Pstore store, Pint *error_ind,
                                Pop_mode *op_mode, Pecho_switch *echo_switch, Pint *init_view_ind,
                                Ppoint_list **init_stroke, Pint *prompt_echo, Plimit *echo_area,
                                Pstroke_data **stroke_data);
PHIGS_C_API void pinq_val_st3(Pint ws_id, Pint val_num, Pstore store, Pint *error_ind, Pop_mode *op_mode,
                              Pecho_switch *echo_switch, Pfloat *init_value, Pint *prompt_echo, Plimit3 *echo_vol,
                              Pval_data3 **val_data);
PHIGS_C_API void pinq_val_st(Pint ws_id, Pint val_num, Pstore store, Pint *error_ind, Pop_mode *op_mode,
                             Pecho_switch *echo_switch, Pfloat *init_value, Pint *prompt_echo, Plimit *echo_area,
                             Pval_data **val_data);
PHIGS_C_API void pinq_choice_st3(Pint ws_id, Pint choice_num, Pstore store, Pint *error_ind, Pop_mode *op_mode,
                                 Pecho_switch *echo_switch, Pin_status *init_status, Pint *init_choice,
                                 Pint *prompt_echo, Plimit3 *echo_vol, Pchoice_data3 **choice_data);
PHIGS_C_API void pinq_choice_st(Pint ws_id, Pint choice_num, Pstore store, Pint *error_ind, Pop_mode *op_mode,
                                Pecho_switch *echo_switch, Pin_status *init_status, Pint *init_choice,
                                Pint *prompt_echo, Plimit *echo_area, Pchoice_data **choice_data);
PHIGS_C_API void pinq_pick_st3(Pint ws_id, Pint pick_num, Pinq_type type, Pstore store, Pint *error_ind,
                               Pop_mode *op_mode, Pecho_switch *echo_switch, Pfilter **pick_filter,
                               Pin_status *init_status, Ppick_path **init_pick, Pint *prompt_echo,
                               Plimit3 *echo_vol, Ppick_data3 **pick_data, Ppath_order *path_order);
PHIGS_C_API void pinq_pick_st(Pint ws_id, Pint pick_num, Pinq_type type, Pstore store, Pint *error_ind,
                              Pop_mode *op_mode, Pecho_switch *echo_switch, Pfilter **pick_filter,
                              Pin_status *init_status, Ppick_path **init_pick, Pint *prompt_echo,
                              Plimit *echo_area, Ppick_data **pick_data, Ppath_order *path_order);
PHIGS_C_API void pinq_string_st3(Pint ws_id, Pint string_num, Pstore store, Pint *error_ind, Pop_mode *op_mode,
                                 Pecho_switch *echo_switch, char **init_string, Pint *prompt_echo,
                                 Plimit3 *echo_vol, Pstring_data3 **string_data);
PHIGS_C_API void pinq_string_st(Pint ws_id, Pint string_num, Pstore store, Pint *error_ind, Pop_mode *op_mode,
                                Pecho_switch *echo_switch, char **init_string, Pint *prompt_echo,
                                Plimit *echo_area, Pstring_data **string_data);

/* ---- Workstation description table (the workstation type's, from the PHIGS_WS_TYPE_* values;
 * errors in *error_ind: 2, 52 for a type this build does not have, 59 / 57 / 62 / 61 where the
 * type's category lacks the entry). The VTK types are OUTIN, RASTER; the trace type is OUTPUT,
 * OTHER. */
typedef enum PHIGS_ENUM_BASE { PCAT_OUT, PCAT_IN, PCAT_OUTIN, PCAT_MO, PCAT_MI } Pws_cat;
typedef enum PHIGS_ENUM_BASE { PCLASS_VEC, PCLASS_RASTER, PCLASS_OTHER } Pws_class;
typedef enum PHIGS_ENUM_BASE { PDC_METRES, PDC_OTHER } Pdc_units;
typedef enum PHIGS_ENUM_BASE { PDYN_IRG, PDYN_IMM, PDYN_CBS } Pdyn_mod;
typedef enum PHIGS_ENUM_BASE { PAVAIL_MONOCHR, PAVAIL_COLR } Pcolr_avail;
#define PCS_ASCII (0)
typedef struct { Pfloat size_x, size_y, size_z; } Pfloat_size3;
typedef struct { Pint size_x, size_y, size_z; } Pint_size3;
/** Device coordinates are the display surface normalised to [0, 1] (PDC_OTHER, size 1 x 1 x 1);
 *  the raster is its pixels (z 0: depth has no raster units). */
typedef struct { Pdc_units dc_units; Pfloat_size size_dc; Pint_size size_raster; } Pdisp_space_size;
typedef struct { Pdc_units dc_units; Pfloat_size3 size_dc; Pint_size3 size_raster; } Pdisp_space_size3;
/** The most entries each table takes (one more is error 103, views 150). */
typedef struct {
  Pint line_bundles, mark_bundles, text_bundles, int_bundles, edge_bundles, pat_reps, colr_reps, view_reps;
} Pws_st_tables;
typedef struct {
  Pdyn_mod line_bundle, marker_bundle, text_bundle, int_bundle, edge_bundle, pat_rep, colr_rep, view_rep,
      ws_tran, highl_filter, invis_filter, hlhsr_mode;
} Pdyns_ws_attrs;
typedef struct { Pdyn_mod content, post, unpost, del, ref; } Pdyns_structs;
/** num_colrs 0: a continuous range; prim_colrs: the sRGB primaries (CIE x, y and luminance). */
typedef struct { Pint num_colrs; Pcolr_avail colr_avail; Pint num_pred_inds; Pcieluv prim_colrs[3]; } Pcolr_facs;
typedef struct { Pint loc, stroke, val, choice, pick, string; } Pnum_in;
/** The types drawn (types.ints is the application's, by the list convention), the widths in DC
 *  (num_widths 0: a continuous range; a scale factor s draws clamp(s * nom_width, min_width,
 *  max_width)), and the number of predefined bundles. */
typedef struct {
  Pint_list types;
  Pint num_widths;
  Pfloat nom_width, min_width, max_width;
  Pint num_pred_inds;
} Pline_facs;
typedef Pline_facs Pedge_facs;
typedef struct {
  Pint_list types;
  Pint num_sizes;
  Pfloat nom_size, min_size, max_size;
  Pint num_pred_inds;
} Pmarker_facs;
typedef struct { Pint font; Ptext_prec prec; } Ptext_font_prec;
/** font_precs is the application's array, by the list convention (num_font_precs copied). */
typedef struct {
  Pint num_font_precs;
  Ptext_font_prec *font_precs;
  Pint num_char_hts;
  Pfloat min_char_ht, max_char_ht;
  Pint num_char_expans;
  Pfloat min_char_expan, max_char_expan;
  Pint num_pred_inds;
} Ptext_facs;
/** hatch_styles.ints is the application's, by the list convention. */
typedef struct {
  Pint num_int_styles;
  Pint_style int_styles[5];
  Pint_list hatch_styles;
  Pint num_pred_inds;
} Pint_facs;

/** The PHIGS_WS_TYPE_* values this build has, by the list convention of pinq_struct_ids. */
PHIGS_C_API void pinq_list_avail_ws_types(Pint num_elems_appl_list, Pint start_ind, Pint *error_ind,
                                          Pint_list *ws_types, Pint *num_elems_impl_list);
/** char_sets by the list convention (PCS_ASCII); the filter list lengths are those of incremental
 *  spatial search, which this library does not have (0). */
PHIGS_C_API void pinq_phigs_facs(Pint num_elems_appl_list, Pint start_ind, Pint *error_ind, Pint *max_open_ws,
                                 Pint *max_open_ar, Pint *num_avail_names, Pint_list *char_sets,
                                 Pint *num_elems_impl_list, Pint *max_norm_filt, Pint *max_inv_filt);
PHIGS_C_API void pinq_ws_cat(Pint ws_type, Pint *error_ind, Pws_cat *ws_cat);
PHIGS_C_API void pinq_ws_class(Pint ws_type, Pint *error_ind, Pws_class *ws_class);
PHIGS_C_API void pinq_disp_space_size3(Pint ws_type, Pint *error_ind, Pdisp_space_size3 *size);
PHIGS_C_API void pinq_disp_space_size(Pint ws_type, Pint *error_ind, Pdisp_space_size *size);
/** 0: a continuous range (POST STRUCTURE's priorities in [0, 1] are all told apart). */
PHIGS_C_API void pinq_num_disp_pris(Pint ws_type, Pint *error_ind, Pint *num_pris);
PHIGS_C_API void pinq_ws_st_table(Pint ws_type, Pint *error_ind, Pws_st_tables *lengths);
PHIGS_C_API void pinq_dyns_ws_attrs(Pint ws_type, Pint *error_ind, Pdyns_ws_attrs *dyns);
PHIGS_C_API void pinq_dyns_structs(Pint ws_type, Pint *error_ind, Pdyns_structs *dyns);
PHIGS_C_API void pinq_def_disp_upd_st(Pint ws_type, Pint *error_ind, Pdefer_mode *def_mode, Pmod_mode *mod_mode);
/** The number of predefined views (indices 0 to num - 1). */
PHIGS_C_API void pinq_view_facs(Pint ws_type, Pint *error_ind, Pint *num_pred_views);
/** 114 for an index < 0, 101 for one that is not predefined. */
PHIGS_C_API void pinq_pred_view_rep(Pint ws_type, Pint view_ind, Pint *error_ind, Pview_rep3 *view_rep);
PHIGS_C_API void pinq_colr_facs(Pint ws_type, Pint *error_ind, Pcolr_facs *colr_facs);
/** In RGB (rgb); 113 for an index < 0, 102 for one that is not predefined. */
PHIGS_C_API void pinq_pred_colr_rep(Pint ws_type, Pint colr_ind, Pint *error_ind, Pcolr_rep *colr_rep);
/** The number of predefined patterns (indices 1 to num). */
PHIGS_C_API void pinq_pat_facs(Pint ws_type, Pint *error_ind, Pint *num_pred_inds);
/** *pat_rep points into store; 112 for an index < 1, 102 for one that is not predefined. */
PHIGS_C_API void pinq_pred_pat_rep(Pint ws_type, Pint pat_ind, Pstore store, Pint *error_ind, Ppat_rep **pat_rep);
/** The annotation styles by the list convention; num_char_hts 0: a continuous range. */
PHIGS_C_API void pinq_anno_facs(Pint ws_type, Pint num_elems_appl_list, Pint start_ind, Pint *error_ind,
                                Pint_list *styles, Pint *num_elems_impl_list, Pint *num_char_hts,
                                Pfloat *min_char_ht, Pfloat *max_char_ht);
PHIGS_C_API void pinq_num_avail_in(Pint ws_type, Pint *error_ind, Pnum_in *num_in);
/** The attribute sets a GDP uses (pinq_gdp3: num_attrs of them in attrs). */
typedef enum PHIGS_ENUM_BASE { PATTR_LINE, PATTR_MARKER, PATTR_TEXT, PATTR_INT, PATTR_EDGE } Pattrs;
typedef enum PHIGS_ENUM_BASE { PWS_INDEP, PWS_DEP } Pws_dep_ind;
typedef struct { Pint gse_id; Pws_dep_ind ind; } Pgse_id_dep;
typedef struct { Pint num_id_facs; Pgse_id_dep *id_facs; } Pgse_id_dep_list;
/** The GDP identifiers the type draws (the VTK types: every PGDP_...; the trace type: none), by the
 *  list convention; pinq_list_avail_gdp gives the same list (2D points are 3D ones at z = 0). */
PHIGS_C_API void pinq_list_avail_gdp3(Pint ws_type, Pint num_elems_appl_list, Pint start_ind, Pint *error_ind,
                                      Pint_list *gdps, Pint *num_elems_impl_list);
PHIGS_C_API void pinq_list_avail_gdp(Pint ws_type, Pint num_elems_appl_list, Pint start_ind, Pint *error_ind,
                                     Pint_list *gdps, Pint *num_elems_impl_list);
/** The attribute sets GDP gdp uses: PATTR_LINE for the arcs, PATTR_INT and PATTR_EDGE for the
 *  areas; 64 if the type does not draw it. */
PHIGS_C_API void pinq_gdp3(Pint ws_type, Pint gdp, Pint *error_ind, Pint *num_attrs, Pattrs attrs[5]);
PHIGS_C_API void pinq_gdp(Pint ws_type, Pint gdp, Pint *error_ind, Pint *num_attrs, Pattrs attrs[5]);
/** The GSEs a type has: none is registered (an empty list; 52 for an unknown type). */
PHIGS_C_API void pinq_list_avail_gse(Pint ws_type, Pint num_elems_appl_list, Pint start_ind, Pint *error_ind,
                                     Pint_list *gses, Pint *num_elems_impl_list);
/** The registered GSEs and whether each depends on the workstation: none (an empty list); the
 *  list's total in num_elems_impl_list, the entries from start_ind up to num_elems_appl_list. */
PHIGS_C_API void pinq_gse_facs(Pint num_elems_appl_list, Pint start_ind, Pint *error_ind, Pgse_id_dep_list *gses,
                               Pint *num_elems_impl_list);
/** The colour models (PMODEL_...) by the list convention, and the one a workstation opens with. */
PHIGS_C_API void pinq_colr_model_facs(Pint ws_type, Pint num_elems_appl_list, Pint start_ind, Pint *error_ind,
                                      Pint_list *models, Pint *num_elems_impl_list, Pint *def_model);
/** The HLHSR identifiers and modes, each by the list convention (the same start and length). */
PHIGS_C_API void pinq_hlhsr_facs(Pint ws_type, Pint num_elems_appl_list, Pint start_ind, Pint *error_ind,
                                 Pint_list *hlhsr_ids, Pint *num_elems_impl_ids, Pint_list *hlhsr_modes,
                                 Pint *num_elems_impl_modes);
/** INQUIRE TEXT EXTENT: the extent rectangle and concatenation offset of str in text local
 *  coordinates as the type draws it (52, 59, 62; 106 a font the type lacks; 2202 an enumeration
 *  out of range; -103 a type without font metrics, the trace type). NULL or "": all zero. */
PHIGS_C_API void pinq_text_extent(Pint ws_type, Pint font, Pfloat char_expan, Pfloat char_space, Pfloat char_ht,
                                  Ptext_path text_path, Phor_text_align hor_text_align,
                                  Pvert_text_align vert_text_align, const char *str, Pint *error_ind, Prect *rect,
                                  Ppoint *offset);
/** INQUIRE POLYLINE / POLYMARKER / TEXT / INTERIOR / EDGE FACILITIES (52, 59, 62; 2201 by the
 *  list convention) and INQUIRE PREDEFINED ... REPRESENTATION (100 for an index < 1, 102 for one
 *  that is not predefined): what a workstation of the type draws and opens with. */
PHIGS_C_API void pinq_line_facs(Pint ws_type, Pint num_elems_appl_list, Pint start_ind, Pint *error_ind,
                                Pline_facs *line_facs, Pint *num_elems_impl_list);
PHIGS_C_API void pinq_pred_line_rep(Pint ws_type, Pint line_ind, Pint *error_ind, Pline_bundle *line_rep);
PHIGS_C_API void pinq_marker_facs(Pint ws_type, Pint num_elems_appl_list, Pint start_ind, Pint *error_ind,
                                  Pmarker_facs *marker_facs, Pint *num_elems_impl_list);
PHIGS_C_API void pinq_pred_marker_rep(Pint ws_type, Pint marker_ind, Pint *error_ind, Pmarker_bundle *marker_rep);
PHIGS_C_API void pinq_text_facs(Pint ws_type, Pint num_elems_appl_list, Pint start_ind, Pint *error_ind,
                                Ptext_facs *text_facs, Pint *num_elems_impl_list);
PHIGS_C_API void pinq_pred_text_rep(Pint ws_type, Pint text_ind, Pint *error_ind, Ptext_bundle *text_rep);
PHIGS_C_API void pinq_int_facs(Pint ws_type, Pint num_elems_appl_list, Pint start_ind, Pint *error_ind,
                               Pint_facs *int_facs, Pint *num_elems_impl_list);
PHIGS_C_API void pinq_pred_int_rep(Pint ws_type, Pint int_ind, Pint *error_ind, Pint_bundle *int_rep);
PHIGS_C_API void pinq_edge_facs(Pint ws_type, Pint num_elems_appl_list, Pint start_ind, Pint *error_ind,
                                Pedge_facs *edge_facs, Pint *num_elems_impl_list);
PHIGS_C_API void pinq_pred_edge_rep(Pint ws_type, Pint edge_ind, Pint *error_ind, Pedge_bundle *edge_rep);

/** INQUIRE DEFAULT ... DEVICE DATA (3): the state a device of the type starts in (52, 61 for a
 *  type without input, 250 for a device it does not have, 2203 for a bad store). *pets (the
 *  prompt/echo types: 1) and *..._data point into store. The stroke and string buffers take any
 *  size from 1 up (max_buf_size is INT_MAX); a choice device has 9 alternatives. */
PHIGS_C_API void pinq_def_loc_data3(Pint ws_type, Pint loc_num, Pstore store, Pint *error_ind, Ppoint3 *loc_pos,
                                    Pint_list **pets, Plimit3 *echo_vol, Ploc_data3 **loc_data);
PHIGS_C_API void pinq_def_loc_data(Pint ws_type, Pint loc_num, Pstore store, Pint *error_ind, Ppoint *loc_pos,
                                   Pint_list **pets, Plimit *echo_area, Ploc_data **loc_data);
PHIGS_C_API void pinq_def_stroke_data3(Pint ws_type, Pint stroke_num, Pstore store, Pint *error_ind, Pint *max_buf_size,
                                       Pint_list **pets, Plimit3 *echo_vol, Pstroke_data3 **stroke_data);
PHIGS_C_API void pinq_def_stroke_data(Pint ws_type, Pint stroke_num, Pstore store, Pint *error_ind, Pint *max_buf_size,
                                      Pint_list **pets, Plimit *echo_area, Pstroke_data **stroke_data);
PHIGS_C_API void pinq_def_val_data3(Pint ws_type, Pint val_num, Pstore store, Pint *error_ind, Pfloat *def_value,
                                    Pint_list **pets, Plimit3 *echo_vol, Pval_data3 **val_data);
PHIGS_C_API void pinq_def_val_data(Pint ws_type, Pint val_num, Pstore store, Pint *error_ind, Pfloat *def_value,
                                   Pint_list **pets, Plimit *echo_area, Pval_data **val_data);
PHIGS_C_API void pinq_def_choice_data3(Pint ws_type, Pint choice_num, Pstore store, Pint *error_ind, Pint *max_choices,
                                       Pint_list **pets, Plimit3 *echo_vol, Pchoice_data3 **choice_data);
PHIGS_C_API void pinq_def_choice_data(Pint ws_type, Pint choice_num, Pstore store, Pint *error_ind, Pint *max_choices,
                                      Pint_list **pets, Plimit *echo_area, Pchoice_data **choice_data);
PHIGS_C_API void pinq_def_pick_data3(Pint ws_type, Pint pick_num, Pstore store, Pint *error_ind, Pint_list **pets,
                                     Plimit3 *echo_vol, Ppick_data3 **pick_data);
PHIGS_C_API void pinq_def_pick_data(Pint ws_type, Pint pick_num, Pstore store, Pint *error_ind, Pint_list **pets,
                                    Plimit *echo_area, Ppick_data **pick_data);
PHIGS_C_API void pinq_def_string_data3(Pint ws_type, Pint string_num, Pstore store, Pint *error_ind,
                                       Pint *max_buf_size, Pint_list **pets, Plimit3 *echo_vol,
                                       Pstring_data3 **string_data);
PHIGS_C_API void pinq_def_string_data(Pint ws_type, Pint string_num, Pstore store, Pint *error_ind,
                                      Pint *max_buf_size, Pint_list **pets, Plimit *echo_area,
                                      Pstring_data **string_data);

#ifdef __cplusplus
}
#endif

#endif /* PHIGS_PHIGS_H */
