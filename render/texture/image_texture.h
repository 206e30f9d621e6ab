#pragma once

#include "render/texture/image_mapping.h"

#include <glm/vec3.hpp>

#include <memory>
#include <string>

/// Image textures behind OpenImageIO's TextureSystem (kept out of this header).
///
/// Loading an image decodes it to linear light the way POV-Ray 3.7 does (sRGB for 8/16-bit
/// files without a gamma tag, the file's gamma when it has one, float formats as linear),
/// re-encodes to the scene's working gamma when assumed_gamma is not 1, premultiplies by alpha
/// and writes a tiled, box-filtered MIP-mapped OpenEXR copy (float, or half above 4 Mpixel)
/// into a cache directory, keyed by the file's path, size, time stamp and the working gamma.
/// Decoding before MIP-mapping matters: averaging sRGB codes would darken every filtered
/// lookup. The TextureSystem then streams tiles of those copies on demand.
///
/// All of that lives in the module libsnell_texture_oiio.so, loaded with dlopen on the first
/// Load(): OpenImageIO is not linked into snell, and scenes without image maps never load it.
namespace snell::render {

/// Where cached MIP maps go and how images are decoded.
struct ImageTextureOptions {
    /// Empty: the first writable of $SNELL_TEXTURE_CACHE, $XDG_CACHE_HOME/snell/textures,
    /// $HOME/.cache/snell/textures and <temp>/snell-textures-<uid>. Set: only this one.
    std::string cacheDir;
    /// The scene's assumed_gamma: linear values v are stored as v^(1/gamma).
    double workingGamma = 1.0;
};

/// How texels are reconstructed between texel centres (POV-Ray's `interpolate`).
enum class ImageInterpolation { Nearest, Bilinear, Bicubic };

/// How a lookup treats its footprint.
enum class ImageFilterMode {
    Point,        ///< POV-Ray's own lookup: no MIP maps, nearest or interpolated texel
    Isotropic,    ///< trilinear MIP mapping on the larger footprint axis (distance filter)
    Anisotropic,  ///< anisotropic MIP filtering along the footprint ellipse (differentials)
};

/// One lookup in POV-Ray's image coordinates (v up, see image_mapping.h).
struct ImageLookup {
    double u = 0.0, v = 0.0;
    double dudx = 0.0, dvdx = 0.0, dudy = 0.0, dvdy = 0.0;
    ImageWraps wraps;
    /// `once`: POV-Ray's point lookup clamps its interpolation neighbours instead of wrapping.
    bool once = false;
    ImageInterpolation interpolation = ImageInterpolation::Nearest;
    ImageFilterMode mode = ImageFilterMode::Point;
};

/// The result of a lookup: colour not premultiplied, and alpha (coverage times opacity).
struct ImageSample {
    glm::dvec3 rgb{1.0};
    double alpha = 0.0;
    /// Filter width in texels (the larger axis of the variance-matched box); 0 for points.
    double footprintTexels = 0.0;
    bool filtered = false;
};

/// Loaded images, shared read-only by all render threads after loading.
class ImageTextures {
  public:
    explicit ImageTextures(ImageTextureOptions options);
    ~ImageTextures();
    ImageTextures(const ImageTextures&) = delete;
    ImageTextures& operator=(const ImageTextures&) = delete;

    /// Prepares one image file (decoding and MIP-mapping it into the cache unless a current
    /// copy is there). Returns its id, or -1 with a message in *error. Not thread-safe: call
    /// before rendering starts.
    int Load(const std::string& path, std::string* error);

    int Width(int id) const;
    int Height(int id) const;
    /// Mean of the image (premultiplied rgb, alpha), i.e. its coarsest MIP level.
    glm::dvec3 MeanRgb(int id) const;
    double MeanAlpha(int id) const;
    /// The cached MIP-mapped file the lookups read.
    const std::string& CacheFile(int id) const;

    /// Filtered or point lookup; thread-safe. Never returns NaN or Inf, and never passes them
    /// to OpenImageIO: derivatives are sanitised and clamped to the whole texture.
    ImageSample Lookup(int id, const ImageLookup& lookup) const;

    /// The cache directory in use (chosen and created on the first Load).
    std::string CacheDir() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl;
};

}  // namespace snell::render
