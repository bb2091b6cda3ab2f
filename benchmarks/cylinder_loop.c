/* The closed cylinder x^2 + y^2 = r^2, zmin <= z <= zmax: one ray at a time, compiled.
 *
 * The same algorithm as advgraphics.raytrace.cylinder.intersect_cylinder (normalise the
 * direction; early rejection; the infinite solid cylinder's interval from the stable
 * quadratic with the closest-approach discriminant a (r - l)(r + l); the slab's interval
 * from the cap planes; enter at the later start, leave at the earlier end; t_min; the
 * outward normal), as a plain loop over rays. Built by
 * benchmarks/bench_raytrace.py with the system compiler (-O2, IEEE semantics kept) and
 * called through ctypes: the single-threaded compiled yardstick for the numpy version.
 */
#include <math.h>

enum { MISS = 0, SIDE = 1, BOTTOM = 2, TOP = 3 };

void intersect_cylinder_loop(long n, const double *E, const double *D, double r, double zmin,
                             double zmax, double t_min, double *t_out, double *normal,
                             signed char *part_out) {
    for (long i = 0; i < n; ++i) {
        const double ox = E[3 * i], oy = E[3 * i + 1], oz = E[3 * i + 2];
        const double len = sqrt(D[3 * i] * D[3 * i] + D[3 * i + 1] * D[3 * i + 1] +
                                D[3 * i + 2] * D[3 * i + 2]);
        const double dx = D[3 * i] / len, dy = D[3 * i + 1] / len, dz = D[3 * i + 2] / len;
        double *nrm = normal + 3 * i;
        nrm[0] = nrm[1] = nrm[2] = 0.0;
        t_out[i] = INFINITY;
        part_out[i] = MISS;

        /* early rejection: the line misses the infinite cylinder, or starts outside the
           slab and moves away from it */
        const double a = dx * dx + dy * dy, sa = sqrt(a);
        const double cross = ox * dy - oy * dx;
        if (a > 0 ? fabs(cross) > r * sa : ox * ox + oy * oy > r * r) continue;
        if ((oz > zmax && dz >= 0) || (oz < zmin && dz <= 0)) continue;

        /* the infinite solid cylinder: [lo, hi] */
        double lo = -INFINITY, hi = INFINITY, l_signed = 0, w = 0, sx = 0, sy = 0;
        if (a > 0) {
            l_signed = cross / sa;
            const double l = fabs(l_signed), w2 = (r - l) * (r + l);
            w = sqrt(w2 > 0 ? w2 : 0);
            const double root = sa * w;
            const double beta = dx * ox + dy * oy;
            const double c = ox * ox + oy * oy - r * r;
            const double q = -(beta + copysign(root, beta));
            const double ta = q / a;
            const double tb = fabs(q) < 1e-100 ? (copysign(root, beta) - beta) / a : c / q;
            lo = fmin(ta, tb);
            hi = fmax(ta, tb);
            sx = dx / sa;
            sy = dy / sa;
        }
        /* the slab: [s_in, s_out] */
        double s_in, s_out;
        int cap_in, cap_out;
        if (dz != 0) { /* (|dz| < 1e-200 would need the overflow care of the library) */
            const double tb = (zmin - oz) / dz, tt = (zmax - oz) / dz;
            s_in = fmin(tb, tt);
            s_out = fmax(tb, tt);
            cap_in = dz > 0 ? BOTTOM : TOP;
            cap_out = dz > 0 ? TOP : BOTTOM;
        } else { /* inside the slab, by the early rejection */
            s_in = -INFINITY;
            s_out = INFINITY;
            cap_in = BOTTOM;
            cap_out = TOP;
        }
        double t_in = s_in > lo ? s_in : lo, t_exit = s_out < hi ? s_out : hi;
        if (t_in > t_exit) continue;
        /* (the library also clamps |t| > 1e200, out of reach, for extreme scales) */
        const double inv_len = 1.0 / len, T_in = t_in * inv_len, T_exit = t_exit * inv_len;
        int p;
        double h;
        if (T_in >= t_min) {
            t_out[i] = T_in;
            p = s_in > lo ? cap_in : SIDE;
            h = -w;
        } else if (T_exit >= t_min) {
            t_out[i] = T_exit;
            p = s_out < hi ? cap_out : SIDE;
            h = w;
        } else {
            continue;
        }
        part_out[i] = (signed char)p;
        if (p == SIDE) {
            const double nx = l_signed * sy + h * sx, ny = h * sy - l_signed * sx;
            const double inv_rho = 1.0 / sqrt(nx * nx + ny * ny);
            nrm[0] = nx * inv_rho;
            nrm[1] = ny * inv_rho;
        } else {
            nrm[2] = p == TOP ? 1.0 : -1.0;
        }
    }
}
