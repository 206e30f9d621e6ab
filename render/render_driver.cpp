#include "render/render_driver.h"

#include "render/sampler.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>
#include <thread>

namespace snell::render {

namespace {

using Rect = PixelRect;

/// What one tile produced besides its pixels; merged in tile order so totals do not depend on
/// which thread finished first.
struct TileResult {
    RayStats stats;
    std::uint64_t samples = 0;
    std::uint64_t supersampled = 0;
};

// Lattice streams keep the jitter of the different sample grids independent.
constexpr std::uint64_t kStreamM1 = 0xa1;
constexpr std::uint64_t kStreamM2 = 0xa2;

/// Renders tiles with one sampling method. Pixel coordinates follow POV-Ray: integer (x, y) is
/// the centre of pixel (x, y) (POV-Ray adds 0.5 before mapping to the image plane), so image
/// point u = (x + 0.5) / width, v = (y + 0.5) / height.
class TileRenderer {
  public:
    TileRenderer(const Tracer& tracer, const RenderSettings& settings, RenderResult& result,
                 AovAccumulator& aovs)
        : tracer(tracer),
          s(settings),
          aovs(aovs),
          image(result.image),
          counts(settings.keepSampleCounts ? &result.sampleCounts : nullptr),
          gamma(settings.displayGamma),
          threshold(static_cast<float>(settings.aaThreshold)),
          invWidth(1.0 / settings.width),
          invHeight(1.0 / settings.height),
          recorder(settings.recorder) {}

    void Render(const Rect& tile, TileResult& out) {
        result = &out;
        switch (s.antiAlias) {
            case AntiAlias::Off:
                RenderOff(tile);
                break;
            case AntiAlias::Stratified:
                RenderStratified(tile);
                break;
            case AntiAlias::Adaptive:
                if (s.aaMethod == 2)
                    RenderRecursive(tile);
                else
                    RenderGrid(tile);
                break;
        }
        result = nullptr;
    }

  private:
    /// One camera sample at POV-Ray pixel position (x, y); `spacing` is the distance to the
    /// neighbouring sample in pixels (for ray differentials).
    /// `record`: the sample's ray tree goes to the recorder (a sample of the recorded pixel).
    glm::vec3 Sample(double x, double y, double spacing, SampleAovs* aov = nullptr,
                     bool record = false) {
        if (record) {
            recorder->BeginSample(x, y);
            result->stats.recorder = recorder;
        }
        glm::dvec3 c = tracer.TraceCamera((x + 0.5) * invWidth, (y + 0.5) * invHeight,
                                          spacing * invWidth, spacing * invHeight, result->stats,
                                          aov);
        ++result->samples;
        glm::vec3 out(c);
        if (!std::isfinite(c.x) || !std::isfinite(c.y) || !std::isfinite(c.z)) {
            // The core promises finite radiance; if it ever fails, one black sample is better
            // than a NaN spreading through the AA average. --stats reports the count.
            ++result->stats.nanSamples;
            out = glm::vec3(0.0f);
        }
        if (record) {
            result->stats.recorder = nullptr;
            recorder->EndSample(glm::dvec3(out));
            recorded.push_back(recorder->CurrentSample());
        }
        return out;
    }

    /// Whether pixel (x, y) is the one whose ray trees are recorded.
    bool Recorded(int x, int y) const {
        return recorder && x == s.recordX && y == s.recordY;
    }
    /// Gives every sample recorded for the pixel the same weight.
    void WeighRecorded() {
        for (int i : recorded) recorder->SetSampleWeight(i, 1.0 / recorded.size());
    }

    /// A sample whose AOVs count towards pixel (px, py).
    glm::vec3 PixelSample(double x, double y, double spacing, int px, int py) {
        bool record = Recorded(px, py);
        if (!aovs.Active()) return Sample(x, y, spacing, nullptr, record);
        SampleAovs aov;
        glm::vec3 c = Sample(x, y, spacing, &aov, record);
        aovs.Add(px, py, aov);
        return c;
    }

    void Count(int x, int y, std::uint32_t n) {
        if (counts) (*counts)[static_cast<std::size_t>(y) * s.width + x] += n;
    }

