#include "render/image_io.h"

#include "render/plugin_module.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <dlfcn.h>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <mutex>
#include <system_error>
#include <unistd.h>
#include <vector>
#include <zlib.h>

// PNG and PPM, the formats every render writes, are encoded here (zlib only); EXR, TIFF and any
// other file go through OpenImageIO in a module loaded on first use (image_io_oiio.cpp says
// why). The module's path is known at build time; SNELL_OIIO_MODULE overrides it.
#ifndef SNELL_OIIO_MODULE_PATH
#define SNELL_OIIO_MODULE_PATH ""
#endif

namespace snell::render {

namespace fs = std::filesystem;

namespace {

std::string Lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

bool Fail(std::string* error, std::string message) {
    if (error) *error = std::move(message);
    return false;
}

/// How the values of a file map to linear light.
enum class Curve { Linear, Srgb, Power };

/// Decoded file content before the transfer curve: values in [0, 1] for integer files.
struct RawImage {
    int width = 0;
    int height = 0;
    std::vector<float> rgb;
    Curve curve = Curve::Srgb;
    float gamma = 1.0f;  ///< for Curve::Power: linear = value^gamma
    int bits = 0;        ///< 8 for 8-bit files (values are k/255), else 0
};

// ------------------------------------------------------------------ the OpenImageIO module

using WriteFn = int (*)(const char*, const char*, int, int, int, const void*, const char*, char*,
                        int);
using ReadFn = int (*)(const char*, int*, int*, float**, int*, float*, char*, int);
using FreeFn = void (*)(float*);

struct OiioModule {
    WriteFn write = nullptr;
    ReadFn read = nullptr;
    FreeFn free = nullptr;
    std::string error;
};

/// Loads the module once per process; later calls return the same result.
const OiioModule& Oiio() {
    static OiioModule module;
    static std::once_flag once;
    std::call_once(once, [] {
        const PluginModuleSpec spec{"SNELL_OIIO_MODULE", "libsnell_oiio.so", SNELL_OIIO_MODULE_PATH,
                                    "the OpenImageIO module", "the snell_oiio_* functions"};
        void* handle = OpenPluginModule(
            spec, {"snell_oiio_write", "snell_oiio_read", "snell_oiio_free"}, &module.error);
        if (!handle) return;
        module.write = reinterpret_cast<WriteFn>(dlsym(handle, "snell_oiio_write"));
        module.read = reinterpret_cast<ReadFn>(dlsym(handle, "snell_oiio_read"));
        module.free = reinterpret_cast<FreeFn>(dlsym(handle, "snell_oiio_free"));
    });
    return module;
}

bool OiioWrite(const std::string& path, const char* formatName, int width, int height, int type,
               const void* data, const char* colorSpace, std::string* error) {
    const OiioModule& m = Oiio();
    if (!m.write) return Fail(error, m.error);
    char message[1024] = "";
    if (m.write(path.c_str(), formatName, width, height, type, data, colorSpace, message,
                sizeof message))
        return true;
    return Fail(error, message);
}

bool OiioRead(const std::string& path, RawImage& raw, std::string* error) {
    const OiioModule& m = Oiio();
    if (!m.read) return Fail(error, m.error);
    char message[1024] = "";
    float* pixels = nullptr;
    int curve = 1;
    if (!m.read(path.c_str(), &raw.width, &raw.height, &pixels, &curve, &raw.gamma, message,
                sizeof message))
        return Fail(error, message);
    raw.rgb.assign(pixels, pixels + static_cast<std::size_t>(raw.width) * raw.height * 3);
    m.free(pixels);
    raw.curve = curve == 0 ? Curve::Linear : curve == 2 ? Curve::Power : Curve::Srgb;
    return true;
}

// ------------------------------------------------------------------ PNG (zlib only)

void PutBe32(std::string& out, std::uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8) out += static_cast<char>((v >> shift) & 0xff);
}

std::uint32_t GetBe32(const unsigned char* p) {
    return (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) |
           std::uint32_t(p[3]);
}

unsigned char Paeth(int a, int b, int c) {
    int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
    return static_cast<unsigned char>(pa <= pb && pa <= pc ? a : pb <= pc ? b : c);
}

/// The sRGB-quantised samples of row `y`: 8-bit, or 16-bit big-endian as PNG and PPM store them.
void QuantizeRow(const Image& image, int y, bool sixteen, unsigned char* out) {
    const glm::vec3* row = &image.pixels[static_cast<std::size_t>(y) * image.width];
    for (int x = 0; x < image.width; ++x)
        for (int c = 0; c < 3; ++c) {
            unsigned q = QuantizeSrgb(row[x][c], sixteen ? 65535 : 255);
            if (sixteen) {
                *out++ = static_cast<unsigned char>(q >> 8);
                *out++ = static_cast<unsigned char>(q & 0xff);
            } else {
                *out++ = static_cast<unsigned char>(q);
            }
        }
}

/// fwrite that remembers the first failure (a full disk, a file-size limit) and its errno.
class FileSink {
  public:
    explicit FileSink(std::FILE* f) : file(f) {}
    void Write(const void* data, std::size_t n) {
        if (errorCode == 0 && std::fwrite(data, 1, n, file) != n) errorCode = errno ? errno : EIO;
    }
    void Write(const std::string& bytes) { Write(bytes.data(), bytes.size()); }
    /// Closes the file; false with `error` if anything failed.
    bool Close(std::string* error) {
        if (std::fclose(file) != 0 && errorCode == 0) errorCode = errno ? errno : EIO;
        if (errorCode == 0) return true;
        return Fail(error, std::strerror(errorCode));
    }

