#include "render/texture/image_texture.h"

#include "render/texture/image_texture_backend.h"

#include <cstdlib>
#include <dlfcn.h>
#include <filesystem>
#include <mutex>
#include <new>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#ifndef SNELL_TEXTURE_MODULE_PATH
#define SNELL_TEXTURE_MODULE_PATH ""
#endif

namespace snell::render {

namespace fs = std::filesystem;

namespace {

struct Module {
    CreateBackendFn create = nullptr;
    std::string error;
};

/// Loads the OpenImageIO module once per process, on first use: scenes without image maps
/// never pay for OpenImageIO. Looked for at $SNELL_TEXTURE_MODULE, next to the executable, in
/// ../lib/snell beside it, then where the build put it.
const Module& TextureModule() {
    static Module module;
    static std::once_flag once;
    std::call_once(once, [] {
        std::vector<std::string> candidates;
        if (const char* env = std::getenv("SNELL_TEXTURE_MODULE"); env && *env)
            candidates.push_back(env);
        std::error_code ec;
        fs::path exe = fs::read_symlink("/proc/self/exe", ec);
        if (!ec) {
            candidates.push_back((exe.parent_path() / kTextureModuleName).string());
            candidates.push_back(
                (exe.parent_path().parent_path() / "lib" / "snell" / kTextureModuleName).string());
        }
        if (*SNELL_TEXTURE_MODULE_PATH) candidates.push_back(SNELL_TEXTURE_MODULE_PATH);
        std::string tried;
        for (const std::string& path : candidates) {
            if (!fs::exists(path, ec)) continue;
            void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
            if (!handle) {
                tried += std::string(" (") + dlerror() + ")";
                continue;
            }
            module.create = reinterpret_cast<CreateBackendFn>(dlsym(handle, kCreateBackendSymbol));
            if (module.create) return;
            tried += " (" + path + " lacks " + kCreateBackendSymbol + ")";
        }
        module.error = std::string("the image texture module (") + kTextureModuleName +
                       ") could not be loaded" + tried + "; set SNELL_TEXTURE_MODULE to its path";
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
