// The OpenImageIO side of image textures, built as a module (libsnell_texture_oiio.so) that
// image_texture.cpp loads with dlopen when a scene first needs an image: Debian 12's
// libOpenImageIO drags in about 260 shared libraries (~0.2 s of start-up and ~120 MB per run),
// which scenes without image maps should not pay. See image_texture.h for what it does.

#include "render/texture/image_texture_backend.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/texture.h>
#include <glm/vec4.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string_view>
#include <system_error>
#include <unistd.h>
#include <vector>

namespace snell::render {

namespace fs = std::filesystem;

namespace {

/// POV-Ray adds EPSILON (1e-10) to texel coordinates before taking the nearest texel.
constexpr double kPovEpsilon = 1e-10;
/// Bump to invalidate every cached texture when the decoding or layout changes.
constexpr std::string_view kCacheVersion = "snell-texture-cache-1";
/// Images above this many pixels are cached as half floats (8 instead of 16 bytes a texel).
constexpr long long kHalfAbovePixels = 4LL << 20;
/// Nearest-texel and bilinear footprints up to this many texels wide are box-filtered exactly
/// (up to 6x6 texels) instead of through the MIP maps, see Lookup().
constexpr double kExactBoxTexels = 4.0;
/// Alpha below this is treated as fully transparent when un-premultiplying.
constexpr double kMinAlpha = 1e-6;
/// OpenImageIO's MIP filters, given one pixel's derivatives, average over about 1.25 times the
/// pixel's box: against 32-40x supersampled point lookups (horizon plane at two tilts, random
/// footprints of 2.5-40 texels) the error is lowest with the derivatives scaled by 0.75-0.85,
/// and 0.8 beats 1.0 by 10-15% in every case.
constexpr float kOiioWidthScale = 0.8f;

enum class Transfer { Linear, Srgb, Power };

struct Decoding {
    Transfer transfer = Transfer::Srgb;
    double gamma = 1.0;  ///< for Transfer::Power: linear = code^gamma
};

double SrgbToLinear(double c) {
    if (c <= 0.04045) return c / 12.92;
    return std::pow((c + 0.055) / 1.055, 2.4);
}

/// POV-Ray 3.7 decodes integer images with their file gamma, sRGB when none is recorded, and
/// treats float formats as linear. OpenImageIO reports what the file says in oiio:ColorSpace
/// ("sRGB", "Linear", "GammaCorrected"/"Gamma2.2" with oiio:Gamma).
Decoding DecodingOf(const OIIO::ImageSpec& spec) {
    Decoding d;
    auto base = spec.format.basetype;
    if (base == OIIO::TypeDesc::FLOAT || base == OIIO::TypeDesc::HALF ||
        base == OIIO::TypeDesc::DOUBLE) {
        d.transfer = Transfer::Linear;
        return d;
    }
    std::string cs = spec.get_string_attribute("oiio:ColorSpace");
    std::string lower = cs;
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
    if (lower == "linear" || lower == "scene_linear" || lower.rfind("lin_", 0) == 0) {
        d.transfer = Transfer::Linear;
    } else if (lower.find("gamma") != std::string::npos) {
        double g = spec.get_float_attribute("oiio:Gamma", 0.0f);
        if (!(g > 0.0)) {
            // "Gamma2.2": the number follows the word.
            g = std::atof(cs.c_str() + std::min<std::size_t>(cs.size(), 5));
        }
        if (!(g > 0.0) || !std::isfinite(g)) g = 2.2;
        d.transfer = std::abs(g - 1.0) < 1e-6 ? Transfer::Linear : Transfer::Power;
        d.gamma = g;
    }
    return d;
}

double Decode(const Decoding& d, double code) {
    code = std::isfinite(code) ? code : 0.0;
    switch (d.transfer) {
        case Transfer::Linear:
            return code;
        case Transfer::Srgb:
            return SrgbToLinear(code);
        case Transfer::Power:
            return code <= 0.0 ? 0.0 : std::pow(code, d.gamma);
    }
    return code;
}

std::uint64_t Fnv1a(std::string_view text) {
    std::uint64_t h = 1469598103934665603ULL;
    for (unsigned char c : text) {
        h ^= c;
        h *= 1099511628211ULL;
    }
    return h;
}

std::string Hex(std::uint64_t v) {
    static const char* digits = "0123456789abcdef";
    std::string s(16, '0');
    for (int i = 15; i >= 0; --i, v >>= 4) s[i] = digits[v & 15];
    return s;
}

/// Cache directories to try, in order: the option, else the environment's and the user's
/// cache locations, then a per-user directory under the system's temporary directory (so a
/// read-only home still renders).
std::vector<std::string> CacheDirCandidates(const std::string& chosen) {
    if (!chosen.empty()) return {chosen};
    std::vector<std::string> dirs;
    if (const char* env = std::getenv("SNELL_TEXTURE_CACHE"); env && *env) dirs.push_back(env);
    if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg)
        dirs.push_back((fs::path(xdg) / "snell" / "textures").string());
    if (const char* home = std::getenv("HOME"); home && *home)
        dirs.push_back((fs::path(home) / ".cache" / "snell" / "textures").string());
    std::error_code ec;
    fs::path tmp = fs::temp_directory_path(ec);
    dirs.push_back(
        ((ec ? fs::path("/tmp") : tmp) / ("snell-textures-" + std::to_string(::getuid())))
            .string());
    return dirs;
}

/// Creates the first usable (writable) directory among the candidates.
bool UsableCacheDir(const std::vector<std::string>& candidates, std::string* dir,
                    std::string* error) {
    for (const std::string& candidate : candidates) {
        std::error_code ec;
        fs::create_directories(candidate, ec);
        if (!ec && ::access(candidate.c_str(), W_OK | X_OK) == 0) {
            *dir = candidate;
            return true;
        }
        *error = "cannot use the texture cache directory '" + candidate +
                 "': " + (ec ? ec.message() : std::string("not writable"));
    }
    return false;
}

OIIO::TextureOpt::Wrap ToOiio(ImageWrap w) {
    switch (w) {
        case ImageWrap::Periodic:
            return OIIO::TextureOpt::WrapPeriodic;
        case ImageWrap::Clamp:
            return OIIO::TextureOpt::WrapClamp;
        case ImageWrap::Clear:
            return OIIO::TextureOpt::WrapBlack;
    }
    return OIIO::TextureOpt::WrapBlack;
}

/// A derivative in texture units, limited to the whole texture (the coarsest MIP level is
/// the right answer for anything wider). NaN means "unknown": no filtering on that term.
float ClampDerivative(double d) {
    if (std::isnan(d)) return 0.0f;
    return static_cast<float>(std::clamp(d, -1.0, 1.0));
}

/// Reduces a coordinate on a periodic axis to [0, 1) in double before it becomes a float:
/// at u = 1e6 a float has no texel resolution left.
double Reduce(double c) {
    double r = c - std::floor(c);
    return r >= 1.0 ? 0.0 : r;
}

/// POV-Ray 3.7's map_pos for one axis: texel coordinate in [0, n) with its EPSILON, the
/// truncation-based repeat, and the flip of image rows. Returns false when `once` puts the
/// point off the map.
bool PovTexelCoordinate(double c, int n, bool once, bool flip, double* out) {
    // The projections test the raw coordinate first (planar_image_map: x < 0 || x > 1),
    // map_pos tests it again after adding EPSILON (so c = 1 exactly is off the map too).
    if (once && !(c >= 0.0 && c <= 1.0)) return false;
    if (!std::isfinite(c)) return false;
    double size = n;
    double scaled = c * size;
    if (!std::isfinite(scaled)) scaled = Reduce(c) * size;  // |c| near DBL_MAX
    double x = std::fmod(scaled, size) + kPovEpsilon;
    double xx = x / size;
    if (once && (xx > 1.0 || xx < 0.0)) return false;
    x -= std::trunc(xx) * size;
    if (flip) x = size - x;
    if (x < 0.0)
        x += size;
    else if (x >= size)
        x -= size;
    if (!std::isfinite(x)) return false;
    *out = std::clamp(x, 0.0, std::nextafter(size, 0.0));
    return true;
}

/// Most texels per axis the exact box filter below takes (a box of kExactBoxTexels texels
/// under bilinear reconstruction touches at most kExactBoxTexels + 2 of them).
constexpr int kMaxBoxTexels = 6;

/// Integral of the unit tent (1 - |x|) on [-1, 1] from -1 to u.
double TentIntegral(double u) {
    u = std::clamp(u, -1.0, 1.0);
    return u <= 0.0 ? 0.5 * (1.0 + u) * (1.0 + u) : 1.0 - 0.5 * (1.0 - u) * (1.0 - u);
}

/// The texel columns (or rows) whose reconstruction a box [centre - half, centre + half] (in
/// texel units, texel k centred at k + 0.5) averages, with their weights: the overlap of the
/// box with texel k for nearest-texel reconstruction, the integral of texel k's tent over the
/// box for bilinear. This is the box average of the reconstructed image that supersampled
/// point lookups converge to. Returns the count (at most kMaxBoxTexels) and the first texel.
int BoxTexels(double centre, double half, bool bilinear, double* first,
              double weights[kMaxBoxTexels]) {
    if (!bilinear) {
        if (!(half > 0.0)) {
            *first = std::floor(centre);
            weights[0] = 1.0;
            return 1;
        }
        double lo = centre - half, hi = centre + half;
        double k0 = std::floor(lo);
        int count = 0;
        for (double k = k0; k < hi && count < kMaxBoxTexels; k += 1.0, ++count)
            weights[count] = (std::min(hi, k + 1.0) - std::max(lo, k)) / (hi - lo);
        *first = k0;
        return std::max(count, 1);
    }
    double k0 = std::floor(centre - half - 0.5);
    if (!(half > 1e-9)) {  // a point: the two bilinear weights
        double f = centre - 0.5 - k0;
        *first = k0;
        weights[0] = 1.0 - f;
        weights[1] = f;
        return 2;
    }
    double lo = centre - half, hi = centre + half;
    int count = 0;
    for (double k = k0; k - 0.5 < hi && count < kMaxBoxTexels; k += 1.0, ++count) {
        double c = k + 0.5;
        weights[count] = (TentIntegral(hi - c) - TentIntegral(lo - c)) / (hi - lo);
    }
    *first = k0;
    return std::max(count, 1);
}

}  // namespace