  private:
    std::FILE* file;
    int errorCode = 0;
};

void WriteChunk(FileSink& out, const char type[4], const unsigned char* data, std::size_t n) {
    std::string head;
    PutBe32(head, static_cast<std::uint32_t>(n));
    head.append(type, 4);
    out.Write(head);
    out.Write(data, n);
    uLong crc = crc32(0, reinterpret_cast<const Bytef*>(type), 4);
    crc = crc32(crc, data, static_cast<uInt>(n));
    std::string tail;
    PutBe32(tail, static_cast<std::uint32_t>(crc));
    out.Write(tail);
}

void WriteChunk(FileSink& out, const char type[4], const std::string& data) {
    WriteChunk(out, type, reinterpret_cast<const unsigned char*>(data.data()), data.size());
}

/// Streams an RGB PNG: rows are quantised, filtered and deflated one at a time, so writing
/// needs no copy of the image. Each row gets the filter (none, sub, up, paeth) with the
/// smallest sum of absolute values, the usual heuristic for photographic content.
bool WritePng(FileSink& out, const Image& image, bool sixteen, std::string* error) {
    out.Write(std::string("\x89PNG\r\n\x1a\n", 8));
    std::string header;
    PutBe32(header, static_cast<std::uint32_t>(image.width));
    PutBe32(header, static_cast<std::uint32_t>(image.height));
    header += static_cast<char>(sixteen ? 16 : 8);
    header += std::string("\x02\x00\x00\x00", 4);  // RGB, deflate, adaptive filters, no interlace
    WriteChunk(out, "IHDR", header);
    WriteChunk(out, "sRGB", std::string(1, '\0'));  // perceptual intent: the values are sRGB
    std::string gamma;
    PutBe32(gamma, 45455);  // for readers that know only gAMA
    WriteChunk(out, "gAMA", gamma);
    WriteChunk(out, "tEXt", std::string("Software\0snell", 14));

    z_stream z{};
    // Level 3: a 640x480 render writes in 13 ms instead of 20 ms at level 6, 2% larger (the
    // write is serial, after the threads are done).
    if (deflateInit(&z, 3) != Z_OK) return Fail(error, "PNG compression failed");
    std::size_t bpp = sixteen ? 6 : 3, rowBytes = bpp * image.width;
    std::vector<unsigned char> previous(rowBytes, 0), row(rowBytes), filtered(rowBytes + 1),
        candidate(rowBytes), buffer(1 << 16);
    z.next_out = buffer.data();
    z.avail_out = static_cast<uInt>(buffer.size());
    auto pump = [&](int flush) {
        for (;;) {
            int rc = deflate(&z, flush);
            if (rc == Z_STREAM_ERROR) return false;
            if (z.avail_out == 0 || (flush == Z_FINISH && rc == Z_STREAM_END)) {
                std::size_t n = buffer.size() - z.avail_out;
                if (n > 0) WriteChunk(out, "IDAT", buffer.data(), n);
                z.next_out = buffer.data();
                z.avail_out = static_cast<uInt>(buffer.size());
                if (rc == Z_STREAM_END) return true;
                continue;
            }
            if (flush != Z_FINISH && z.avail_in == 0) return true;
        }
    };
    bool ok = true;
    for (int y = 0; y < image.height && ok; ++y) {
        QuantizeRow(image, y, sixteen, row.data());
        long best = -1;
        for (int f : {0, 1, 2, 4}) {
            long cost = 0;
            for (std::size_t i = 0; i < rowBytes; ++i) {
                int a = i >= bpp ? row[i - bpp] : 0, b = y > 0 ? previous[i] : 0;
                int c = i >= bpp && y > 0 ? previous[i - bpp] : 0;
                int predictor = f == 0 ? 0 : f == 1 ? a : f == 2 ? b : Paeth(a, b, c);
                candidate[i] = static_cast<unsigned char>(row[i] - predictor);
                cost += candidate[i] < 128 ? candidate[i] : 256 - candidate[i];
            }
            if (best < 0 || cost < best) {
                best = cost;
                filtered[0] = static_cast<unsigned char>(f);
                std::memcpy(filtered.data() + 1, candidate.data(), rowBytes);
            }
        }
        z.next_in = filtered.data();
        z.avail_in = static_cast<uInt>(filtered.size());
        ok = pump(Z_NO_FLUSH);
        std::swap(previous, row);
    }
    ok = ok && pump(Z_FINISH);
    deflateEnd(&z);
    if (!ok) return Fail(error, "PNG compression failed");
    WriteChunk(out, "IEND", std::string());
    return true;
}

/// Decodes non-interlaced 8/16-bit grey, grey+alpha, RGB and RGBA PNGs. Returns false with
/// `unsupported` set for other kinds (palettes, interlacing, 1-4 bit), which go to OpenImageIO.
bool DecodePng(const std::string& file, RawImage& raw, bool& unsupported, std::string* error) {
    unsupported = false;
    const unsigned char* p = reinterpret_cast<const unsigned char*>(file.data());
    std::size_t n = file.size(), pos = 8;
    int depth = 0, colourType = 0, interlace = 0;
    bool haveHeader = false, srgb = false;
    double fileGamma = 0.0;
    std::string idat;
    while (pos + 12 <= n) {
        std::uint32_t length = GetBe32(p + pos);
        if (length > n - pos - 12) return Fail(error, "truncated PNG chunk");
        std::string type(reinterpret_cast<const char*>(p + pos + 4), 4);
        const unsigned char* data = p + pos + 8;
        std::uint32_t crc = GetBe32(data + length);
        if (crc32(0, p + pos + 4, length + 4) != crc) return Fail(error, "PNG CRC mismatch");
        if (type == "IHDR" && length >= 13) {
            raw.width = static_cast<int>(GetBe32(data));
            raw.height = static_cast<int>(GetBe32(data + 4));
            depth = data[8];
            colourType = data[9];
            interlace = data[12];
            haveHeader = true;
        } else if (type == "sRGB") {
            srgb = true;
        } else if (type == "gAMA" && length >= 4) {
            fileGamma = GetBe32(data) / 100000.0;
        } else if (type == "IDAT") {
            idat.append(reinterpret_cast<const char*>(data), length);
        } else if (type == "IEND") {
            break;
        }
        pos += 12 + length;
    }
    if (!haveHeader || idat.empty() || pos + 12 > n) return Fail(error, "truncated or damaged PNG");
    int channels = colourType == 0   ? 1
                   : colourType == 2 ? 3
                   : colourType == 4 ? 2
                   : colourType == 6 ? 4
                                     : 0;
    if (channels == 0 || (depth != 8 && depth != 16) || interlace != 0 || raw.width <= 0 ||
        raw.height <= 0) {
        unsupported = true;
        return false;
    }
    std::size_t bytesPerSample = depth / 8, bpp = channels * bytesPerSample;
    std::size_t rowBytes = bpp * raw.width;
    if (rowBytes > (std::size_t(1) << 31) / raw.height) return Fail(error, "PNG too large");
    std::vector<unsigned char> data((rowBytes + 1) * raw.height);
    uLongf size = data.size();
    if (uncompress(data.data(), &size, reinterpret_cast<const Bytef*>(idat.data()), idat.size()) !=
            Z_OK ||
        size != data.size())
        return Fail(error, "damaged PNG image data");

    std::vector<unsigned char> prev(rowBytes, 0), cur(rowBytes);
    raw.rgb.resize(static_cast<std::size_t>(raw.width) * raw.height * 3);
    double scale = 1.0 / (depth == 16 ? 65535.0 : 255.0);
    for (int y = 0; y < raw.height; ++y) {
        const unsigned char* in = &data[(rowBytes + 1) * y];
        int filter = in[0];
        for (std::size_t i = 0; i < rowBytes; ++i) {
            int a = i >= bpp ? cur[i - bpp] : 0, b = prev[i], c = i >= bpp ? prev[i - bpp] : 0;
            int predictor = filter == 0   ? 0
                            : filter == 1 ? a
                            : filter == 2 ? b
                            : filter == 3 ? (a + b) / 2
                            : filter == 4 ? Paeth(a, b, c)
                                          : -1;
            if (predictor < 0) return Fail(error, "bad PNG filter");
            cur[i] = static_cast<unsigned char>(in[1 + i] + predictor);
        }
        for (int x = 0; x < raw.width; ++x)
            for (int ch = 0; ch < 3; ++ch) {
                int source = channels >= 3 ? ch : 0;
                const unsigned char* s = &cur[x * bpp + source * bytesPerSample];
                unsigned v = depth == 16 ? (unsigned(s[0]) << 8) | s[1] : s[0];
                raw.rgb[(static_cast<std::size_t>(y) * raw.width + x) * 3 + ch] =
                    static_cast<float>(v * scale);
            }
        std::swap(prev, cur);
    }
    raw.curve = Curve::Srgb;
    raw.bits = depth == 8 ? 8 : 0;
    if (!srgb && fileGamma > 0.0 && std::abs(fileGamma - 0.45455) > 1e-4) {
        raw.curve = Curve::Power;
        raw.gamma = static_cast<float>(1.0 / fileGamma);
    }
    return true;
}

// ------------------------------------------------------------------ PPM

void WritePpm(FileSink& out, const Image& image, bool sixteen) {
    out.Write("P6\n" + std::to_string(image.width) + " " + std::to_string(image.height) + "\n" +
              (sixteen ? "65535" : "255") + "\n");
    std::vector<unsigned char> row(static_cast<std::size_t>(image.width) * (sixteen ? 6 : 3));
    for (int y = 0; y < image.height; ++y) {
        QuantizeRow(image, y, sixteen, row.data());
        out.Write(row.data(), row.size());
    }
}

bool DecodePpm(const std::string& file, RawImage& raw, std::string* error) {
    std::size_t pos = 2;
    auto number = [&](long& v) {
        for (;;) {
            while (pos < file.size() && std::isspace(static_cast<unsigned char>(file[pos]))) ++pos;
            if (pos < file.size() && file[pos] == '#') {
                while (pos < file.size() && file[pos] != '\n') ++pos;
                continue;
            }
            break;
        }
        std::size_t start = pos;
        while (pos < file.size() && std::isdigit(static_cast<unsigned char>(file[pos]))) ++pos;
        if (pos == start || pos - start > 9) return false;
        v = std::stol(file.substr(start, pos - start));
        return true;
    };
    long w = 0, h = 0, maxValue = 0;
    if (!number(w) || !number(h) || !number(maxValue) || w <= 0 || h <= 0 || maxValue <= 0 ||
        maxValue > 65535 || pos >= file.size())
        return Fail(error, "bad PPM header");
    ++pos;  // the single whitespace byte before the samples
    int channels = file[1] == '6' ? 3 : 1;
    std::size_t bytes = maxValue > 255 ? 2 : 1;
    std::size_t need = static_cast<std::size_t>(w) * h * channels * bytes;
    if (w > 1 << 16 || h > 1 << 16 || file.size() - pos < need) return Fail(error, "truncated PPM");
    const unsigned char* s = reinterpret_cast<const unsigned char*>(file.data()) + pos;
    raw.width = static_cast<int>(w);
    raw.height = static_cast<int>(h);
    raw.rgb.resize(static_cast<std::size_t>(w) * h * 3);
    for (std::size_t i = 0; i < static_cast<std::size_t>(w) * h; ++i)
        for (int ch = 0; ch < 3; ++ch) {
            std::size_t k = (i * channels + (channels == 3 ? ch : 0)) * bytes;
            unsigned v = bytes == 2 ? (unsigned(s[k]) << 8) | s[k + 1] : s[k];
            raw.rgb[i * 3 + ch] = static_cast<float>(v / static_cast<double>(maxValue));
        }
    raw.curve = Curve::Srgb;
    raw.bits = maxValue == 255 ? 8 : 0;
    return true;
}

// ------------------------------------------------------------------ files

bool ReadFile(const std::string& path, std::string& bytes) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return false;
    bytes.assign(std::istreambuf_iterator<char>(in), {});
    return !in.bad();
}

