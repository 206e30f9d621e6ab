// POV-Ray's internal functions (functions.inc: `#declare f_name = function { internal(N) }`),
// by POV-Ray's numbers and parameter orders. Each formula was written from the manual's
// description and checked against values printed by the reference binary (povray 3.7.0,
// `#debug str(f_name(...), 0, 12)`; tests/lang/function_internals.scene asserts them).
// Functions without a formula yet have a null `eval`: compiling a call reports them as not
// supported.

#include "function/noise.h"
#include "function/program.h"

#include <cmath>

namespace snell::fn {

namespace {

using A = const double*;
using IA = const Interval*;

double Len3(double x, double y, double z) { return std::sqrt(x * x + y * y + z * z); }
Interval Len3(const Interval& x, const Interval& y, const Interval& z) {
    return Sqrt(Sqr(x) + Sqr(y) + Sqr(z));
}

// f_sphere(x, y, z, radius)
double Sphere(A a) { return Len3(a[0], a[1], a[2]) - a[3]; }
Interval SphereI(IA a) { return Len3(a[0], a[1], a[2]) - a[3]; }

// f_torus(x, y, z, major, minor): distance to the tube around the y axis.
double Torus(A a) {
    double rho = std::sqrt(a[0] * a[0] + a[2] * a[2]) - a[3];
    return std::sqrt(rho * rho + a[1] * a[1]) - a[4];
}
Interval TorusI(IA a) {
    Interval rho = Sqrt(Sqr(a[0]) + Sqr(a[2])) - a[3];
    return Sqrt(Sqr(rho) + Sqr(a[1])) - a[4];
}

// f_torus2(x, y, z, strength, major, minor): -s ((r^2 + R^2 - m^2)^2 - 4 R^2 (x^2 + z^2)).
double Torus2(A a) {
    double R2 = a[4] * a[4], q = a[0] * a[0] + a[2] * a[2];
    double k = q + a[1] * a[1] + R2 - a[5] * a[5];
    return -a[3] * (k * k - 4 * R2 * q);
}
Interval Torus2I(IA a) {
    Interval R2 = Sqr(a[4]), q = Sqr(a[0]) + Sqr(a[2]);
    Interval k = q + Sqr(a[1]) + R2 - Sqr(a[5]);
    return -(a[3] * (Sqr(k) - Interval(4.0) * R2 * q));
}

// f_r(x, y, z): the distance from the origin; f_th: atan2(x, z); f_ph: acos(y / r).
double R(A a) { return Len3(a[0], a[1], a[2]); }
Interval RI(IA a) { return Len3(a[0], a[1], a[2]); }
double Th(A a) { return std::atan2(a[0], a[2]); }
Interval ThI(IA a) { return Atan2(a[0], a[2]); }
double Ph(A a) { return std::acos(a[1] / Len3(a[0], a[1], a[2])); }
Interval PhI(IA a) { return Acos(a[1] / Len3(a[0], a[1], a[2])); }

// f_ellipsoid(x, y, z, sx, sy, sz): |(x sx, y sy, z sz)|.
double Ellipsoid(A a) { return Len3(a[0] * a[3], a[1] * a[4], a[2] * a[5]); }
Interval EllipsoidI(IA a) { return Len3(a[0] * a[3], a[1] * a[4], a[2] * a[5]); }

// f_paraboloid(x, y, z, strength): strength (y - x^2 - z^2).
double Paraboloid(A a) { return a[3] * (a[1] - a[0] * a[0] - a[2] * a[2]); }
Interval ParaboloidI(IA a) { return a[3] * (a[1] - Sqr(a[0]) - Sqr(a[2])); }

// f_superellipsoid(x, y, z, e, n): 1 - ((|x|^(2/e) + |y|^(2/e))^(e/n) + |z|^(2/n))^(n/2).
double Superellipsoid(A a) {
    double e = a[3], n = a[4];
    double xy = std::pow(std::abs(a[0]), 2 / e) + std::pow(std::abs(a[1]), 2 / e);
    return 1 - std::pow(std::pow(xy, e / n) + std::pow(std::abs(a[2]), 2 / n), n / 2);
}
Interval SuperellipsoidI(IA a) {
    Interval two(2.0);
    Interval e = a[3], n = a[4];
    Interval xy = Pow(Abs(a[0]), two / e) + Pow(Abs(a[1]), two / e);
    return Interval(1.0) - Pow(Pow(xy, e / n) + Pow(Abs(a[2]), two / n), n / two);
}

// f_rounded_box(x, y, z, radius, sx, sy, sz): the distance to a box of half-size s with
// edges rounded by radius, less 1e-6 (as the reference binary prints it).
double RoundedBox(A a) {
    double r = a[3];
    double qx = std::max(std::abs(a[0]) - a[4] + r, 0.0);
    double qy = std::max(std::abs(a[1]) - a[5] + r, 0.0);
    double qz = std::max(std::abs(a[2]) - a[6] + r, 0.0);
    return Len3(qx, qy, qz) - r - 1e-6;
}
Interval RoundedBoxI(IA a) {
    Interval r = a[3], zero(0.0);
    Interval qx = Max(Abs(a[0]) - a[4] + r, zero);
    Interval qy = Max(Abs(a[1]) - a[5] + r, zero);
    Interval qz = Max(Abs(a[2]) - a[6] + r, zero);
    return Len3(qx, qy, qz) - r - Interval(1e-6);
}

/// The largest directional difference quotient of Noise() found over 2 * 10^6 random points
/// and directions in [-50, 50]^3 (2.49 for noise_generator 1, 1.22 for 2: its range is
/// scaled by 0.49), and the Lipschitz bound used, with a factor 2 of margin.
/// tests/function/program_test.cpp checks sampled quotients against it.
constexpr double kNoiseGradientMeasured = 2.5;
constexpr double kNoiseLipschitz = 2 * kNoiseGradientMeasured;

/// Noise over a box: its value at the centre plus or minus the Lipschitz bound times the
/// half-diagonal, within [0, 1].
Interval NoiseOver(IA a, NoiseGenerator g) {
    glm::dvec3 c(a[0].Mid(), a[1].Mid(), a[2].Mid());
    double r =
        std::sqrt(Sqr(Interval(a[0].Width() * 0.5)).hi + Sqr(Interval(a[1].Width() * 0.5)).hi +
                  Sqr(Interval(a[2].Width() * 0.5)).hi);
    double n = Noise(c, g);
    double d = kNoiseLipschitz * r * (1 + 1e-12) + 1e-12;
    return {std::max(0.0, n - d), std::min(1.0, n + d)};
}

// f_noise3d(x, y, z): Noise() with the default noise_generator (2).
double Noise3d(A a) { return Noise({a[0], a[1], a[2]}, NoiseGenerator::RangeCorrected); }
Interval Noise3dI(IA a) {
    if (a[0].IsPoint() && a[1].IsPoint() && a[2].IsPoint()) {
        double p[3] = {a[0].lo, a[1].lo, a[2].lo};
        return Noise3d(p);
    }
    return NoiseOver(a, NoiseGenerator::RangeCorrected);
}
// f_noise_generator(x, y, z, generator)
double NoiseGen(A a) {
    return Noise({a[0], a[1], a[2]}, NoiseGeneratorFrom(static_cast<int>(a[3])));
}
Interval NoiseGenI(IA a) {
    if (!a[3].IsPoint()) return {0.0, 1.0};
    return NoiseOver(a, NoiseGeneratorFrom(static_cast<int>(a[3].lo)));
}

#define NONE nullptr, nullptr

const InternalFunction kInternals[] = {
    {0, "f_algbr_cyl1", 8, NONE},
    {1, "f_algbr_cyl2", 8, NONE},
    {2, "f_algbr_cyl3", 8, NONE},
    {3, "f_algbr_cyl4", 8, NONE},
    {4, "f_bicorn", 5, NONE},
    {5, "f_bifolia", 5, NONE},
    {6, "f_blob", 8, NONE},
    {7, "f_blob2", 7, NONE},
    {8, "f_boy_surface", 5, NONE},
    {9, "f_comma", 4, NONE},
    {10, "f_cross_ellipsoids", 7, NONE},
    {11, "f_crossed_trough", 4, NONE},
    {12, "f_cubic_saddle", 4, NONE},
    {13, "f_cushion", 4, NONE},
    {14, "f_devils_curve", 4, NONE},
    {15, "f_devils_curve_2d", 9, NONE},
    {16, "f_dupin_cyclid", 9, NONE},
    {17, "f_ellipsoid", 6, Ellipsoid, EllipsoidI},
    {18, "f_enneper", 4, NONE},
    {19, "f_flange_cover", 7, NONE},
    {20, "f_folium_surface", 6, NONE},
    {21, "f_folium_surface_2d", 9, NONE},
    {22, "f_glob", 4, NONE},
    {23, "f_heart", 4, NONE},
    {24, "f_helical_torus", 13, NONE},
    {25, "f_helix1", 10, NONE},
    {26, "f_helix2", 10, NONE},
    {27, "f_hex_x", 4, NONE},
    {28, "f_hex_y", 4, NONE},
    {29, "f_hetero_mf", 9, NONE},
    {30, "f_hunt_surface", 4, NONE},
    {31, "f_hyperbolic_torus", 6, NONE},
    {32, "f_isect_ellipsoids", 7, NONE},
    {33, "f_kampyle_of_eudoxus", 6, NONE},
    {34, "f_kampyle_of_eudoxus_2d", 9, NONE},
    {35, "f_klein_bottle", 4, NONE},
    {36, "f_kummer_surface_v1", 4, NONE},
    {37, "f_kummer_surface_v2", 7, NONE},
    {38, "f_lemniscate_of_gerono", 4, NONE},
    {39, "f_lemniscate_of_gerono_2d", 9, NONE},
    {40, "f_mesh1", 8, NONE},
    {41, "f_mitre", 4, NONE},
    {42, "f_nodal_cubic", 4, NONE},
    {43, "f_odd", 4, NONE},
    {44, "f_ovals_of_cassini", 7, NONE},
    {45, "f_paraboloid", 4, Paraboloid, ParaboloidI},
    {46, "f_parabolic_torus", 6, NONE},
    {47, "f_ph", 3, Ph, PhI},
    {48, "f_pillow", 4, NONE},
    {49, "f_piriform", 4, NONE},
    {50, "f_piriform_2d", 10, NONE},
    {51, "f_poly4", 8, NONE},
    {52, "f_polytubes", 9, NONE},
    {53, "f_quantum", 4, NONE},
    {54, "f_quartic_paraboloid", 4, NONE},
    {55, "f_quartic_saddle", 4, NONE},
    {56, "f_quartic_cylinder", 6, NONE},
    {57, "f_r", 3, R, RI},
    {58, "f_ridge", 9, NONE},
    {59, "f_ridged_mf", 9, NONE},
    {60, "f_rounded_box", 7, RoundedBox, RoundedBoxI},
    {61, "f_sphere", 4, Sphere, SphereI},
    {62, "f_spikes", 8, NONE},
    {63, "f_spikes_2d", 7, NONE},
    {64, "f_spiral", 9, NONE},
    {65, "f_steiners_roman", 4, NONE},
    {66, "f_strophoid", 7, NONE},
    {67, "f_strophoid_2d", 10, NONE},
    {68, "f_superellipsoid", 5, Superellipsoid, SuperellipsoidI},
    {69, "f_th", 3, Th, ThI},
    {70, "f_torus", 5, Torus, TorusI},
    {71, "f_torus2", 6, Torus2, Torus2I},
    {72, "f_torus_gumdrop", 4, NONE},
    {73, "f_umbrella", 4, NONE},
    {74, "f_witch_of_agnesi", 5, NONE},
    {75, "f_witch_of_agnesi_2d", 9, NONE},
    {76, "f_noise3d", 3, Noise3d, Noise3dI},
    {78, "f_noise_generator", 4, NoiseGen, NoiseGenI},
};

#undef NONE

}  // namespace

const InternalFunction* FindInternal(int number) {
    for (const InternalFunction& f : kInternals)
        if (f.number == number) return &f;
    return nullptr;
}

}  // namespace snell::fn