class OiioBackend final : public ImageTextureBackend {
  public:
    struct Image {
        std::string source;
        std::string cacheFile;
        OIIO::TextureSystem::TextureHandle* handle = nullptr;
        int width = 0;
        int height = 0;
        glm::dvec3 meanRgb{0.0};
        double meanAlpha = 0.0;
    };

    ImageTextureOptions options;
    std::vector<std::string> cacheCandidates;
    std::string cacheDir;  ///< chosen on the first Load
    OIIO::TextureSystem* ts = nullptr;
    std::vector<Image> images;

    explicit OiioBackend(ImageTextureOptions o) : options(std::move(o)) {
        cacheCandidates = CacheDirCandidates(options.cacheDir);
        // The process-wide shared system. A private one would be cleaner, but OpenImageIO 2.4
        // frees it through the wrong type in TextureSystem::destroy (AddressSanitizer reports
        // new-delete-type-mismatch); cache files have unique names, so sharing is harmless
        // and lets successive renders of one process (`snell converge`) reuse loaded tiles.
        ts = OIIO::TextureSystem::create(true);
        ts->attribute("automip", 1);  // only as a fallback; the cached files carry MIP levels
        ts->attribute("gray_to_rgb", 1);
    }
    ~OiioBackend() override {
        // Release our hold on the shared system (it outlives us; see the constructor).
        if (ts) OIIO::TextureSystem::destroy(ts);
    }