bool ReadRaw(const std::string& path, RawImage& raw, std::string* error) {
    std::string bytes;
    if (!ReadFile(path, bytes)) return Fail(error, "cannot open file");
    if (bytes.size() >= 8 && bytes.compare(0, 8, "\x89PNG\r\n\x1a\n", 8) == 0) {
        bool unsupported = false;
        if (DecodePng(bytes, raw, unsupported, error)) return true;
        if (!unsupported) return false;
    } else if (bytes.size() > 2 && bytes[0] == 'P' && (bytes[1] == '6' || bytes[1] == '5')) {
        return DecodePpm(bytes, raw, error);
    }
    return OiioRead(path, raw, error);
}

/// A name in the target's folder (so the rename is atomic on one file system) that no other
/// writer in this or another process uses at the same time.
fs::path TemporaryPath(const fs::path& target) {
    static std::atomic<unsigned> counter{0};
    std::string name = "." + target.filename().string() + ".snell-" + std::to_string(getpid()) +
                       "-" + std::to_string(counter++) + ".tmp";
    return target.parent_path().empty() ? fs::path(name) : target.parent_path() / name;
}

}  // namespace

ImageFormat ParseImageFormat(const std::string& name) {
    std::string n = Lower(name);
    if (!n.empty() && n[0] == '.') n.erase(0, 1);
    if (n == "png") return ImageFormat::Png;
    if (n == "exr" || n == "openexr") return ImageFormat::Exr;
    if (n == "ppm" || n == "pnm") return ImageFormat::Ppm;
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

namespace {

/// Exact 8-bit sRGB quantisation without a pow per channel (writing a 640x480 PNG spent half
/// its time in pow): `steps[k]` is the linear value where the rounded code reaches k + 1, and a
/// table indexed by the float's exponent and top 8 mantissa bits (buckets 0.4% wide, narrower
/// than any code step) gives a code at most one below the answer.
class Srgb8 {
  public:
    Srgb8() {
        for (int k = 0; k < 255; ++k) steps[k] = DecodeSrgb((k + 0.5) / 255.0);
        for (std::size_t i = 0; i < start.size(); ++i) {
            std::uint32_t bits = (kLowBits >> 15 << 15) + (static_cast<std::uint32_t>(i) << 15);
            float lo;
            std::memcpy(&lo, &bits, sizeof lo);
            start[i] = static_cast<std::uint8_t>(Search(lo));
        }
    }
    unsigned operator()(double v) const {
        if (!(v > 0.0)) return 0;
        if (v >= 1.0) return 255;
        float f = static_cast<float>(v);
        std::uint32_t bits;
        std::memcpy(&bits, &f, sizeof bits);
        if (bits < kLowBits) return Search(v);
        unsigned q = start[(bits >> 15) - (kLowBits >> 15)];
        while (q < 255 && v >= steps[q]) ++q;
        return q;
    }

  private:
    static constexpr std::uint32_t kLowBits = 0x38800000u;  // 2^-14: below, search directly
    unsigned Search(double v) const {
        return static_cast<unsigned>(std::upper_bound(steps.begin(), steps.end(), v) -
                                     steps.begin());
    }
    std::array<double, 255> steps{};
    std::array<std::uint8_t, (0x3f800000u - kLowBits) / (1u << 15)> start{};
};

}  // namespace

unsigned QuantizeSrgb(double linear, unsigned maxValue) {
    if (maxValue == 255) {
        static const Srgb8 quantize;
        return quantize(linear);
    }
    return static_cast<unsigned>(std::lround(EncodeSrgb(linear) * maxValue));
}

bool WriteImage(const std::string& path, const Image& image, const WriteOptions& options,
                std::string* error) {
    auto fail = [&](const std::string& why) {
        return Fail(error, "cannot write '" + path + "': " + why);
    };
    if (image.width <= 0 || image.height <= 0 ||
        image.pixels.size() != static_cast<std::size_t>(image.width) * image.height)
        return fail("the image is empty or inconsistent");
    ImageFormat format =
        options.format == ImageFormat::FromExtension ? FormatOfPath(path) : options.format;
    if (format == ImageFormat::FromExtension) format = ImageFormat::Png;
    bool sixteen = options.bits == 16 && format != ImageFormat::Exr;
    std::size_t n = image.pixels.size() * 3;

    fs::path target(path);
    fs::path temp = TemporaryPath(target);
    std::string why;
    bool ok = false;
    if (format == ImageFormat::Png || format == ImageFormat::Ppm) {
        std::FILE* f = std::fopen(temp.string().c_str(), "wb");
        if (!f) return fail(std::strerror(errno));
        FileSink out(f);
        ok = true;
        if (format == ImageFormat::Ppm)
            WritePpm(out, image, sixteen);
        else
            ok = WritePng(out, image, sixteen, &why);
        ok = out.Close(ok ? &why : nullptr) && ok;
    } else {
        // OpenImageIO takes whole images: float for EXR, 8/16-bit sRGB in memory order for TIFF.
        std::vector<float> linear;
        std::vector<unsigned char> samples8;
        std::vector<std::uint16_t> samples16;
        if (format == ImageFormat::Exr) {
            linear.resize(n);
            for (std::size_t i = 0; i < image.pixels.size(); ++i)
                for (int c = 0; c < 3; ++c) linear[i * 3 + c] = image.pixels[i][c];
        } else if (sixteen) {
            samples16.resize(n);
            for (std::size_t i = 0; i < n; ++i)
                samples16[i] =
                    static_cast<std::uint16_t>(QuantizeSrgb(image.pixels[i / 3][i % 3], 65535));
        } else {
            samples8.resize(n);
            for (std::size_t i = 0; i < n; ++i)
                samples8[i] =
                    static_cast<unsigned char>(QuantizeSrgb(image.pixels[i / 3][i % 3], 255));
        }
        const void* data = format == ImageFormat::Exr ? static_cast<const void*>(linear.data())
                           : sixteen                  ? static_cast<const void*>(samples16.data())
                                                      : static_cast<const void*>(samples8.data());
        int type = format == ImageFormat::Exr ? 2 : sixteen ? 1 : 0;
        ok = OiioWrite(temp.string(), format == ImageFormat::Exr ? "openexr" : "tiff", image.width,
                       image.height, type, data, format == ImageFormat::Exr ? "Linear" : "sRGB",
                       &why);
        if (ok) {
            // OpenImageIO's writers do not all notice a short write (a full disk, a file-size
            // limit) and close "successfully": reading the file back is the one sure check.
            RawImage back;
            std::string ignored;
            ok = OiioRead(temp.string(), back, &ignored) && back.width == image.width &&
                 back.height == image.height;
            if (ok && format == ImageFormat::Exr)
                ok = std::memcmp(back.rgb.data(), linear.data(), n * sizeof(float)) == 0;
            if (!ok) why = "the written file does not read back (disk full or file too large?)";
        }
    }
    std::error_code ec;
    if (!ok) {
        fs::remove(temp, ec);
        return fail(why.empty() ? "write failed" : why);
    }
    fs::rename(temp, target, ec);
    if (ec) {
        std::error_code ignored;
        fs::remove(temp, ignored);
        return fail(ec.message());
    }
    return true;
}

bool ReadImage(const std::string& path, Image& image, std::string* error) {
    RawImage raw;
    std::string why;
    if (!ReadRaw(path, raw, &why)) return Fail(error, "cannot read '" + path + "': " + why);
    image.width = raw.width;
    image.height = raw.height;
    image.pixels.resize(static_cast<std::size_t>(raw.width) * raw.height);
    std::array<float, 256> decode8{};  // 8-bit sRGB files: one table instead of a pow a value
    if (raw.bits == 8 && raw.curve == Curve::Srgb)
        for (int k = 0; k < 256; ++k) decode8[k] = static_cast<float>(DecodeSrgb(k / 255.0));
    for (std::size_t i = 0; i < image.pixels.size(); ++i)
        for (int c = 0; c < 3; ++c) {
            float v = raw.rgb[i * 3 + c];
            switch (raw.curve) {
                case Curve::Linear:
                    break;
                case Curve::Srgb:
                    v = raw.bits == 8 ? decode8[static_cast<int>(std::lround(v * 255.0f))]
                                      : static_cast<float>(DecodeSrgb(v));
                    break;
                case Curve::Power:
                    v = v > 0.0f ? std::pow(v, raw.gamma) : 0.0f;
                    break;
            }
            image.pixels[i][c] = v;
        }
    return true;
}

}  // namespace snell::render
