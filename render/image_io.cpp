#include "render/image_io.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <unistd.h>

namespace snell::render {

namespace fs = std::filesystem;

namespace {

std::string Lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

/// OpenImageIO's name for the writer of a format.
const char* OiioFormatName(ImageFormat format) {
    switch (format) {
        case ImageFormat::Png:
            return "png";
        case ImageFormat::Exr:
            return "openexr";
        case ImageFormat::Ppm:
            return "pnm";
        case ImageFormat::Tiff:
            return "tiff";
        case ImageFormat::FromExtension:
            break;
    }
    return "png";
}

/// A name in the target's folder (so the rename is atomic on one file system) that no other
/// writer in this or another process uses at the same time.
fs::path TemporaryPath(const fs::path& target) {
    static std::atomic<unsigned> counter{0};
    fs::path dir = target.parent_path();
    std::string name = "." + target.filename().string() + ".snell-" + std::to_string(getpid()) +
                       "-" + std::to_string(counter++) + ".tmp";
    return dir.empty() ? fs::path(name) : dir / name;
}

bool Fail(std::string* error, std::string message) {
    if (error) *error = std::move(message);
    return false;
}

/// True if `path` holds exactly the `n` channel values of `data` (all formats written here are
/// lossless for the type they are written in).
bool ReadsBackAs(const std::string& path, int width, int height, OIIO::TypeDesc type,
                 const void* data, std::size_t n) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) {
        OIIO::geterror();  // clear the message, the caller words its own
        return false;
    }
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.width != width || spec.height != height || spec.nchannels != 3) return false;
    std::vector<unsigned char> back(n * type.size());
    if (!in->read_image(0, 0, 0, 3, type, back.data())) {
        in->geterror();
        return false;
    }
    return std::memcmp(back.data(), data, back.size()) == 0;
}

}  // namespace

ImageFormat ParseImageFormat(const std::string& name) {
    std::string n = Lower(name);
    if (!n.empty() && n[0] == '.') n.erase(0, 1);
    if (n == "png") return ImageFormat::Png;
    if (n == "exr" || n == "openexr") return ImageFormat::Exr;
    if (n == "ppm" || n == "pnm" || n == "pgm") return ImageFormat::Ppm;
    if (n == "tif" || n == "tiff") return ImageFormat::Tiff;
    return ImageFormat::FromExtension;
}

ImageFormat FormatOfPath(const std::string& path) {
    return ParseImageFormat(fs::path(path).extension().string());
}

const char* FormatExtension(ImageFormat format) {
    switch (format) {
        case ImageFormat::Exr:
            return "exr";
        case ImageFormat::Ppm:
            return "ppm";
        case ImageFormat::Tiff:
            return "tiff";
        case ImageFormat::Png:
        case ImageFormat::FromExtension:
            break;
    }
    return "png";
}

double EncodeSrgb(double linear) {
    if (!(linear > 0.0)) return 0.0;  // also maps NaN to 0
    if (linear >= 1.0) return 1.0;
    return linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
}

double DecodeSrgb(double encoded) {
    if (!(encoded > 0.0)) return 0.0;
    if (encoded >= 1.0) return 1.0;
    return encoded <= 0.04045 ? encoded / 12.92 : std::pow((encoded + 0.055) / 1.055, 2.4);
}

unsigned QuantizeSrgb(double linear, unsigned maxValue) {
    return static_cast<unsigned>(std::lround(EncodeSrgb(linear) * maxValue));
}