    void RenderOff(const Rect& t) {
        for (int y = t.y0; y <= t.y1; ++y)
            for (int x = t.x0; x <= t.x1; ++x) {
                image.At(x, y) = PixelSample(x, y, 1.0, x, y);
                Count(x, y, 1);
            }
        WeighRecorded();
    }

    void RenderStratified(const Rect& t) {
        int k = StratifiedGridSize(s.samplesPerPixel);
        double spacing = 1.0 / k;
        for (int y = t.y0; y <= t.y1; ++y)
            for (int x = t.x0; x <= t.x1; ++x) {
                glm::dvec3 sum(0.0);
                for (int j = 0; j < k; ++j)
                    for (int i = 0; i < k; ++i) {
                        glm::dvec2 o = StratifiedOffset(x, y, i, j, k, s.jitter);
                        sum += glm::dvec3(PixelSample(x + o.x, y + o.y, spacing, x, y));
                    }
                image.At(x, y) = glm::vec3(sum / static_cast<double>(k * k));
                Count(x, y, static_cast<std::uint32_t>(k * k));
                if (k > 1) ++result->supersampled;
            }
        WeighRecorded();
    }

    // ---- +AM1: POV-Ray's "non-recursive" method.
    // Every pixel gets one centre sample. A pixel whose gamma-encoded colour differs from its
    // left or top neighbour by at least the threshold is supersampled with an R x R jittered
    // grid, its centre sample included in the average; the neighbour is supersampled too if it
    // has not been yet. The row above and the column left of the tile are traced afresh and
    // count as already supersampled, exactly as POV-Ray's blocks do, so results match its
    // 32x32 block grid and do not depend on which thread renders which tile.
    void RenderGrid(const Rect& t) {
        int w = t.Width() + 1;  // one frame column on the left
        auto at = [&](int x, int y) {
            return static_cast<std::size_t>(y - t.y0 + 1) * w + (x - t.x0 + 1);
        };
        std::vector<glm::vec3> colour(static_cast<std::size_t>(w) * (t.Height() + 1));
        std::vector<glm::vec3> encoded(colour.size());  // gamma-encoded, kept with colour
        std::vector<char> done(colour.size(), 0);
        auto set = [&](std::size_t i, const glm::vec3& c) {
            colour[i] = c;
            encoded[i] = gamma.Encode(c);
        };

        auto supersample = [&](int x, int y) {
            std::size_t i = at(x, y);
            set(i, SupersampleGrid(x, y, colour[i]));
            done[i] = 1;
            ++result->supersampled;
            if (x >= t.x0 && y >= t.y0)
                Count(x, y, static_cast<std::uint32_t>(s.aaDepth * s.aaDepth));
        };

        for (int x = t.x0; x <= t.x1; ++x) {
            set(at(x, t.y0 - 1), Sample(x, t.y0 - 1, 1.0));
            done[at(x, t.y0 - 1)] = 1;
        }
        for (int y = t.y0; y <= t.y1; ++y) {
            set(at(t.x0 - 1, y), Sample(t.x0 - 1, y, 1.0));
            done[at(t.x0 - 1, y)] = 1;
            for (int x = t.x0; x <= t.x1; ++x) {
                std::size_t cur = at(x, y), left = at(x - 1, y), top = at(x, y - 1);
                set(cur, PixelSample(x, y, 1.0, x, y));
                Count(x, y, 1);
                bool leftDiff = ColourDistance(encoded[left], encoded[cur]) >= threshold;
                bool topDiff = ColourDistance(encoded[top], encoded[cur]) >= threshold;
                if (leftDiff && !done[left]) supersample(x - 1, y);
                if (topDiff && !done[top]) supersample(x, y - 1);
                if (leftDiff || topDiff) supersample(x, y);
            }
        }
        for (int y = t.y0; y <= t.y1; ++y)
            for (int x = t.x0; x <= t.x1; ++x) image.At(x, y) = colour[at(x, y)];
        // A supersampled pixel averages its centre and R x R grid samples, all recorded.
        WeighRecorded();
    }

