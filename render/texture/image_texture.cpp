#include "render/texture/image_texture.h"

#include "render/plugin_module.h"
#include "render/texture/image_texture_backend.h"

#include <dlfcn.h>
#include <mutex>
#include <new>
#include <stdexcept>
#include <string>

#ifndef SNELL_TEXTURE_MODULE_PATH
#define SNELL_TEXTURE_MODULE_PATH ""
#endif

namespace snell::render {

namespace {

struct Module {
    CreateBackendFn create = nullptr;
    std::string error;
};

/// Loads the OpenImageIO module once per process, on first use: scenes without image maps
/// never pay for OpenImageIO. OpenPluginModule says where it is looked for.
const Module& TextureModule() {
    static Module module;
    static std::once_flag once;
    std::call_once(once, [] {
        const PluginModuleSpec spec{"SNELL_TEXTURE_MODULE", kTextureModuleName,
                                    SNELL_TEXTURE_MODULE_PATH, "the image texture module",
                                    kCreateBackendSymbol};
        if (void* handle = OpenPluginModule(spec, {kCreateBackendSymbol}, &module.error))
            module.create = reinterpret_cast<CreateBackendFn>(dlsym(handle, kCreateBackendSymbol));
    });
    return module;
}

}  // namespace

struct ImageTextures::Impl {
    ImageTextureOptions options;
    std::unique_ptr<ImageTextureBackend> backend;
};

ImageTextures::ImageTextures(ImageTextureOptions options) : impl(std::make_unique<Impl>()) {
    impl->options = std::move(options);
}

ImageTextures::~ImageTextures() = default;

int ImageTextures::Load(const std::string& path, std::string* error) {
    // No exception leaves the render stage: a failed load is a message for the diagnostics.
    try {
        if (!impl->backend) {
            const Module& module = TextureModule();
            if (!module.create) {
                *error = "cannot load image file '" + path + "': " + module.error;
                return -1;
            }
            std::string why;
            impl->backend.reset(module.create(&impl->options, &why));
            if (!impl->backend) {
                *error = "cannot load image file '" + path + "': " + why;
                return -1;
            }
        }
        return impl->backend->Load(path, error);
    } catch (const std::exception& e) {
        *error = "cannot load image file '" + path + "': " + e.what();
        return -1;
    }
}

int ImageTextures::Width(int id) const { return impl->backend->Width(id); }
int ImageTextures::Height(int id) const { return impl->backend->Height(id); }
glm::dvec3 ImageTextures::MeanRgb(int id) const { return impl->backend->MeanRgb(id); }
double ImageTextures::MeanAlpha(int id) const { return impl->backend->MeanAlpha(id); }
const std::string& ImageTextures::CacheFile(int id) const { return impl->backend->CacheFile(id); }
std::string ImageTextures::CacheDir() const {
    return impl->backend ? impl->backend->CacheDir() : std::string();
}

ImageSample ImageTextures::Lookup(int id, const ImageLookup& lookup) const {
    return impl->backend->Lookup(id, lookup);
}

}  // namespace snell::render
