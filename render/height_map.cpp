#include "render/height_map.h"

#include "function/program.h"

#include <spng.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <memory>

namespace snell::render {

namespace {

/// A decoded image before it becomes heights: samples per pixel as integers, top row first.
struct RawImage {
    int width = 0, height = 0, channels = 1, maxValue = 255;
    bool indexed = false;
    std::vector<std::uint32_t> samples;  ///< width * height * channels

    std::uint32_t At(int x, int y, int c) const {
        return samples[(static_cast<std::size_t>(y) * width + x) * channels + c];
    }
};

bool ReadFile(const std::string& path, std::vector<unsigned char>* bytes, std::string* error) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        *error = "cannot open '" + path + "'";
        return false;
    }
    bytes->assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    return true;
}

bool DecodePng(const std::vector<unsigned char>& bytes, RawImage* img, std::string* error) {
    std::unique_ptr<spng_ctx, void (*)(spng_ctx*)> ctx(spng_ctx_new(0), spng_ctx_free);
    spng_ihdr ihdr{};
    std::size_t size = 0;
    int rc = spng_set_png_buffer(ctx.get(), bytes.data(), bytes.size());
    if (!rc) rc = spng_get_ihdr(ctx.get(), &ihdr);
    if (!rc) rc = spng_decoded_image_size(ctx.get(), SPNG_FMT_RAW, &size);
    std::vector<unsigned char> out(size);
    if (!rc) rc = spng_decode_image(ctx.get(), out.data(), out.size(), SPNG_FMT_RAW, 0);
    if (rc) {
        *error = std::string("not a readable PNG file: ") + spng_strerror(rc);
        return false;
    }
    static const int kChannels[] = {1, 0, 3, 1, 2, 0, 4};
    img->width = static_cast<int>(ihdr.width);
    img->height = static_cast<int>(ihdr.height);
    img->channels = ihdr.color_type <= 6 ? kChannels[ihdr.color_type] : 0;
    img->indexed = ihdr.color_type == SPNG_COLOR_TYPE_INDEXED;
    int depth = ihdr.bit_depth;
    img->maxValue = (1 << depth) - 1;
    if (img->channels == 0 || img->width <= 0 || img->height <= 0) {
        *error = "unsupported PNG colour type";
        return false;
    }
    std::size_t rowBytes = (static_cast<std::size_t>(img->width) * img->channels * depth + 7) / 8;
    img->samples.resize(static_cast<std::size_t>(img->width) * img->height * img->channels);
    std::size_t k = 0;
    for (int y = 0; y < img->height; ++y) {
        const unsigned char* row = out.data() + y * rowBytes;
        for (int s = 0; s < img->width * img->channels; ++s) {
            std::uint32_t v;
            if (depth == 16) {
                v = static_cast<std::uint32_t>(row[2 * s] << 8 | row[2 * s + 1]);
            } else {
                std::size_t bit = static_cast<std::size_t>(s) * depth;
                v = (row[bit / 8] >> (8 - depth - bit % 8)) & ((1u << depth) - 1);
            }
            img->samples[k++] = v;
        }
    }
    return true;
}

/// PGM/PPM (P2, P3, P5, P6).
bool DecodePnm(const std::vector<unsigned char>& bytes, RawImage* img, std::string* error) {
    std::size_t pos = 0;
    auto skip = [&]() {
        while (pos < bytes.size()) {
            if (bytes[pos] == '#')
                while (pos < bytes.size() && bytes[pos] != '\n') ++pos;
            else if (std::isspace(bytes[pos]))
                ++pos;
            else
                break;
        }
    };
    auto number = [&](long* v) {
        skip();
        if (pos >= bytes.size() || !std::isdigit(bytes[pos])) return false;
        *v = 0;
        while (pos < bytes.size() && std::isdigit(bytes[pos]) && *v < 1000000)
            *v = *v * 10 + (bytes[pos++] - '0');
        return true;
    };
    if (bytes.size() < 3 || bytes[0] != 'P' || !std::strchr("2356", bytes[1])) {
        *error = "not a PGM or PPM file (P2, P3, P5 or P6)";
        return false;
    }
    char kind = static_cast<char>(bytes[1]);
    pos = 2;
    long w, h, maxv;
    if (!number(&w) || !number(&h) || !number(&maxv) || w <= 0 || h <= 0 || maxv <= 0 ||
        maxv > 65535) {
        *error = "bad PGM/PPM header";
        return false;
    }
    img->width = static_cast<int>(w);
    img->height = static_cast<int>(h);
    img->channels = kind == '3' || kind == '6' ? 3 : 1;
    img->maxValue = static_cast<int>(maxv);
    std::size_t n = static_cast<std::size_t>(w) * h * img->channels;
    img->samples.resize(n);
    bool binary = kind == '5' || kind == '6';
    if (binary) ++pos;  // the single whitespace after maxval
    int bytesPer = maxv > 255 ? 2 : 1;
    for (std::size_t k = 0; k < n; ++k) {
        long v = 0;
        if (binary) {
            if (pos + bytesPer > bytes.size()) break;
            v = bytesPer == 2 ? (bytes[pos] << 8 | bytes[pos + 1]) : bytes[pos];
            pos += bytesPer;
        } else if (!number(&v)) {
            break;
        }
        img->samples[k] = static_cast<std::uint32_t>(std::min(v, maxv));
    }
    return true;
}

