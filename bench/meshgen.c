/* meshgen.c - writes a closed torus of 2 * NU * NV triangles for bench/mesh.sh: as binary STL
 * (for qcsg's import) and as a POV-Ray mesh2 (vertex_vectors, face_indices, inside_vector)
 * with the same single-precision corners.  Not part of qcsg.
 *   usage: meshgen NU NV R r OUT.stl OUT.inc */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void put32(FILE *f, uint32_t v)
{
    unsigned char b[4] = {(unsigned char)v, (unsigned char)(v >> 8), (unsigned char)(v >> 16),
                          (unsigned char)(v >> 24)};
    fwrite(b, 1, 4, f);
}

static void putf(FILE *f, float x)
{
    uint32_t u;
    memcpy(&u, &x, sizeof u);
    put32(f, u);
}

int main(int argc, char **argv)
{
    if (argc != 7) {
        fprintf(stderr, "usage: meshgen NU NV R r OUT.stl OUT.inc\n");
        return 64;
    }
    long nu = atol(argv[1]), nv = atol(argv[2]);
    double R = atof(argv[3]), r = atof(argv[4]);
    if (nu < 3 || nv < 3) {
        fprintf(stderr, "meshgen: NU and NV must be at least 3\n");
        return 64;
    }
    float (*p)[3] = malloc((size_t)(nu * nv) * sizeof *p);
    if (!p)
        return 70;
    for (long i = 0; i < nu; i++)
        for (long j = 0; j < nv; j++) {
            double u = 2 * M_PI * (double)i / (double)nu, v = 2 * M_PI * (double)j / (double)nv;
            p[i * nv + j][0] = (float)((R + r * cos(v)) * cos(u));
            p[i * nv + j][1] = (float)((R + r * cos(v)) * sin(u));
            p[i * nv + j][2] = (float)(r * sin(v));
        }
    FILE *stl = fopen(argv[5], "wb"), *inc = fopen(argv[6], "w");
    if (!stl || !inc) {
        perror("meshgen");
        return 74;
    }
    char header[80] = "qcsg bench/mesh.sh torus";
    fwrite(header, 1, 80, stl);
    put32(stl, (uint32_t)(2 * nu * nv));
    fprintf(inc, "mesh2 {\n vertex_vectors { %ld", nu * nv);
    for (long k = 0; k < nu * nv; k++)
        fprintf(inc, ",\n<%.9g,%.9g,%.9g>", (double)p[k][0], (double)p[k][1], (double)p[k][2]);
    fprintf(inc, " }\n face_indices { %ld", 2 * nu * nv);
    for (long i = 0; i < nu; i++)
        for (long j = 0; j < nv; j++) {
            long a = i * nv + j, b = ((i + 1) % nu) * nv + j, c = ((i + 1) % nu) * nv + (j + 1) % nv,
                 d = i * nv + (j + 1) % nv;
            long t[2][3] = {{a, b, c}, {a, c, d}};  /* counter-clockwise from outside */
            for (int k = 0; k < 2; k++) {
                for (int m = 0; m < 3; m++)
                    putf(stl, 0.0f);
                for (int m = 0; m < 3; m++)
                    for (int q = 0; q < 3; q++)
                        putf(stl, p[t[k][m]][q]);
                fputc(0, stl);
                fputc(0, stl);
                fprintf(inc, ",\n<%ld,%ld,%ld>", t[k][0], t[k][1], t[k][2]);
            }
        }
    fprintf(inc, " }\n inside_vector <0, 0, 1>\n}\n");
    free(p);
    if (fclose(stl) || fclose(inc)) {
        perror("meshgen");
        return 74;
    }
    return 0;
}