    /// R x R grid at cell centres, each moved by jitter/R times a hash of its lattice point.
    glm::vec3 SupersampleGrid(int x, int y, const glm::vec3& centre) {
        int r = s.aaDepth;
        double step = 1.0 / r;
        double jitterScale = s.jitter / r;
        glm::dvec3 sum(centre);
        for (int j = 0; j < r; ++j)
            for (int i = 0; i < r; ++i) {
                double ox = (i + 0.5) * step - 0.5, oy = (j + 0.5) * step - 0.5;
                if (jitterScale > 0) {
                    glm::dvec2 jit = Jitter2d(static_cast<std::int64_t>(x) * r + i,
                                              static_cast<std::int64_t>(y) * r + j, kStreamM1);
                    ox += jit.x * jitterScale;
                    oy += jit.y * jitterScale;
                }
                sum += glm::dvec3(Sample(x + ox, y + oy, step, nullptr, Recorded(x, y)));
            }
        return glm::vec3(sum / static_cast<double>(r * r + 1));
    }

    // ---- +AM2: POV-Ray's "adaptive recursive" method.
    // Samples sit on pixel corners (shared by the four pixels around them, never jittered). A
    // pixel whose four corners all agree within the threshold is their average. Otherwise the
    // edge midpoints and the centre are traced (jittered by jitter/(2^R+1)) and each quarter is
    // treated the same way, R-1 levels deep, as POV-Ray 3.7 does: at most (2^(R-1)+1)^2
    // samples per pixel.
    void RenderRecursive(const Rect& t) {
        int w = t.Width() + 1;
        std::vector<glm::vec3> corner(static_cast<std::size_t>(w) * (t.Height() + 1));
        std::vector<glm::vec3> cornerEncoded(corner.size());
        std::vector<SampleAovs> cornerAovs(aovs.Active() ? corner.size() : 0);
        bool recordTile = recorder && s.recordX >= t.x0 && s.recordX <= t.x1 &&
                          s.recordY >= t.y0 && s.recordY <= t.y1;
        for (int y = t.y0; y <= t.y1 + 1; ++y)
            for (int x = t.x0; x <= t.x1 + 1; ++x) {
                std::size_t i = static_cast<std::size_t>(y - t.y0) * w + (x - t.x0);
                SampleAovs* aov = aovs.Active() ? &cornerAovs[i] : nullptr;
                // The recorded pixel's corners are (x, y) .. (x + 1, y + 1).
                bool record = recordTile && (x == s.recordX || x == s.recordX + 1) &&
                              (y == s.recordY || y == s.recordY + 1);
                corner[i] = Sample(x - 0.5, y - 0.5, 1.0, aov, record);
                if (record) cornerSample[(y - s.recordY) * 2 + (x - s.recordX)] = recorded.back();
                cornerEncoded[i] = gamma.Encode(corner[i]);
            }

        int sub = 1 << s.aaDepth;
        Subdivision buf(sub + 1, s.jitter / (sub + 1));
        for (int y = t.y0; y <= t.y1; ++y)
            for (int x = t.x0; x <= t.x1; ++x) {
                auto c = [&](int bx, int by, int dx, int dy) {
                    std::size_t i = static_cast<std::size_t>(y - t.y0 + dy) * w + (x - t.x0 + dx);
                    buf.Set(bx, by, corner[i], cornerEncoded[i]);
                    if (aovs.Active()) aovs.Add(x, y, cornerAovs[i]);
                };
                buf.Begin(x, y, sub);
                c(0, 0, 0, 0);
                c(0, sub, 0, 1);
                c(sub, 0, 1, 0);
                c(sub, sub, 1, 1);
                std::uint64_t before = result->samples;
                bool record = Recorded(x, y);
                if (record) {
                    bufferSample.assign(buf.colour.size(), -1);
                    bufferSample[buf.Index(0, 0)] = cornerSample[0];
                    bufferSample[buf.Index(sub, 0)] = cornerSample[1];
                    bufferSample[buf.Index(0, sub)] = cornerSample[2];
                    bufferSample[buf.Index(sub, sub)] = cornerSample[3];
                }
                recordingBuffer = record;
                image.At(x, y) = Subdivide(buf, x, y, 0.5, 0, 0, sub, s.aaDepth - 1);
                recordingBuffer = false;
                if (record) WeighSubdivision(buf, 0, 0, sub, s.aaDepth - 1, 1.0);
                std::uint64_t extra = result->samples - before;
                if (extra > 0) ++result->supersampled;
                // The four shared corners are attributed one to each pixel.
                Count(x, y, static_cast<std::uint32_t>(1 + extra));
            }
    }