bool WriteImage(const std::string& path, const Image& image, const WriteOptions& options,
                std::string* error) {
    if (image.width <= 0 || image.height <= 0 ||
        image.pixels.size() != static_cast<std::size_t>(image.width) * image.height)
        return Fail(error, "cannot write '" + path + "': the image is empty or inconsistent");
    ImageFormat format =
        options.format == ImageFormat::FromExtension ? FormatOfPath(path) : options.format;
    if (format == ImageFormat::FromExtension) format = ImageFormat::Png;
    bool sixteen = options.bits == 16 && format != ImageFormat::Exr;

    OIIO::TypeDesc type = format == ImageFormat::Exr ? OIIO::TypeDesc::FLOAT
                          : sixteen                  ? OIIO::TypeDesc::UINT16
                                                     : OIIO::TypeDesc::UINT8;
    OIIO::ImageSpec spec(image.width, image.height, 3, type);
    spec.attribute("oiio:ColorSpace", format == ImageFormat::Exr ? "Linear" : "sRGB");
    spec.attribute("Software", "snell");
    if (format == ImageFormat::Exr) spec.attribute("compression", "zip");

    // Encode before opening anything, so a failure leaves no file behind.
    std::vector<float> linear;
    std::vector<std::uint16_t> encoded16;
    std::vector<std::uint8_t> encoded8;
    const void* data = nullptr;
    std::size_t n = image.pixels.size() * 3;
    if (format == ImageFormat::Exr) {
        linear.resize(n);
        for (std::size_t i = 0; i < image.pixels.size(); ++i)
            for (int c = 0; c < 3; ++c) linear[i * 3 + c] = image.pixels[i][c];
        data = linear.data();
    } else if (sixteen) {
        encoded16.resize(n);
        for (std::size_t i = 0; i < image.pixels.size(); ++i)
            for (int c = 0; c < 3; ++c)
                encoded16[i * 3 + c] =
                    static_cast<std::uint16_t>(QuantizeSrgb(image.pixels[i][c], 65535));
        data = encoded16.data();
    } else {
        encoded8.resize(n);
        for (std::size_t i = 0; i < image.pixels.size(); ++i)
            for (int c = 0; c < 3; ++c)
                encoded8[i * 3 + c] =
                    static_cast<std::uint8_t>(QuantizeSrgb(image.pixels[i][c], 255));
        data = encoded8.data();
    }

    fs::path target(path);
    fs::path temp = TemporaryPath(target);
    auto out = OIIO::ImageOutput::create(OiioFormatName(format));
    if (!out) return Fail(error, "cannot write '" + path + "': " + OIIO::geterror());
    if (!out->open(temp.string(), spec)) {
        std::string why = out->geterror();
        std::error_code ec;
        fs::remove(temp, ec);
        return Fail(error, "cannot write '" + path + "': " + why);
    }
    bool ok = out->write_image(type, data);
    std::string why = ok ? std::string() : out->geterror();
    bool closed = out->close();
    if (ok && !closed) why = out->geterror();
    ok = ok && closed;
    out.reset();

    std::error_code ec;
    if (ok && !ReadsBackAs(temp.string(), image.width, image.height, type, data, n)) {
        // OpenImageIO's PNG writer, for one, does not notice a short write (a full disk, a
        // file-size limit) and closes "successfully": only reading the file back tells.
        ok = false;
        why = "the written file does not read back (disk full or file too large?)";
    }
    if (!ok) {
        fs::remove(temp, ec);
        return Fail(error, "cannot write '" + path + "': " + (why.empty() ? "write failed" : why));
    }
    fs::rename(temp, target, ec);
    if (ec) {
        std::error_code ignored;
        fs::remove(temp, ignored);
        return Fail(error, "cannot write '" + path + "': " + ec.message());
    }
    return true;
}

bool ReadImage(const std::string& path, Image& image, std::string* error) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) return Fail(error, "cannot read '" + path + "': " + OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    int channels = spec.nchannels;
    if (spec.width <= 0 || spec.height <= 0 || channels <= 0)
        return Fail(error, "cannot read '" + path + "': no pixels");
    std::vector<float> data(static_cast<std::size_t>(spec.width) * spec.height * channels);
    if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, data.data()))
        return Fail(error, "cannot read '" + path + "': " + in->geterror());

    // Integer files hold encoded values; which curve depends on what the file says.
    bool floating = spec.format.basetype == OIIO::TypeDesc::FLOAT ||
                    spec.format.basetype == OIIO::TypeDesc::HALF ||
                    spec.format.basetype == OIIO::TypeDesc::DOUBLE;
    std::string space = Lower(spec.get_string_attribute("oiio:ColorSpace"));
    float gamma = spec.get_float_attribute("oiio:Gamma", 0.0f);
    enum class Curve { None, Srgb, Power } curve = Curve::Srgb;
    if (floating || space == "linear" || space == "scene_linear")
        curve = Curve::None;
    else if (space.rfind("gamma", 0) == 0 && gamma > 0.0f)
        curve = Curve::Power;
    auto decode = [&](float v) -> float {
        switch (curve) {
            case Curve::None:
                return v;
            case Curve::Power:
                return v > 0 ? std::pow(v, gamma) : 0.0f;
            case Curve::Srgb:
                break;
        }
        return static_cast<float>(DecodeSrgb(v));
    };

    image.width = spec.width;
    image.height = spec.height;
    image.pixels.assign(static_cast<std::size_t>(spec.width) * spec.height, glm::vec3(0.0f));
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
        const float* p = &data[i * channels];
        // Grey (and grey + alpha) files replicate their one channel; alpha is dropped.
        glm::vec3 c = channels >= 3 ? glm::vec3(p[0], p[1], p[2]) : glm::vec3(p[0]);
        image.pixels[i] = {decode(c.x), decode(c.y), decode(c.z)};
    }
    return true;
}

}  // namespace snell::render