/// TGA: uncompressed or RLE, colour-mapped (1, 9), true-colour (2, 10), grey (3, 11).
bool DecodeTga(const std::vector<unsigned char>& b, RawImage* img, std::string* error) {
    if (b.size() < 18) {
        *error = "not a TGA file";
        return false;
    }
    int idLength = b[0], type = b[2];
    int mapLength = b[5] | b[6] << 8, mapBits = b[7];
    int w = b[12] | b[13] << 8, h = b[14] | b[15] << 8, bpp = b[16], desc = b[17];
    int base = type & ~8;
    if ((base != 1 && base != 2 && base != 3) || w <= 0 || h <= 0 ||
        (base == 2 && bpp != 24 && bpp != 32) || (base != 2 && bpp != 8)) {
        *error = "unsupported TGA type (8-bit grey or palette, 24/32-bit colour)";
        return false;
    }
    img->width = w;
    img->height = h;
    img->indexed = base == 1;
    img->channels = base == 2 ? 3 : 1;
    int bytesPer = bpp / 8;
    std::size_t pos = 18 + idLength + (b[1] ? static_cast<std::size_t>(mapLength) * ((mapBits + 7) / 8) : 0);
    std::vector<unsigned char> pixels(static_cast<std::size_t>(w) * h * bytesPer);
    std::size_t k = 0;
    while (k < pixels.size() && pos < b.size()) {
        int count = 1;
        bool repeat = false;
        if (type & 8) {
            repeat = b[pos] & 0x80;
            count = (b[pos] & 0x7f) + 1;
            ++pos;
        }
        for (int c = 0; c < count && k < pixels.size(); ++c) {
            for (int i = 0; i < bytesPer; ++i)
                pixels[k++] = pos + i < b.size() ? b[pos + i] : 0;
            if (!repeat || c + 1 == count) pos += bytesPer;
        }
    }
    img->samples.resize(static_cast<std::size_t>(w) * h * img->channels);
    bool topFirst = desc & 0x20;
    for (int y = 0; y < h; ++y) {
        int row = topFirst ? y : h - 1 - y;
        for (int x = 0; x < w; ++x) {
            const unsigned char* p = &pixels[(static_cast<std::size_t>(row) * w + x) * bytesPer];
            std::uint32_t* out = &img->samples[(static_cast<std::size_t>(y) * w + x) * img->channels];
            if (base == 2) {
                out[0] = p[2];  // stored blue, green, red
                out[1] = p[1];
                out[2] = p[0];
            } else {
                out[0] = p[0];
            }
        }
    }
    return true;
}

std::uint16_t HeightOf(const RawImage& img, int x, int y) {
    if (img.indexed) return static_cast<std::uint16_t>(std::min<std::uint32_t>(img.At(x, y, 0), 255) * 256);
    bool colour = img.channels >= 3;
    if (img.maxValue <= 255) {
        if (colour) return static_cast<std::uint16_t>(img.At(x, y, 0) * 256 + img.At(x, y, 1));
        return static_cast<std::uint16_t>(img.At(x, y, 0) * 65535 / img.maxValue);
    }
    double scale = 65535.0 / img.maxValue;
    if (!colour) return static_cast<std::uint16_t>(std::lround(img.At(x, y, 0) * scale));
    double grey = 0.299 * img.At(x, y, 0) + 0.587 * img.At(x, y, 1) + 0.114 * img.At(x, y, 2);
    return static_cast<std::uint16_t>(std::min(65535.0, std::floor(grey * scale)));
}

bool SampleFunction(const scene::HeightField& hf, HeightGrid* grid) {
    int w = grid->width = hf.functionWidth, d = grid->depth = hf.functionHeight;
    grid->values.resize(static_cast<std::size_t>(w) * d);
    for (int row = 0; row < d; ++row) {
        for (int i = 0; i < w; ++i) {
            double v = hf.function->Eval3(static_cast<double>(i) / (w - 1),
                                          static_cast<double>(row) / (d - 1), 0.0);
            double scaled = std::isfinite(v) ? std::clamp(v * 65535.0, -1e15, 1e15) : 0.0;
            // POV-Ray converts through an integer: values beyond [0, 1] wrap around.
            auto wrapped = static_cast<std::uint16_t>(static_cast<std::int64_t>(scaled) & 0xffff);
            grid->values[static_cast<std::size_t>(d - 1 - row) * w + i] = wrapped;
        }
    }
    return true;
}

}  // namespace

bool LoadHeightGrid(const scene::HeightField& hf, HeightGrid* grid, std::string* error) {
    if (hf.function) return SampleFunction(hf, grid);
    std::vector<unsigned char> bytes;
    if (!ReadFile(hf.resolvedPath.empty() ? hf.path : hf.resolvedPath, &bytes, error))
        return false;
    RawImage img;
    bool ok = hf.format == "png"                     ? DecodePng(bytes, &img, error)
              : hf.format == "pgm" || hf.format == "ppm" ? DecodePnm(bytes, &img, error)
              : hf.format == "tga"                   ? DecodeTga(bytes, &img, error)
                                                     : (*error = "height_field from " + hf.format +
                                                                 " files is not supported",
                                                        false);
    if (!ok) return false;
    if (img.width < 2 || img.height < 2) {
        *error = "a height field image needs at least 2 x 2 pixels";
        return false;
    }
    grid->width = img.width;
    grid->depth = img.height;
    grid->values.resize(static_cast<std::size_t>(img.width) * img.height);
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x)
            grid->values[static_cast<std::size_t>(img.height - 1 - y) * img.width + x] =
                HeightOf(img, x, y);
    return true;
}

}  // namespace snell::render