    /// The (2^R+1)^2 sample buffer of one pixel. A generation stamp replaces clearing, which
    /// would cost 263k writes per pixel at R = 9.
    struct Subdivision {
        Subdivision(int size, double jitterScale)
            : size(size),
              jitterScale(jitterScale),
              colour(static_cast<std::size_t>(size) * size),
              encoded(colour.size()),
              stamp(colour.size(), 0) {}
        void Begin(int px, int py, int sub) {
            ++generation;
            originX = static_cast<std::int64_t>(px) * sub;
            originY = static_cast<std::int64_t>(py) * sub;
        }
        bool Has(int bx, int by) const { return stamp[Index(bx, by)] == generation; }
        void Set(int bx, int by, const glm::vec3& c, const glm::vec3& e) {
            colour[Index(bx, by)] = c;
            encoded[Index(bx, by)] = e;
            stamp[Index(bx, by)] = generation;
        }
        const glm::vec3& Get(int bx, int by) const { return colour[Index(bx, by)]; }
        const glm::vec3& Encoded(int bx, int by) const { return encoded[Index(bx, by)]; }
        std::size_t Index(int bx, int by) const { return static_cast<std::size_t>(by) * size + bx; }

        int size;
        double jitterScale;
        std::vector<glm::vec3> colour;
        std::vector<glm::vec3> encoded;
        std::vector<std::uint32_t> stamp;
        std::uint32_t generation = 0;
        std::int64_t originX = 0, originY = 0;  ///< lattice coordinates of the pixel's corner
    };

    /// Traces buffer point (bx, by) at pixel position (x, y) unless it is already known. The
    /// jitter is a function of the global lattice point, so an edge midpoint shared by two
    /// pixels is the same ray in both.
    void Fill(Subdivision& buf, int bx, int by, double x, double y, double spacing) {
        if (buf.Has(bx, by)) return;
        if (buf.jitterScale > 0) {
            glm::dvec2 jit = Jitter2d(buf.originX + bx, buf.originY + by, kStreamM2);
            x += jit.x * buf.jitterScale;
            y += jit.y * buf.jitterScale;
        }
        glm::vec3 c = Sample(x, y, spacing, nullptr, recordingBuffer);
        if (recordingBuffer) bufferSample[buf.Index(bx, by)] = recorded.back();
        buf.Set(bx, by, c, gamma.Encode(c));
    }

    /// Whether Subdivide split the square at (bx, by) of edge `step` (the same test on the
    /// same buffer values).
    bool Splits(const Subdivision& buf, int bx, int by, int step, int level) const {
        if (level <= 0) return false;
        const glm::vec3* g[4] = {&buf.Encoded(bx, by), &buf.Encoded(bx, by + step),
                                 &buf.Encoded(bx + step, by), &buf.Encoded(bx + step, by + step)};
        for (int a = 0; a < 4; ++a)
            for (int b = a + 1; b < 4; ++b)
                if (ColourDistance(*g[a], *g[b]) >= threshold) return true;
        return false;
    }

    /// The recorded pixel's sample weights: Subdivide's averages retraced over its buffer.
    void WeighSubdivision(const Subdivision& buf, int bx, int by, int step, int level, double w) {
        if (!Splits(buf, bx, by, step, level)) {
            for (auto [dx, dy] : {std::pair{0, 0}, {0, step}, {step, 0}, {step, step}}) {
                int i = bufferSample[buf.Index(bx + dx, by + dy)];
                recorder->SetSampleWeight(i, recorder->Samples()[i].weight + 0.25 * w);
            }
            return;
        }
        int half = step / 2;
        WeighSubdivision(buf, bx, by, half, level - 1, 0.25 * w);
        WeighSubdivision(buf, bx, by + half, half, level - 1, 0.25 * w);
        WeighSubdivision(buf, bx + half, by, half, level - 1, 0.25 * w);
        WeighSubdivision(buf, bx + half, by + half, half, level - 1, 0.25 * w);
    }

