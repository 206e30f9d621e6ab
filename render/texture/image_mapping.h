#pragma once

#include <glm/vec3.hpp>

/// POV-Ray's image_map projections (`map_type`) with analytic derivatives.
///
/// Conventions, as POV-Ray 3.7 (core/support/imageutil.cpp, map_pos and *_image_map):
/// - (u, v) with u to the right and v *up*: the image's top row is at v = 1. One copy of the
///   image per unit of u and v; repeating axes are returned unreduced (the caller wraps).
/// - map_type 0, planar: u = x, v = y (the image lies in the xy plane from (0,0) to (1,1)).
/// - map_type 1, spherical: u = longitude measured from +x towards +z, atan2(z, x)/2pi in
///   [0,1); v = 0.5 + asin(y/|p|)/pi (north pole +y at the top row). The origin is off the map.
/// - map_type 2, cylindrical: u as spherical, v = y; points on the y axis are off the map.
/// - map_type 5, torus (major radius 1 about y): u as cylindrical, v = the angle around the
///   tube, atan2(-y, 1 - rho)/2pi in [0,1). The y axis and the core circle are off the map.
/// - Other map types fall back to planar, as POV-Ray's map_pos does.
/// "Off the map" means POV-Ray's clear colour (rgb 1, transmit 1).
///
/// Derivatives come from the analytic gradients, so the u seam (u jumps from 1 to 0 on the
/// +x half of the xy plane) does not disturb them. At the poles and axes, where u's gradient
/// is unbounded, it is limited (see kMaxImageGradient); the lookup then clamps the footprint
/// to the whole texture.
namespace snell::render {

/// POV-Ray's map_type values that snell implements.
enum class ImageProjection { Planar = 0, Spherical = 1, Cylindrical = 2, Torus = 5 };

/// How an image coordinate behaves outside [0, 1].
enum class ImageWrap {
    Periodic,  ///< the image repeats
    Clamp,     ///< the edge row or column continues (spherical v: the poles)
    Clear,     ///< `once`: outside is POV-Ray's clear colour
};

/// Gradient components are limited to this size so chain-rule products stay finite.
inline constexpr double kMaxImageGradient = 1e100;

/// A pigment-space point in image coordinates, with the gradients of u and v in pigment space.
struct ImageCoords {
    double u = 0.0;
    double v = 0.0;
    glm::dvec3 gradU{0.0};
    glm::dvec3 gradV{0.0};
    /// False where POV-Ray shows the clear colour: off a `once` image, or `defined` false.
    bool onMap = false;
    /// False where u, v are undefined (the origin, the axis of a cylindrical or torus map).
    bool defined = false;
};

/// (s, t) = (u, v) of a point and their derivatives in screen x and y (chain rule).
struct TexCoord2D {
    double s = 0.0, t = 0.0;
    double dsdx = 0.0, dtdx = 0.0, dsdy = 0.0, dtdy = 0.0;
    bool onMap = false;
};

/// Wrap modes of the u and v axes.
struct ImageWraps {
    ImageWrap u = ImageWrap::Periodic;
    ImageWrap v = ImageWrap::Periodic;
};

/// map_type -> projection; unknown values are planar, as POV-Ray.
ImageProjection ProjectionFromMapType(int mapType);

/// The wrap modes POV-Ray uses for a projection with or without `once`.
ImageWraps WrapsOf(ImageProjection projection, bool once);

/// Image coordinates of p. With `once`, points outside the single copy are off the map (planar
/// in u and v, cylindrical in v). Non-finite p is off the map.
ImageCoords MapImagePoint(ImageProjection projection, bool once, const glm::dvec3& p);

/// MapImagePoint plus the screen-space derivatives of (u, v) from dpdx and dpdy.
TexCoord2D MapImage(ImageProjection projection, bool once, const glm::dvec3& p,
                    const glm::dvec3& dpdx, const glm::dvec3& dpdy);

}  // namespace snell::render
