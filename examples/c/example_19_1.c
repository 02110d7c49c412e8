/*
 * Textbook example 19.1 as a legacy C program: structures 4, 6 and 7 set local and global
 * transformations and execute each other (4 -> 6, 4 -> 7 -> 10). The network and matrices are
 * those of structures/example_19_1_numeric.phs; a trace workstation prints L, G and C = G.L
 * at every traversal step, which the test compares with `phigs trace` of that program.
 *
 *   cc -std=c99 example_19_1.c $(pkg-config --cflags --libs phigs) && ./a.out
 */
#include <phigs.h>
#include <stdio.h>

#define DEG(a) ((Pfloat)((a) * 3.14159265358979323846 / 180.0))

static Ppoint3 pt(Pfloat x, Pfloat y, Pfloat z) { Ppoint3 p; p.x = x; p.y = y; p.z = z; return p; }
static Pvec3 vec(Pfloat x, Pfloat y, Pfloat z) { Pvec3 v; v.delta_x = x; v.delta_y = y; v.delta_z = z; return v; }

/* TRANSLATE 3 (t) * SCALE 3 (s) */
static void translate_scale(Pvec3 t, Pvec3 s, Pmatrix3 out)
{
    Pint err;
    Pmatrix3 mt, ms;
    ptranslate3(&t, &err, mt);
    pscale3(&s, &err, ms);
    pcompose_matrix3(mt, ms, &err, out);
}

static void colour(Pint ws, Pint index, Pfloat r, Pfloat g, Pfloat b)
{
    Pcolr_rep rep;
    rep.rgb.red = r; rep.rgb.green = g; rep.rgb.blue = b;
    pset_colr_rep(ws, index, &rep);
}

int main(void)
{
    Pint err;
    Pmatrix3 L41, G41, L42, L61, G61, L71, L72;
    Pvec3 shift;
    Ppoint3 fixed;
    Pvec3 zero, scale;
    Ppoint3 square[5], axis[2], area[4], markers[3];
    Ppoint_list3 list;
    Ppoint3 text_pos;
    Pvec3 text_dir[2];

    translate_scale(vec(0.5f, 0.5f, 0.5f), vec(0.35f, 0.35f, 0.35f), L41);
    shift = vec(0.02f, 0.02f, 0); ptranslate3(&shift, &err, G41);
    fixed = pt(0.5f, 0.5f, 0.5f); zero = vec(0, 0, 0); scale = vec(0.9f, 0.9f, 0.9f);
    pbuild_tran_matrix3(&fixed, &zero, 0, 0, DEG(15), &scale, &err, L42);
    protate_z(DEG(45), &err, L61);
    translate_scale(vec(0.15f, 0.15f, 0.5f), vec(0.1f, 0.1f, 0.1f), G61);
    scale = vec(0.5f, 0.5f, 0.5f); pscale3(&scale, &err, L71);
    shift = vec(0.4f, 0.4f, 0); ptranslate3(&shift, &err, L72);

    popen_phigs(PDEF_ERR_FILE, PDEF_MEM_SIZE);
    popen_ws(1, NULL, PHIGS_WS_TYPE_TRACE);  /* NULL: the table goes to stdout */
    colour(1, 2, 0.9f, 0.2f, 0.2f);
    colour(1, 3, 0.2f, 0.8f, 0.3f);
    colour(1, 4, 0.25f, 0.45f, 0.95f);
    colour(1, 5, 0.85f, 0.65f, 0.05f);

    popen_struct(4);
    pset_local_tran3(L41, PTYPE_REPLACE);
    pset_global_tran3(G41);
    pset_line_colr_ind(2);
    square[0] = pt(-1, -1, 0); square[1] = pt(1, -1, 0); square[2] = pt(1, 1, 0);
    square[3] = pt(-1, 1, 0); square[4] = pt(-1, -1, 0);
    list.num_points = 5; list.points = square;
    ppolyline3(&list);
    pexec_struct(6);
    pset_local_tran3(L42, PTYPE_POSTCONCAT);
    pset_line_colr_ind(3);
    axis[0] = pt(-1, 0, 0); axis[1] = pt(1, 0, 0);
    list.num_points = 2; list.points = axis;
    ppolyline3(&list);
    pexec_struct(7);
    pclose_struct();

    popen_struct(6);
    pset_local_tran3(L61, PTYPE_REPLACE);
    pset_global_tran3(G61);
    pset_int_style(PSTYLE_SOLID);
    pset_int_colr_ind(4);
    area[0] = pt(-0.5f, -0.5f, 0); area[1] = pt(0.5f, -0.5f, 0);
    area[2] = pt(0.5f, 0.5f, 0); area[3] = pt(-0.5f, 0.5f, 0);
    list.num_points = 4; list.points = area;
    pfill_area3(&list);
    pclose_struct();

    popen_struct(7);
    pset_local_tran3(L71, PTYPE_REPLACE);
    pset_local_tran3(L72, PTYPE_PRECONCAT);
    pset_text_colr_ind(5);
    pset_char_ht(0.2f);
    text_pos = pt(-0.4f, 0.3f, 0);
    text_dir[0] = vec(1, 0, 0); text_dir[1] = vec(0, 1, 0);
    ptext3(&text_pos, text_dir, "19.1");
    pexec_struct(10);
    pclose_struct();

    popen_struct(10);
    pset_marker_type(PMARKER_PLUS);
    pset_marker_colr_ind(5);
    markers[0] = pt(0, 0, 0); markers[1] = pt(0.3f, 0, 0); markers[2] = pt(0, 0.3f, 0);
    list.num_points = 3; list.points = markers;
    ppolymarker3(&list);
    pclose_struct();

    ppost_struct(1, 4, 0.5f);
    pupd_ws(1, PFLAG_PERFORM);
    pclose_ws(1);
    pclose_phigs();
    return 0;
}