    glm::vec3 Subdivide(Subdivision& buf, double x, double y, double d, int bx, int by, int step,
                        int level) {
        const glm::vec3& c00 = buf.Get(bx, by);
        const glm::vec3& c02 = buf.Get(bx, by + step);
        const glm::vec3& c20 = buf.Get(bx + step, by);
        const glm::vec3& c22 = buf.Get(bx + step, by + step);
        if (!Splits(buf, bx, by, step, level)) return (c00 + c02 + c20 + c22) * 0.25f;

        int half = step / 2;
        double d2 = d * 0.5;
        Fill(buf, bx, by + half, x - d, y, d);
        Fill(buf, bx + half, by, x, y - d, d);
        Fill(buf, bx + step, by + half, x + d, y, d);
        Fill(buf, bx + half, by + step, x, y + d, d);
        Fill(buf, bx + half, by + half, x, y, d);
        glm::vec3 q00 = Subdivide(buf, x - d2, y - d2, d2, bx, by, half, level - 1);
        glm::vec3 q01 = Subdivide(buf, x - d2, y + d2, d2, bx, by + half, half, level - 1);
        glm::vec3 q10 = Subdivide(buf, x + d2, y - d2, d2, bx + half, by, half, level - 1);
        glm::vec3 q11 = Subdivide(buf, x + d2, y + d2, d2, bx + half, by + half, half, level - 1);
        return (q00 + q01 + q10 + q11) * 0.25f;
    }

