#pragma once

#include "render/math.h"
#include "scene/scene.h"

/// POV-Ray 3.7's local shading terms and Fresnel factors, as pure functions (so tests can
/// check them against formulas). Written from the formulas in POV-Ray's trace.cpp
/// (ComputeDiffuseColour, ComputePhongColour, ComputeSpecularColour, ComputeReflectivity).
namespace snell::render {

/// POV-Ray's empirical "metallic" Fresnel curve F(angle) in [0, 1] for a cosine.
double MetallicFresnel(double cosAngle);

/// The two polarised Fresnel reflectances of a dielectric interface: s (electric field
/// perpendicular to the plane of incidence) and p (parallel), for relative ior `eta` =
/// n_transmitted / n_incident and incidence cosine `cosI`. Rp is 0 at Brewster's angle
/// atan(eta); both are 1 (and `tir` set) past the critical angle.
struct FresnelTerms {
    double rs = 1.0;
    double rp = 1.0;
    bool tir = true;
};
FresnelTerms FresnelPolarized(double cosI, double eta);

/// Unpolarised dielectric reflectance for relative ior `eta` = n_transmitted / n_incident
/// and incidence cosine `cosI` in [0, 1]; 1 in the total-internal-reflection region.
/// Exact is POV-Ray's formula; Polarized averages the separately computed s and p terms
/// (the same value, as the lecture derives it); Schlick is the approximation. S and P are the
/// reflectances of s- and p-polarised light alone; SchlickNaive is Schlick's formula with the
/// incident angle on both sides and no total internal reflection (wrong inside glass near the
/// critical angle, on purpose).
double FresnelReflectance(scene::FresnelMode mode, double cosI, double eta);

/// Diffuse intensity: diffuse * |cos|^brilliance (POV-Ray).
double DiffuseIntensity(double diffuse, double brilliance, double cosLight);

/// Phong intensity for unit eye direction `d` (from the eye), unit normal `n` facing the
/// viewer and unit light direction `l`: phong * (R.l)^size, with POV-Ray's cut-off for large
/// sizes and tiny cosines.
double PhongIntensity(double phong, double size, const dvec3& d, const dvec3& n, const dvec3& l);

/// Blinn specular: specular * (H.n)^exponent with H halfway between -d and l; `exponent` is
/// POV-Ray's 1 / roughness.
double SpecularIntensity(double specular, double exponent, const dvec3& d, const dvec3& n,
                         const dvec3& l);

}  // namespace snell::render
