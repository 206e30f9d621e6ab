// The OpenImageIO side of image files, built as a module that `snell` loads with dlopen only
// when a file needs it (EXR, TIFF, and reading anything the native PNG/PPM code does not). Debian
// 12's libOpenImageIO pulls in about 260 shared libraries (OpenCV, FFmpeg, GDAL, OpenVDB...):
// linking it into the binary costs every run ~0.2 s of start-up and ~120 MB of resident memory,
// more than the whole render of a small scene. A plain C interface keeps the boundary simple.

#include <OpenImageIO/imageio.h>

#include <cstdlib>
#include <cstring>
#include <string>

namespace {

void SetError(char* error, int size, const std::string& message) {
    if (!error || size <= 0) return;
    std::strncpy(error, message.c_str(), static_cast<std::size_t>(size) - 1);
    error[size - 1] = '\0';
}

OIIO::TypeDesc TypeOf(int type) {
    switch (type) {
        case 0:
            return OIIO::TypeDesc::UINT8;
        case 1:
            return OIIO::TypeDesc::UINT16;
        default:
            return OIIO::TypeDesc::FLOAT;
    }
}

}  // namespace

extern "C" {

/// Writes an RGB image. `type`: 0 uint8, 1 uint16, 2 float. `colorSpace` goes into the file's
/// metadata ("sRGB" or "Linear"). Returns 1 on success, 0 with `error` filled.
__attribute__((visibility("default"))) int snell_oiio_write(const char* path,
                                                            const char* formatName, int width,
                                                            int height, int type, const void* data,
                                                            const char* colorSpace, char* error,
                                                            int errorSize) {
    auto out = OIIO::ImageOutput::create(formatName);
    if (!out) {
        SetError(error, errorSize, OIIO::geterror());
        return 0;
    }
    OIIO::ImageSpec spec(width, height, 3, TypeOf(type));
    spec.attribute("oiio:ColorSpace", colorSpace);
    spec.attribute("Software", "snell");
    if (std::strcmp(formatName, "openexr") == 0) spec.attribute("compression", "zip");
    if (!out->open(path, spec)) {
        SetError(error, errorSize, out->geterror());
        return 0;
    }
    bool ok = out->write_image(TypeOf(type), data);
    std::string why = ok ? std::string() : out->geterror();
    if (!out->close() && ok) {
        ok = false;
        why = out->geterror();
    }
    if (!ok) SetError(error, errorSize, why.empty() ? "write failed" : why);
    return ok ? 1 : 0;
}

/// Reads the first three channels (grey is replicated) as float, values as stored (0..1 for
/// integer files). `*pixels` is malloc'ed (free with snell_oiio_free). `*curve`: 0 linear,
/// 1 sRGB, 2 power law with `*gamma`. Returns 1 on success, 0 with `error` filled.
__attribute__((visibility("default"))) int snell_oiio_read(const char* path, int* width,
                                                           int* height, float** pixels, int* curve,
                                                           float* gamma, char* error,
                                                           int errorSize) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) {
        SetError(error, errorSize, OIIO::geterror());
        return 0;
    }
    const OIIO::ImageSpec& spec = in->spec();
    int channels = spec.nchannels;
    if (spec.width <= 0 || spec.height <= 0 || channels <= 0) {
        SetError(error, errorSize, "no pixels");
        return 0;
    }
    std::size_t n = static_cast<std::size_t>(spec.width) * spec.height;
    float* raw = static_cast<float*>(std::malloc(n * channels * sizeof(float)));
    float* rgb = static_cast<float*>(std::malloc(n * 3 * sizeof(float)));
    if (!raw || !rgb || !in->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, raw)) {
        SetError(error, errorSize, raw && rgb ? in->geterror() : "out of memory");
        std::free(raw);
        std::free(rgb);
        return 0;
    }
    for (std::size_t i = 0; i < n; ++i)
        for (int c = 0; c < 3; ++c) rgb[i * 3 + c] = raw[i * channels + (channels >= 3 ? c : 0)];
    std::free(raw);

    bool floating = spec.format.basetype == OIIO::TypeDesc::FLOAT ||
                    spec.format.basetype == OIIO::TypeDesc::HALF ||
                    spec.format.basetype == OIIO::TypeDesc::DOUBLE;
    std::string space = spec.get_string_attribute("oiio:ColorSpace");
    for (char& ch : space) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    *gamma = spec.get_float_attribute("oiio:Gamma", 0.0f);
    if (floating || space == "linear" || space == "scene_linear")
        *curve = 0;
    else if (space.rfind("gamma", 0) == 0 && *gamma > 0.0f)
        *curve = 2;
    else
        *curve = 1;
    *width = spec.width;
    *height = spec.height;
    *pixels = rgb;
    return 1;
}

__attribute__((visibility("default"))) void snell_oiio_free(float* pixels) { std::free(pixels); }

}  // extern "C"