    int Load(const std::string& path, std::string* error) override;
    int Width(int id) const override { return images.at(id).width; }
    int Height(int id) const override { return images.at(id).height; }
    glm::dvec3 MeanRgb(int id) const override { return images.at(id).meanRgb; }
    double MeanAlpha(int id) const override { return images.at(id).meanAlpha; }
    const std::string& CacheFile(int id) const override { return images.at(id).cacheFile; }
    std::string CacheDir() const override {
        return cacheDir.empty() ? cacheCandidates.front() : cacheDir;
    }
    ImageSample Lookup(int id, const ImageLookup& lookup) const override;

  private:
    bool BuildCache(const std::string& source, const std::string& target, std::string* error);
    bool Open(Image& image, std::string* error);
    glm::dvec4 Fetch(const Image& image, OIIO::TextureOpt& opt, double s, double t, float dsdx,
                     float dtdx, float dsdy, float dtdy) const;
};

bool OiioBackend::BuildCache(const std::string& source, const std::string& target,
                             std::string* error) {
    OIIO::ImageSpec readConfig;
    // Read straight alpha: colour decoding applies to unpremultiplied values.
    readConfig.attribute("oiio:UnassociatedAlpha", 1);
    OIIO::ImageBuf src(source, 0, 0, nullptr, &readConfig);
    if (!src.read(0, 0, true, OIIO::TypeDesc::FLOAT)) {
        std::string why = src.geterror();
        *error = why.empty() ? "cannot read the image" : why;
        return false;
    }
    const OIIO::ImageSpec& spec = src.spec();
    int w = spec.width, h = spec.height, nch = spec.nchannels;
    if (w <= 0 || h <= 0 || nch <= 0) {
        *error = "the image has no pixels";
        return false;
    }
    // The buffer was converted to float on reading; the file's own format decides.
    Decoding decoding = DecodingOf(src.nativespec());
    int alphaChannel = spec.alpha_channel;
    if (alphaChannel < 0 && nch == 2) alphaChannel = 1;  // grey + alpha
    bool grey = nch < 3;
    std::vector<float> in(static_cast<std::size_t>(w) * h * nch);
    if (!src.get_pixels(src.roi(), OIIO::TypeDesc::FLOAT, in.data())) {
        *error = src.geterror();
        return false;
    }
    double invGamma = options.workingGamma > 0.0 && std::isfinite(options.workingGamma)
                          ? 1.0 / options.workingGamma
                          : 1.0;
    std::vector<float> out(static_cast<std::size_t>(w) * h * 4);
    double sum[4] = {0, 0, 0, 0};
    for (std::size_t i = 0, n = static_cast<std::size_t>(w) * h; i < n; ++i) {
        const float* px = &in[i * nch];
        double a = alphaChannel >= 0 ? std::clamp<double>(px[alphaChannel], 0.0, 1.0) : 1.0;
        if (!std::isfinite(a)) a = 1.0;
        for (int c = 0; c < 3; ++c) {
            double code = px[grey ? 0 : c];
            double lin = std::max(Decode(decoding, code), 0.0);
            if (invGamma != 1.0) lin = std::pow(lin, invGamma);
            if (!std::isfinite(lin)) lin = 0.0;
            out[i * 4 + c] = static_cast<float>(lin * a);
            sum[c] += out[i * 4 + c];
        }
        out[i * 4 + 3] = static_cast<float>(a);
        sum[3] += a;
    }
    OIIO::ImageSpec linearSpec(w, h, 4, OIIO::TypeDesc::FLOAT);
    linearSpec.channelnames = {"R", "G", "B", "A"};
    linearSpec.alpha_channel = 3;
    OIIO::ImageBuf linear(linearSpec, out.data());

    OIIO::ImageSpec config;
    config.format = static_cast<long long>(w) * h > kHalfAbovePixels ? OIIO::TypeDesc::HALF
                                                                     : OIIO::TypeDesc::FLOAT;
    config.attribute("maketx:filtername", "box");  // box MIP levels: the top one is the mean
    config.attribute("maketx:hash", 0);
    config.attribute("maketx:fileformatname", "openexr");
    config.attribute("wrapmodes", "periodic,periodic");
    config.attribute("compression", "zip");
    config.attribute("snell:source", source);
    double count = static_cast<double>(w) * h;
    float mean[4];
    for (int c = 0; c < 4; ++c) mean[c] = static_cast<float>(sum[c] / count);
    config.attribute("snell:mean", OIIO::TypeDesc(OIIO::TypeDesc::FLOAT, 4), mean);

    // Another snell may build the same entry at the same time: each writes its own temporary
    // file and renames it into place, so readers only ever see complete files.
    static std::atomic<unsigned> counter{0};
    std::string tmp = target + ".tmp." + std::to_string(::getpid()) + "." +
                      std::to_string(counter.fetch_add(1)) + ".exr";
    if (!OIIO::ImageBufAlgo::make_texture(OIIO::ImageBufAlgo::MakeTxTexture, linear, tmp, config)) {
        *error = "cannot write the MIP-mapped copy '" + tmp + "': " + OIIO::geterror();
        std::error_code ec;
        fs::remove(tmp, ec);
        return false;
    }
    std::error_code ec;
    fs::rename(tmp, target, ec);
    if (ec) {
        *error = "cannot move the MIP-mapped copy into '" + target + "': " + ec.message();
        fs::remove(tmp, ec);
        return false;
    }
    return true;
}

