#pragma once

#include "render/texture/image_texture.h"

#include <string>

/// The seam between ImageTextures (linked into snell) and its OpenImageIO implementation (the
/// module libsnell_texture_oiio.so, loaded with dlopen on the first image a scene needs).
/// Internal to render/texture: both sides are built from this one header by one compiler.
namespace snell::render {

/// What the module implements; ImageTextures forwards to it. Same contracts as ImageTextures.
class ImageTextureBackend {
  public:
    virtual ~ImageTextureBackend() = default;
    virtual int Load(const std::string& path, std::string* error) = 0;
    virtual int Width(int id) const = 0;
    virtual int Height(int id) const = 0;
    virtual glm::dvec3 MeanRgb(int id) const = 0;
    virtual double MeanAlpha(int id) const = 0;
    virtual const std::string& CacheFile(int id) const = 0;
    virtual std::string CacheDir() const = 0;
    virtual ImageSample Lookup(int id, const ImageLookup& lookup) const = 0;
};

/// The module's factory, exported as kCreateBackendSymbol: a new backend (owned by the
/// caller), or null with a message in *error.
using CreateBackendFn = ImageTextureBackend* (*)(const ImageTextureOptions* options,
                                                 std::string* error);
inline constexpr const char* kCreateBackendSymbol = "snell_texture_create_backend";
/// The module's file name, looked for next to the snell binary.
inline constexpr const char* kTextureModuleName = "libsnell_texture_oiio.so";

}  // namespace snell::render
