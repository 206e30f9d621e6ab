#pragma once

#include "render/ray_tree.h"
#include "render/tracer.h"

#include <glm/vec3.hpp>

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

/// The render driver: turns a Tracer into an image (pixel loop, anti-aliasing, tiles, threads)
/// and writes images. Used by `snell render`, `snell compare`, `snell converge` and the tests.
namespace snell::render {

/// A linear-light RGB float image, row-major, top row first.
struct Image {
    int width = 0;
    int height = 0;
    std::vector<glm::vec3> pixels;

    glm::vec3& At(int x, int y) { return pixels[static_cast<std::size_t>(y) * width + x]; }
    const glm::vec3& At(int x, int y) const {
        return pixels[static_cast<std::size_t>(y) * width + x];
    }
};

/// Inclusive pixel rectangle, like POV-Ray's render blocks.
struct PixelRect {
    int x0 = 0, y0 = 0, x1 = -1, y1 = -1;
    int Width() const { return x1 - x0 + 1; }
    int Height() const { return y1 - y0 + 1; }
};

/// The blocks of piece `index` (0-based) of `count` of a width x height image: the image's
/// `tileSize` block grid (aligned at the top left corner, row-major) cut into `count`
/// contiguous runs of nearly equal length. Each block renders the same bits whichever piece
/// holds it (adaptive AA reads only its own block and a frame traced afresh), so the pieces
/// together are the whole render. Empty when there are fewer blocks than pieces.
std::vector<PixelRect> PieceBlocks(int width, int height, int tileSize, int index, int count);

enum class AntiAlias {
    Off,         ///< one sample per pixel, where POV-Ray puts it
    Adaptive,    ///< POV-Ray's +A with +AM1 / +AM2, +R depth, +J jitter
    Stratified,  ///< --spp N: N = k*k stratified jittered samples (convergence studies)
};

struct RenderSettings {
    int width = 640;
    int height = 480;
    AntiAlias antiAlias = AntiAlias::Off;
    double aaThreshold = 0.3;  ///< +A0.3
    int aaMethod = 1;          ///< +AM1 / +AM2
    int aaDepth = 3;           ///< +R3
    /// +J amount; 0 = off. Negative = automatic (ResolveSettings): 1 as POV-Ray, but 0 when
    /// the scene's textures are filtered, because a filtered sample already integrates the
    /// texture over its own stratum and jittering it only adds noise (the strata's footprints
    /// then overlap and leave gaps).
    double jitter = -1.0;
    int samplesPerPixel = 1;   ///< for Stratified
    int threads = 0;           ///< 0 = all cores
    /// Partial render window (POV-Ray +SR/+ER/+SC/+EC), 0-based inclusive pixel rows/cols;
    /// -1 = full image. Pixels outside stay black.
    int startRow = -1, endRow = -1, startCol = -1, endCol = -1;
    /// A piece of a render split for several processes (`--tile K/N`): with pieceCount > 0 only
    /// the blocks of PieceBlocks(width, height, tileSize, pieceIndex, pieceCount) are rendered
    /// (the window is ignored); the other pixels stay black.
    int pieceIndex = 0, pieceCount = 0;
    /// Gamma for the AA colour difference: POV-Ray compares colours encoded with 1/gamma, its
    /// Antialias_Gamma option, which defaults to 2.5 in POV-Ray 3.7 (not the display gamma).
    double displayGamma = 2.5;
    /// Tile edge in pixels. POV-Ray 3.7 renders 32x32 blocks and its +AM1/+AM2 results depend on
    /// the block grid (block edges compare against freshly traced neighbours), so 32 matches it.
    int tileSize = 32;
    /// Keep the number of camera samples taken for each pixel in RenderResult::sampleCounts.
    bool keepSampleCounts = false;
    /// AOV images to compute (the tracer must have been built with the same TraceOptions::aovs).
    /// A pixel's AOVs average its base samples: its one sample (no AA), its --spp samples, the
    /// centre sample of +AM1, the four corner samples of +AM2 (adaptive refinements excluded).
    AovSet aovs;
    /// Teaching (`snell trace-pixel`, `render --pixel`): the ray trees of the samples whose
    /// colour enters pixel (recordX, recordY) go to *recorder, each sample with its weight in
    /// that pixel, so the nodes' contributions sum to the pixel. Null: nothing is recorded.
    RayTreeRecorder* recorder = nullptr;
    int recordX = -1, recordY = -1;
};

/// `settings` with every value in the range the samplers use and the automatic ones chosen
/// for this tracer's scene: what RenderImage renders with (and what --stats should print).
RenderSettings ResolveSettings(const Tracer& tracer, RenderSettings settings);

struct RenderResult {
    Image image;
    RayStats stats;
    double traceSeconds = 0.0;
    bool interrupted = false;   ///< cancelled: image holds the finished tiles, rest black
    std::uint64_t samples = 0;  ///< camera samples traced (tile frames included)
    std::uint64_t supersampledPixels = 0;  ///< pixels that got more than their first sample
    int threadsUsed = 0;
    std::size_t tilesDone = 0;
    std::size_t tilesTotal = 0;
    /// Samples per pixel (row-major), filled when RenderSettings::keepSampleCounts is set.
    std::vector<std::uint32_t> sampleCounts;
    /// The AOV images asked for by RenderSettings::aovs (finished tiles only when interrupted).
    AovImages aovs;
};

/// Called from the rendering threads with the fraction done (0..1); must be thread-safe.
using ProgressCallback = std::function<void(double)>;

/// Renders the image. Deterministic: the same settings give the same bits for any thread count.
/// `cancel` (may be null) is polled between tiles; when it becomes true the render stops.
RenderResult RenderImage(const Tracer& tracer, const RenderSettings& settings,
                         const std::atomic<bool>* cancel = nullptr,
                         const ProgressCallback& progress = {});

enum class ImageFormat { FromExtension, Png, Exr, Ppm, Tiff };

struct WriteOptions {
    ImageFormat format = ImageFormat::FromExtension;
    int bits = 8;  ///< PNG/TIFF: 8 or 16 (sRGB-encoded as POV-Ray writes them); EXR is float
};

/// Writes via OpenImageIO to a temporary name in the same folder, then renames it over `path`,
/// so a failed or interrupted write never destroys an existing file. False + `error` on failure.
bool WriteImage(const std::string& path, const Image& image, const WriteOptions& options,
                std::string* error);

/// Reads any image OpenImageIO can read into linear RGB (sRGB-decoded for 8/16-bit formats).
bool ReadImage(const std::string& path, Image& image, std::string* error);

}  // namespace snell::render