bool OiioBackend::Open(Image& image, std::string* error) {
    image.handle = ts->get_texture_handle(OIIO::ustring(image.cacheFile));
    if (!image.handle || !ts->good(image.handle)) {
        *error = ts->geterror();
        return false;
    }
    const OIIO::ImageSpec* spec = ts->imagespec(image.handle, nullptr, 0);
    float mean[4];
    if (!spec || spec->nchannels != 4 ||
        !ts->get_texture_info(image.handle, nullptr, 0, OIIO::ustring("snell:mean"),
                              OIIO::TypeDesc(OIIO::TypeDesc::FLOAT, 4), mean)) {
        *error = "cached texture '" + image.cacheFile + "' is not one of snell's";
        ts->geterror();
        return false;
    }
    image.width = spec->width;
    image.height = spec->height;
    image.meanRgb = glm::dvec3(mean[0], mean[1], mean[2]);
    image.meanAlpha = mean[3];
    return true;
}

int OiioBackend::Load(const std::string& path, std::string* error) {
    std::error_code ec;
    fs::path canonical = fs::canonical(path, ec);
    if (ec || !fs::is_regular_file(canonical, ec)) {
        *error = "cannot open image file '" + path +
                 "': " + (ec ? ec.message() : std::string("not a regular file"));
        return -1;
    }
    auto size = fs::file_size(canonical, ec);
    auto stamp = fs::last_write_time(canonical, ec).time_since_epoch().count();
    std::string key = std::string(kCacheVersion) + "|" + canonical.string() + "|" +
                      std::to_string(size) + "|" + std::to_string(stamp) + "|" +
                      std::to_string(options.workingGamma);
    if (cacheDir.empty() && !UsableCacheDir(cacheCandidates, &cacheDir, error)) return -1;
    Image image;
    image.source = canonical.string();
    image.cacheFile =
        (fs::path(cacheDir) / (canonical.stem().string() + "-" + Hex(Fnv1a(key)) + ".exr"))
            .string();
    std::string why;
    bool cached = fs::exists(image.cacheFile, ec);
    if (!cached || !Open(image, &why)) {
        if (cached) {
            // A stale or foreign file under our name: forget it and rebuild.
            ts->invalidate(OIIO::ustring(image.cacheFile), true);
        }
        if (!BuildCache(image.source, image.cacheFile, &why)) {
            *error = "cannot load image file '" + path + "': " + why;
            return -1;
        }
        if (cached) ts->invalidate(OIIO::ustring(image.cacheFile), true);
        if (!Open(image, &why)) {
            *error = "cannot load image file '" + path + "': " + why;
            return -1;
        }
    }
    images.push_back(std::move(image));
    return static_cast<int>(images.size()) - 1;
}

