/*
 * check_trace EXPECTED ACTUAL: compares two `phigs trace` tables step by step: the same rows,
 * the same operation on each (the word before "(": post, local, execute, polyline3, ...) and
 * the same L, G and C matrices within 1e-5 (the C binding's matrices are floats, the script's
 * doubles). Matrix names differ (L41 in the script, anonymous in C) and are not compared.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_LINE 4096

static int numbers(const char *s, double *out, int max)
{
    int n = 0;
    while (*s && n < max) {
        char *end;
        double v;
        if (strchr("0123456789-+.", *s) == NULL) { ++s; continue; }
        v = strtod(s, &end);
        if (end == s) { ++s; continue; }
        out[n++] = v;
        s = end;
    }
    return n;
}

int main(int argc, char **argv)
{
    FILE *a, *b;
    char la[MAX_LINE], lb[MAX_LINE];
    int row = 0;
    if (argc != 3) { fprintf(stderr, "usage: check_trace expected actual\n"); return 2; }
    a = fopen(argv[1], "r");
    b = fopen(argv[2], "r");
    if (!a || !b) { fprintf(stderr, "check_trace: cannot open the tables\n"); return 2; }
    for (;;) {
        char *ra = fgets(la, sizeof la, a), *rb = fgets(lb, sizeof lb, b);
        const char *ma, *mb;
        double va[64], vb[64];
        int na, nb, i;
        size_t opa, opb;
        if (!ra || !rb) {
            if (ra || rb) { printf("row %d: one table is longer\n", row); return 1; }
            break;
        }
        ++row;
        if (row <= 2) continue;  /* header and rule */
        ma = strchr(la, '|');
        mb = strchr(lb, '|');
        if (!ma || !mb) { printf("row %d: not a table row\n", row); return 1; }
        opa = strcspn(la, "( |");
        opb = strcspn(lb, "( |");
        if (opa != opb || strncmp(la, lb, opa) != 0) { printf("row %d: operations differ:\n%s%s", row, la, lb); return 1; }
        na = numbers(ma, va, 64);
        nb = numbers(mb, vb, 64);
        if (na != 48 || nb != 48) { printf("row %d: %d and %d numbers, not 3 matrices\n", row, na, nb); return 1; }
        for (i = 0; i < na; ++i)
            if (fabs(va[i] - vb[i]) > 1e-5 * (1 + fabs(va[i]))) {
                printf("row %d, number %d: %g and %g\n%s%s", row, i + 1, va[i], vb[i], la, lb);
                return 1;
            }
    }
    printf("%d rows agree\n", row - 2);
    return row > 2 ? 0 : 1;
}