    const Tracer& tracer;
    const RenderSettings& s;
    AovAccumulator& aovs;
    Image& image;
    std::vector<std::uint32_t>* counts;
    AaGamma gamma;
    float threshold;  ///< POV-Ray compares in single precision too
    double invWidth, invHeight;
    TileResult* result = nullptr;
    // Ray-tree recording (trace-pixel): the recorded pixel's samples, and for +AM2 which
    // sample sits at each corner and buffer point of its subdivision.
    RayTreeRecorder* recorder;
    std::vector<int> recorded;
    int cornerSample[4] = {-1, -1, -1, -1};
    std::vector<int> bufferSample;
    bool recordingBuffer = false;
};

}  // namespace

RenderSettings ResolveSettings(const Tracer& tracer, RenderSettings s) {
    // POV-Ray clips out-of-range values the same way.
    s.width = std::max(1, s.width);
    s.height = std::max(1, s.height);
    s.aaDepth = std::clamp(s.aaDepth, 1, 9);
    s.aaMethod = s.aaMethod == 2 ? 2 : 1;
    s.aaThreshold = std::clamp(s.aaThreshold, 0.0, 1.0);
    if (s.jitter < 0.0) s.jitter = tracer.Features().filteredTextures ? 0.0 : 1.0;
    s.jitter = std::clamp(s.jitter, 0.0, 1.0);
    s.samplesPerPixel = std::max(1, s.samplesPerPixel);
    s.tileSize = std::clamp(s.tileSize, 1, 4096);
    return s;
}

namespace {

Rect Window(const RenderSettings& s) {
    auto pick = [](int v, int fallback, int hi) { return v < 0 ? fallback : std::min(v, hi); };
    Rect r;
    r.x0 = pick(s.startCol, 0, s.width - 1);
    r.x1 = pick(s.endCol, s.width - 1, s.width - 1);
    r.y0 = pick(s.startRow, 0, s.height - 1);
    r.y1 = pick(s.endRow, s.height - 1, s.height - 1);
    return r;
}

/// Tiles in row-major order, aligned at the window's corner as POV-Ray aligns its blocks.
std::vector<Rect> Tiles(const Rect& window, int size) {
    std::vector<Rect> tiles;
    for (int y = window.y0; y <= window.y1; y += size)
        for (int x = window.x0; x <= window.x1; x += size)
            tiles.push_back(
                {x, y, std::min(x + size - 1, window.x1), std::min(y + size - 1, window.y1)});
    return tiles;
}

}  // namespace

std::vector<PixelRect> PieceBlocks(int width, int height, int tileSize, int index, int count) {
    Rect image{0, 0, width - 1, height - 1};
    std::vector<Rect> blocks = Tiles(image, std::max(1, tileSize));
    std::size_t n = blocks.size();
    if (count < 1 || index < 0 || index >= count || static_cast<std::size_t>(count) > n)
        return {};
    std::size_t c = static_cast<std::size_t>(count), k = static_cast<std::size_t>(index);
    return std::vector<PixelRect>(blocks.begin() + static_cast<std::ptrdiff_t>(k * n / c),
                                  blocks.begin() + static_cast<std::ptrdiff_t>((k + 1) * n / c));
}

glm::vec3 OutputGamma::Apply(const glm::vec3& c) const {
    glm::vec3 out;
    for (int i = 0; i < 3; ++i) {
        float v = std::max(c[i], 0.0f);
        if (legacy) {
            // The sRGB decoding of min(v, 1), so the file's encoding gives back v. POV-Ray
            // rounds v * 255 half up (rgb 0.5 is 128): the nudge keeps exact halves from
            // falling below .5 in the float round trip, and moves nothing else.
            v = std::min(v, 1.0f) + 1e-6f;
            out[i] = v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
        } else {
            out[i] = static_cast<float>(std::pow(static_cast<double>(v), power));
        }
    }
    return out;
}

RenderResult RenderImage(const Tracer& tracer, const RenderSettings& requested,
                         const std::atomic<bool>* cancel, const ProgressCallback& progress) {
    const RenderSettings settings = ResolveSettings(tracer, requested);
    RenderResult result;
    result.image.width = settings.width;
    result.image.height = settings.height;
    result.image.pixels.assign(static_cast<std::size_t>(settings.width) * settings.height,
                               glm::vec3(0.0f));
    if (settings.keepSampleCounts) result.sampleCounts.assign(result.image.pixels.size(), 0);

    Rect window = Window(settings);
    std::vector<Rect> tiles =
        settings.pieceCount > 0
            ? PieceBlocks(settings.width, settings.height, settings.tileSize, settings.pieceIndex,
                          settings.pieceCount)
        : window.Width() > 0 && window.Height() > 0 ? Tiles(window, settings.tileSize)
                                                    : std::vector<Rect>{};
    std::vector<TileResult> tileResults(tiles.size());
    std::vector<char> tileDone(tiles.size(), 0);
    result.tilesTotal = tiles.size();

    int threads = settings.threads > 0 ? settings.threads
                                       : static_cast<int>(std::thread::hardware_concurrency());
    threads = std::clamp(threads, 1, std::max<int>(1, static_cast<int>(tiles.size())));
    result.threadsUsed = threads;

    std::atomic<std::size_t> next{0};
    std::atomic<std::size_t> finished{0};
    std::atomic<bool> failed{false};
    std::exception_ptr error;
    std::mutex errorMutex;

    AovAccumulator aovs(settings.aovs, settings.width, settings.height);
    auto worker = [&] {
        TileRenderer renderer(tracer, settings, result, aovs);
        try {
            for (;;) {
                if (failed.load(std::memory_order_relaxed)) return;
                if (cancel && cancel->load(std::memory_order_relaxed)) return;
                std::size_t i = next.fetch_add(1);
                if (i >= tiles.size()) return;
                renderer.Render(tiles[i], tileResults[i]);
                tileDone[i] = 1;
                std::size_t n = finished.fetch_add(1) + 1;
                if (progress) progress(static_cast<double>(n) / tiles.size());
            }
        } catch (...) {
            std::lock_guard<std::mutex> lock(errorMutex);
            if (!error) error = std::current_exception();
            failed = true;
        }
    };

    auto start = std::chrono::steady_clock::now();
    if (threads == 1) {
        worker();
    } else {
        std::vector<std::thread> pool;
        pool.reserve(threads);
        for (int i = 0; i < threads; ++i) pool.emplace_back(worker);
        for (std::thread& t : pool) t.join();
    }
    result.traceSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (error) std::rethrow_exception(error);

    for (std::size_t i = 0; i < tiles.size(); ++i) {
        if (!tileDone[i]) continue;
        ++result.tilesDone;
        result.stats.Merge(tileResults[i].stats);
        result.samples += tileResults[i].samples;
        result.supersampledPixels += tileResults[i].supersampled;
    }
    result.interrupted = result.tilesDone < result.tilesTotal;
    OutputGamma gamma = tracer.Gamma();
    if (!gamma.IsIdentity())
        for (glm::vec3& p : result.image.pixels) p = gamma.Apply(p);
    if (aovs.Active()) result.aovs = aovs.Resolve();
    return result;
}

}  // namespace snell::render