glm::dvec4 OiioBackend::Fetch(const Image& image, OIIO::TextureOpt& opt, double s, double t,
                              float dsdx, float dtdx, float dsdy, float dtdy) const {
    float result[4] = {0, 0, 0, 0};
    // The one place lookups enter OpenImageIO: nothing non-finite gets past it.
    for (double v : {s, t, double(dsdx), double(dtdx), double(dsdy), double(dtdy)})
        if (!std::isfinite(v) || !std::isfinite(static_cast<float>(v))) return glm::dvec4(0.0);
    auto* perthread = ts->get_perthread_info();
    if (!ts->texture(image.handle, perthread, opt, static_cast<float>(s), static_cast<float>(t),
                     dsdx, dtdx, dsdy, dtdy, 4, result)) {
        ts->geterror();  // consume it; the file was checked when it was loaded
        return glm::dvec4(0.0);
    }
    glm::dvec4 r(result[0], result[1], result[2], result[3]);
    for (int c = 0; c < 4; ++c)
        if (!std::isfinite(r[c])) r[c] = 0.0;
    return r;
}

ImageSample OiioBackend::Lookup(int id, const ImageLookup& q) const {
    const Image& image = images.at(id);
    const double w = image.width, h = image.height;
    glm::dvec4 premul(0.0);
    ImageSample sample;
    OIIO::TextureOpt opt;
    opt.fill = 1.0f;

    if (q.mode == ImageFilterMode::Point) {
        // POV-Ray's own lookup, texel for texel: its index arithmetic in double, then a
        // single unfiltered fetch from the full-resolution level.
        double x, y;
        if (!PovTexelCoordinate(q.u, image.width, q.once, false, &x) ||
            !PovTexelCoordinate(q.v, image.height, q.once, true, &y)) {
            return sample;  // off the map: clear
        }
        opt.mipmode = OIIO::TextureOpt::MipModeNoMIP;
        opt.swrap = opt.twrap =
            q.once ? OIIO::TextureOpt::WrapClamp : OIIO::TextureOpt::WrapPeriodic;
        double s = x / w, t = y / h;
        if (q.interpolation == ImageInterpolation::Nearest) {
            opt.interpmode = OIIO::TextureOpt::InterpClosest;
            s = (std::floor(x) + 0.5) / w;
            t = (std::floor(y) + 0.5) / h;
        } else {
            opt.interpmode = q.interpolation == ImageInterpolation::Bicubic
                                 ? OIIO::TextureOpt::InterpBicubic
                                 : OIIO::TextureOpt::InterpBilinear;
        }
        premul = Fetch(image, opt, s, t, 0, 0, 0, 0);
    } else {
        // OpenImageIO's (s, t) has t pointing down the image: t = 1 - v.
        double s = q.wraps.u == ImageWrap::Periodic ? Reduce(q.u) : q.u;
        double t = 1.0 - q.v;
        if (q.wraps.v == ImageWrap::Periodic) t = Reduce(t);
        if (q.wraps.v == ImageWrap::Clamp) t = std::clamp(t, 0.0, 1.0);
        if (!std::isfinite(s) || !std::isfinite(t)) return sample;
        float dsdx = ClampDerivative(q.dudx), dsdy = ClampDerivative(q.dudy);
        float dtdx = ClampDerivative(-q.dvdx), dtdy = ClampDerivative(-q.dvdy);
        // Variance-matched box half-widths, as for the checker.
        double hs = 0.5 * std::hypot(dsdx, dsdy), ht = 0.5 * std::hypot(dtdx, dtdy);
        sample.filtered = true;
        sample.footprintTexels = 2.0 * std::max(hs * w, ht * h);
        bool clear = q.wraps.u == ImageWrap::Clear || q.wraps.v == ImageWrap::Clear;
        if (clear && (s + hs < 0.0 || s - hs > 1.0 || t + ht < 0.0 || t - ht > 1.0)) {
            return sample;  // the whole footprint is off a `once` image
        }
        opt.swrap = ToOiio(q.wraps.u);
        opt.twrap = ToOiio(q.wraps.v);
        if (!clear && 2.0 * hs >= 1.0 && 2.0 * ht >= 1.0) {
            // The footprint covers the whole texture: its mean, exactly.
            premul = glm::dvec4(image.meanRgb, image.meanAlpha);
        } else if (q.interpolation != ImageInterpolation::Bicubic &&
                   2.0 * hs * w <= kExactBoxTexels && 2.0 * ht * h <= kExactBoxTexels) {
            // Magnified or nearly so: the exact box average of the nearest-texel or bilinear
            // reconstruction (what supersampling converges to), up to 6x6 texels. A MIP
            // lookup would blur nearest-texel edges that supersampling keeps sharp, and near
            // 1:1 it is a single bilinear probe, sharper than the pixel's box: one-texel lines
            // came out twice as dark as the converged render (magnifier card, 320x240).
            opt.mipmode = OIIO::TextureOpt::MipModeNoMIP;
            opt.interpmode = OIIO::TextureOpt::InterpClosest;
            bool bilinear = q.interpolation != ImageInterpolation::Nearest;
            double i0, j0, wi[kMaxBoxTexels], wj[kMaxBoxTexels];
            int ni = BoxTexels(s * w, hs * w, bilinear, &i0, wi);
            int nj = BoxTexels(t * h, ht * h, bilinear, &j0, wj);
            for (int j = 0; j < nj; ++j)
                for (int i = 0; i < ni; ++i)
                    premul += wi[i] * wj[j] *
                              Fetch(image, opt, (i0 + i + 0.5) / w, (j0 + j + 0.5) / h, 0, 0, 0, 0);
        } else {
            opt.mipmode = q.mode == ImageFilterMode::Anisotropic
                              ? OIIO::TextureOpt::MipModeAniso
                              : OIIO::TextureOpt::MipModeTrilinear;
            opt.interpmode = q.interpolation == ImageInterpolation::Bicubic
                                 ? OIIO::TextureOpt::InterpBicubic
                                 : OIIO::TextureOpt::InterpBilinear;
            opt.anisotropic = 16;
            opt.swidth = opt.twidth = kOiioWidthScale;
            premul = Fetch(image, opt, s, t, dsdx, dtdx, dsdy, dtdy);
        }
    }
    sample.alpha = std::clamp(premul.a, 0.0, 1.0);
    if (sample.alpha > kMinAlpha) {
        sample.rgb = glm::dvec3(premul) / sample.alpha;
    } else {
        sample.rgb = glm::dvec3(1.0);  // fully transparent: POV-Ray's clear colour
        sample.alpha = 0.0;
    }
    return sample;
}

}  // namespace snell::render

extern "C" {

/// The module's one entry point: a backend for the options, or null (message in *error).
__attribute__((visibility("default"))) snell::render::ImageTextureBackend*
snell_texture_create_backend(const snell::render::ImageTextureOptions* options,
                             std::string* error) {
    try {
        return new snell::render::OiioBackend(*options);
    } catch (const std::exception& e) {
        *error = e.what();
        return nullptr;
    }
}

}  // extern "C"
