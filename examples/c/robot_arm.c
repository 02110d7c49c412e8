/*
 * The robot arm of structures/robot_arm.phs as a legacy C program: base -> shoulder -> upper
 * link -> elbow -> forearm -> wrist -> gripper with two instances of one finger. The shoulder is
 * animated by replacing the element after LABEL 10 (edit mode REPLACE) and updating the
 * offscreen workstation, which writes the PNG named on the command line at each update and at
 * close. The test compares the last picture with `phigs render structures/robot_arm.phs`.
 *
 *   cc -std=c99 robot_arm.c $(pkg-config --cflags --libs phigs) && ./a.out arm.png
 */
#include <phigs.h>
#include <stdio.h>

#define DEG(a) ((Pfloat)((a) * 3.14159265358979323846 / 180.0))

static Ppoint3 pt(Pfloat x, Pfloat y, Pfloat z) { Ppoint3 p; p.x = x; p.y = y; p.z = z; return p; }
static Pvec3 vec(Pfloat x, Pfloat y, Pfloat z) { Pvec3 v; v.delta_x = x; v.delta_y = y; v.delta_z = z; return v; }

static void translate(Pfloat x, Pfloat y, Pfloat z, Pmatrix3 out)
{
    Pint err;
    Pvec3 v = vec(x, y, z);
    ptranslate3(&v, &err, out);
}

static void line(Ppoint3 a, Ppoint3 b)
{
    Ppoint3 points[2];
    Ppoint_list3 list;
    points[0] = a; points[1] = b;
    list.num_points = 2; list.points = points;
    ppolyline3(&list);
}

static void marker_at_origin(void)
{
    Ppoint3 origin = {0, 0, 0};
    Ppoint_list3 list;
    list.num_points = 1; list.points = &origin;
    ppolymarker3(&list);
}

static void colour(Pint ws, Pint index, Pfloat r, Pfloat g, Pfloat b)
{
    Pcolr_rep rep;
    rep.rgb.red = r; rep.rgb.green = g; rep.rgb.blue = b;
    pset_colr_rep(ws, index, &rep);
}

int main(int argc, char **argv)
{
    Pint err, angle;
    Pmatrix3 base, shoulder, upper, elbow, rz, rx, forearm, wrist, finger_l, finger_r, t, s, identity;
    Ppoint3 plate[4], finger[3], text_pos;
    Pvec3 text_dir[2], mirror;
    Ppoint_list3 list;

    if (argc < 2) {
        fprintf(stderr, "usage: %s picture.png\n", argv[0]);
        return 2;
    }
    translate(0.5f, 0.1f, 0.5f, base);
    protate_z(DEG(20), &err, shoulder);
    translate(0, 0.35f, 0, upper);
    protate_z(DEG(-50), &err, rz);
    protate_x(DEG(10), &err, rx);
    pcompose_matrix3(rz, rx, &err, elbow);
    translate(0, 0.3f, 0, forearm);
    protate_z(DEG(-20), &err, wrist);
    translate(-0.04f, 0.06f, 0, finger_l);
    translate(0.04f, 0.06f, 0, t);
    mirror = vec(-1, 1, 1);
    pscale3(&mirror, &err, s);
    pcompose_matrix3(t, s, &err, finger_r);
    translate(0, 0, 0, identity);

    popen_phigs(NULL, PDEF_MEM_SIZE);
    popen_ws(1, argv[1], PHIGS_WS_TYPE_OFFSCREEN);
    pset_hlhsr_mode(1, PHIGS_HLHSR_MODE_ZBUFF);  /* by depth from the first update */
    colour(1, 2, 0.95f, 0.6f, 0.1f);
    colour(1, 3, 0.3f, 0.3f, 0.35f);
    colour(1, 4, 0.2f, 0.7f, 0.9f);

    popen_struct(1);
    pset_hlhsr_id(PHIGS_HLHSR_ID_ON);  /* everything below takes part in the z-buffer */
    pset_local_tran3(base, PTYPE_REPLACE);
    pset_int_style(PSTYLE_SOLID);
    pset_int_colr_ind(3);
    plate[0] = pt(-0.15f, -0.05f, 0); plate[1] = pt(0.15f, -0.05f, 0);
    plate[2] = pt(0.1f, 0.05f, 0); plate[3] = pt(-0.1f, 0.05f, 0);
    list.num_points = 4; list.points = plate;
    pfill_area3(&list);
    plabel(10);
    pset_local_tran3(shoulder, PTYPE_PRECONCAT);
    pexec_struct(2);
    pclose_struct();

    popen_struct(2);  /* upper link with the elbow and forearm */
    pset_line_colr_ind(2);
    pset_linewidth(5);
    line(pt(0, 0, 0), pt(0, 0.35f, 0));
    pset_marker_type(PMARKER_CIRCLE);
    marker_at_origin();
    pset_local_tran3(upper, PTYPE_REPLACE);
    plabel(20);
    pset_local_tran3(elbow, PTYPE_PRECONCAT);
    pexec_struct(3);
    pclose_struct();

    popen_struct(3);
    pset_line_colr_ind(2);
    pset_linewidth(4);
    line(pt(0, 0, 0), pt(0, 0.3f, 0));
    marker_at_origin();
    pset_local_tran3(forearm, PTYPE_REPLACE);
    plabel(30);
    pset_local_tran3(wrist, PTYPE_PRECONCAT);
    pexec_struct(4);
    pclose_struct();

    popen_struct(4);  /* gripper: a palm and two instances of one finger */
    pset_line_colr_ind(4);
    pset_linewidth(3);
    line(pt(-0.05f, 0.06f, 0), pt(0.05f, 0.06f, 0));
    line(pt(0, 0, 0), pt(0, 0.06f, 0));
    pset_local_tran3(finger_l, PTYPE_REPLACE);
    pexec_struct(5);
    pset_local_tran3(finger_r, PTYPE_REPLACE);
    pexec_struct(5);
    pset_text_colr_ind(4);
    pset_char_ht(0.03f);
    pset_local_tran3(identity, PTYPE_REPLACE);
    text_pos = pt(0.06f, 0, 0);
    text_dir[0] = vec(1, 0, 0); text_dir[1] = vec(0, 1, 0);
    ptext3(&text_pos, text_dir, "gripper");
    pclose_struct();

    popen_struct(5);
    finger[0] = pt(0, 0, 0); finger[1] = pt(-0.01f, 0.05f, 0); finger[2] = pt(0.01f, 0.08f, 0);
    list.num_points = 3; list.points = finger;
    ppolyline3(&list);
    pclose_struct();

    ppost_struct(1, 1, 0.5f);

    /* animate the shoulder from 20 to 40 degrees */
    for (angle = 20; angle <= 40; angle += 5) {
        protate_z(DEG(angle), &err, shoulder);
        popen_struct(1);
        pset_elem_ptr(0);
        pset_elem_ptr_label(10);
        poffset_elem_ptr(1);
        pset_edit_mode(PEDIT_REPLACE);
        pset_local_tran3(shoulder, PTYPE_PRECONCAT);
        pset_edit_mode(PEDIT_INSERT);
        pclose_struct();
        pupd_ws(1, PFLAG_PERFORM);
    }
    pclose_ws(1);
    pclose_phigs();
    printf("%s written\n", argv[1]);
    return 0;
}
