#pragma once

#include <cstdlib>
#include <dlfcn.h>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <system_error>
#include <vector>

/// Finding and opening snell's optional modules (OpenImageIO for image files, and again for
/// image textures). They are loaded on first use so that renders which need neither never pay
/// for OpenImageIO; both search the same places in the same order.
namespace snell::render {

/// Where a module is looked for and how messages name it.
struct PluginModuleSpec {
    const char* envVariable;  ///< a path that overrides the other places, e.g. "SNELL_OIIO_MODULE"
    const char* fileName;     ///< e.g. "libsnell_oiio.so"
    const char* buildPath;    ///< where the build put it ("" when not known)
    const char* description;  ///< e.g. "the OpenImageIO module"
    const char* symbolsName;  ///< what a wrong file lacks, e.g. "the snell_oiio_* functions"
};

/// Opens the first module that exists, loads and exports every one of `symbols`, looking at
/// $envVariable, beside the executable, in ../lib/snell beside it, then at buildPath. Null when
/// none does; *error then says what was tried and why each candidate failed.
inline void* OpenPluginModule(const PluginModuleSpec& spec,
                              std::initializer_list<const char*> symbols, std::string* error) {
    namespace fs = std::filesystem;
    std::vector<std::string> candidates;
    if (const char* env = std::getenv(spec.envVariable); env && *env) candidates.push_back(env);
    std::error_code ec;
    fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        candidates.push_back((exe.parent_path() / spec.fileName).string());
        candidates.push_back(
            (exe.parent_path().parent_path() / "lib" / "snell" / spec.fileName).string());
    }
    if (*spec.buildPath) candidates.push_back(spec.buildPath);
    std::string tried;
    for (const std::string& path : candidates) {
        if (!fs::exists(path, ec)) continue;
        void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!handle) {
            tried += std::string(" (") + dlerror() + ")";
            continue;
        }
        bool complete = true;
        for (const char* symbol : symbols) complete = complete && dlsym(handle, symbol);
        if (complete) return handle;
        tried += " (" + path + " lacks " + spec.symbolsName + ")";
    }
    *error = std::string(spec.description) + " (" + spec.fileName + ") could not be loaded" +
             tried + "; set " + spec.envVariable + " to its path";
    return nullptr;
}

}  // namespace snell::render
