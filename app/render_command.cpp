// `snell render`: load a scene, build the tracer, render with the driver, write the image,
// report statistics. POV-Ray style command lines arrive here translated by pov_args.cpp.

#include "app/animation.h"
#include "app/aov_output.h"
#include "app/commands.h"
#include "app/os_util.h"
#include "app/piece_file.h"
#include "app/render_stats.h"
#include "app/scene_input.h"
#include "app/trace_pixel_command.h"
#include "render/image_io.h"
#include "render/render_driver.h"
#include "render/tracer.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <signal.h>
#include <sstream>
#include <string>
#include <unistd.h>

namespace snell::app {

namespace fs = std::filesystem;

namespace {

/// Everything `snell render` accepts besides the shared scene options.
struct RenderOptions {
    SceneInput input;
    std::string output;
    int width = 640;
    int height = 480;
    int spp = 0;  ///< 0: not given
    std::string aa = "off";
    int aaMethod = 1;
    int aaDepth = 3;
    double jitter = -1.0;  ///< automatic: see render::RenderSettings::jitter
    int threads = 0;
    std::string stats;  ///< "", "text" or "json"
    std::string statsFile;
    std::string textureFilter;
    std::string isosurfaceMethod;  ///< "", "certified" or "pov"
    std::string format;
    int bits = 8;
    std::string startRow, endRow, startCol, endCol;
    bool noProgress = false;
    std::vector<std::string> aovs;  ///< --aov NAME[=FILE], see aov_output.h
    PixelTraceOptions trace;        ///< --pixel X,Y (trace_pixel_command.h)
    AnimationOptions animation;     ///< +KFI/+KFF/+KI/+KF/+KC/+SF/+EF/+STP (animation.h)
    std::string ini;                ///< never set: --ini is expanded before parsing
    std::string tile;               ///< --tile K/N: write piece K of N (piece_file.h)
};

// Ctrl-C: the first SIGINT asks the driver to stop after the tiles in flight (the partial image
// is written); a second one exits at once.
std::atomic<bool> gCancel{false};

void OnInterrupt(int) {
    if (gCancel.exchange(true)) _exit(kInterrupted);
}

/// Installs OnInterrupt for the lifetime of the object.
class InterruptScope {
  public:
    InterruptScope() {
        gCancel = false;
        struct sigaction action {};
        action.sa_handler = OnInterrupt;
        sigemptyset(&action.sa_mask);
        sigaction(SIGINT, &action, &previous);
    }
    ~InterruptScope() { sigaction(SIGINT, &previous, nullptr); }

  private:
    struct sigaction previous {};
};

/// One line on a terminal, rewritten in place: tiles done, percentage, ETA; for an animation
/// the frame too, and the percentage and ETA of the whole animation.
class ProgressLine {
  public:
    ProgressLine(bool enabled, std::size_t frames)
        : enabled(enabled), frames(frames), start(Clock::now()) {}

    /// Frame `index` (0-based) of the animation starts, with `tiles` tiles.
    void StartFrame(std::size_t index, std::size_t frameTiles) {
        std::lock_guard<std::mutex> lock(mutex);
        frame = index;
        tiles = frameTiles;
    }
    void Update(double fraction) {
        if (!enabled) return;
        std::lock_guard<std::mutex> lock(mutex);
        double elapsed = SecondsSince(start);
        double overall = (static_cast<double>(frame) + fraction) / static_cast<double>(frames);
        if (overall < 1.0 && elapsed - lastPrint < 0.1) return;  // ~10 updates a second
        lastPrint = elapsed;
        char buf[160];
        double eta = overall > 0 ? elapsed * (1.0 - overall) / overall : 0.0;
        std::size_t done = static_cast<std::size_t>(std::lround(fraction * tiles));
        if (frames > 1)
            std::snprintf(buf, sizeof buf,
                          "\rrendering: frame %zu/%zu, %zu/%zu tiles (%.0f%% of all), elapsed "
                          "%.1f s, ETA %.1f s   ",
                          frame + 1, frames, done, tiles, 100.0 * overall, elapsed, eta);
        else
            std::snprintf(buf, sizeof buf,
                          "\rrendering: %zu/%zu tiles (%.0f%%), elapsed %.1f s, ETA %.1f s   ",
                          done, tiles, 100.0 * overall, elapsed, eta);
        std::cerr << buf << std::flush;
        shown = true;
    }
    void Finish() {
        std::lock_guard<std::mutex> lock(mutex);
        if (shown) std::cerr << "\r" << std::string(90, ' ') << "\r" << std::flush;
        shown = false;
    }

  private:
    bool enabled;
    std::size_t frames;
    std::size_t frame = 0;
    std::size_t tiles = 0;
    Clock::time_point start;
    std::mutex mutex;
    double lastPrint = -1.0;
    bool shown = false;
};

/// POV-Ray's +SR/+ER/+SC/+EC value: a 1-based row or column, or with a decimal point and
/// between 0 and 1 a fraction of the image. Returns the 0-based index or -1 when not given.
int WindowIndex(const std::string& text, int size, bool isEnd, const char* name) {
    if (text.empty()) return -1;
    double v = 0.0;
    if (!ParseNumber(text, &v))
        throw CLI::ValidationError(
            name, "expected a row/column number or a fraction, got '" + text + "'");
    if (text.find('.') != std::string::npos && v >= 0.0 && v <= 1.0) {
        int i = static_cast<int>(std::floor(v * size));
        return std::clamp(isEnd ? i - 1 : i, 0, size - 1);
    }
    if (v < 1.0 || v != std::floor(v))
        throw CLI::ValidationError(name, "rows and columns count from 1, got '" + text + "'");
    return std::min(static_cast<int>(v) - 1, size - 1);
}

/// Turns the option strings into driver settings; throws CLI::ValidationError (exit 2).
render::RenderSettings Settings(const RenderOptions& o, const CLI::App& command) {
    render::RenderSettings s;
    s.width = o.width;
    s.height = o.height;
    s.aaMethod = o.aaMethod;
    s.aaDepth = o.aaDepth;
    s.jitter = o.jitter;
    s.threads = o.threads;
    bool aaGiven = command.count("--aa") > 0;
    if (o.aa == "off") {
        s.antiAlias = render::AntiAlias::Off;
    } else if (o.aa.rfind("adaptive", 0) == 0) {
        s.antiAlias = render::AntiAlias::Adaptive;
        if (o.aa.size() > 8) {
            std::string thr = o.aa.substr(8);
            if (thr[0] != '=' || thr.size() == 1)
                throw CLI::ValidationError("--aa", "expected 'adaptive' or 'adaptive=THRESHOLD'");
            try {
                std::size_t used = 0;
                s.aaThreshold = std::stod(thr.substr(1), &used);
                if (used != thr.size() - 1) throw std::invalid_argument(thr);
            } catch (const std::exception&) {
                throw CLI::ValidationError("--aa", "bad threshold '" + thr.substr(1) + "'");
            }
            // Above 1 POV-Ray clips the threshold to 1; the driver does the same.
            if (!(s.aaThreshold >= 0.0))
                throw CLI::ValidationError("--aa", "the threshold must not be negative");
        }
    } else {
        throw CLI::ValidationError("--aa",
                                   "expected 'off', 'adaptive' or 'adaptive=THRESHOLD', "
                                   "got '" +
                                       o.aa + "'");
    }
    if (o.spp > 0) {
        if (aaGiven && s.antiAlias == render::AntiAlias::Adaptive)
            throw CLI::ValidationError("--spp",
                                       "--spp (stratified) and --aa adaptive exclude "
                                       "each other");
        s.antiAlias = render::AntiAlias::Stratified;
        s.samplesPerPixel = o.spp;
    }
    s.startRow = WindowIndex(o.startRow, s.height, false, "--start-row");
    s.endRow = WindowIndex(o.endRow, s.height, true, "--end-row");
    s.startCol = WindowIndex(o.startCol, s.width, false, "--start-col");
    s.endCol = WindowIndex(o.endCol, s.width, true, "--end-col");
    if ((s.startRow >= 0 && s.endRow >= 0 && s.startRow > s.endRow) ||
        (s.startCol >= 0 && s.endCol >= 0 && s.startCol > s.endCol))
        throw CLI::ValidationError("--start-row", "the render window is empty");
    if (!o.tile.empty()) {
        std::string why;
        if (!ParseTileSpec(o.tile, &s.pieceIndex, &s.pieceCount, &why))
            throw CLI::ValidationError("--tile", why);
        if (s.startRow >= 0 || s.endRow >= 0 || s.startCol >= 0 || s.endCol >= 0)
            throw CLI::ValidationError("--tile", "--tile and a render window (+SR/+ER/+SC/+EC) "
                                                 "exclude each other");
        if (!o.aovs.empty() || o.trace.Active())
            throw CLI::ValidationError("--tile", "a piece holds only the image: no --aov or "
                                                 "--pixel with --tile");
        std::size_t blocks =
            render::PieceBlocks(s.width, s.height, s.tileSize, 0, 1).size();
        if (static_cast<std::size_t>(s.pieceCount) > blocks)
            throw CLI::ValidationError(
                "--tile", "a " + std::to_string(s.width) + "x" + std::to_string(s.height) +
                              " image has " + std::to_string(blocks) + " blocks of " +
                              std::to_string(s.tileSize) + "x" + std::to_string(s.tileSize) +
                              ", fewer than " + std::to_string(s.pieceCount) + " pieces");
    }
    return s;
}

/// Every option that changes the pixels of a render, as one canonical line: pieces whose
/// lines differ do not belong to the same image.
std::string PixelOptions(const RenderOptions& o, const render::RenderSettings& s) {
    std::ostringstream out;
    out << "size=" << s.width << "x" << s.height << " aa=" << o.aa << " spp=" << o.spp
        << " aa_method=" << s.aaMethod << " aa_depth=" << s.aaDepth << " jitter=" << s.jitter
        << " texture_filter=" << o.textureFilter << " isosurface=" << o.isosurfaceMethod
        << " initial_frame=" << o.animation.initialFrame
        << " final_frame=" << o.animation.finalFrame
        << " initial_clock=" << o.animation.initialClock
        << " final_clock=" << o.animation.finalClock << " cyclic=" << o.animation.cyclic;
    if (o.input.animation.clockOn) out << " clock=" << o.input.animation.clock;
    for (const std::string& d : o.input.declares) out << " declare=" << d;
    return out.str();
}

/// The output file: -o as given (a folder gets the default name inside it, a name without an
/// extension gets the format's), else the scene's name with the format's extension in the
/// current folder, as POV-Ray does.
std::string OutputPath(const RenderOptions& o, render::ImageFormat format) {
    std::string ext = std::string(".") + render::FormatExtension(format);
    fs::path scene = fs::path(o.input.file).filename();
    fs::path fallback = scene.stem().string() + ext;
    if (o.output.empty()) return fallback.string();
    fs::path out(o.output);
    std::error_code ec;
    if (o.output.back() == '/' || fs::is_directory(out, ec)) return (out / fallback).string();
    if (!out.has_extension()) return o.output + ext;
    return o.output;
}

scene::TextureFilter TextureFilterFromName(const std::string& name) {
    if (name == "none") return scene::TextureFilter::None;
    if (name == "distance") return scene::TextureFilter::Distance;
    if (name == "differentials") return scene::TextureFilter::Differentials;
    return scene::TextureFilter::Default;
}

/// What stays the same for every frame of a render.
struct FrameContext {
    const RenderOptions& o;
    render::RenderSettings settings;
    render::ImageFormat format;
    ProgressLine& progress;
    bool notesShown = false;  ///< once per run, not once per frame
    std::size_t frameIndex = 0;
    PieceHeader piece;  ///< with --tile: what every piece of this run has in common
};

/// With --tile: the header of this frame's piece, and true if `path` already holds it,
/// complete and undamaged, from the same scene and options (a requeued task skips it).
bool PieceUpToDate(const std::string& path, const PieceHeader& piece) {
    PieceHeader old;
    std::string ignored;
    std::error_code ec;
    return std::filesystem::exists(path, ec) && ReadPiece(path, &old, nullptr, &ignored) &&
           old.SameRender(piece);
}

/// Loads the scene of one frame (`input`), renders it and writes `outputPath` (and the
/// statistics to `statsFile` when asked). Returns the exit code.
int RenderFrame(FrameContext& c, const SceneInput& input, const std::string& outputPath,
                const std::string& statsFile) {
    const RenderOptions& o = c.o;
    Clock::time_point start = Clock::now();
    render::RenderSettings settings = c.settings;
    render::ImageFormat format = c.format;
    std::vector<AovOutput> aovOutputs = ParseAovOutputs(o.aovs, outputPath, &settings.aovs);
    render::RayTreeRecorder recorder;
    PreparePixelTrace(o.trace, &settings, &recorder);

    support::SourceManager sources;
    support::Diagnostics diags(sources, &std::cerr);
    Clock::time_point parseStart = Clock::now();
    std::optional<scene::Scene> scene =
        LoadSceneAtSize(input, settings.width, settings.height, sources, diags);
    double parseSeconds = SecondsSince(parseStart);
    if (!scene) return kSceneError;
    PieceHeader piece = c.piece;
    std::string piecePath;
    if (settings.pieceCount > 0) {
        piece.image = fs::path(outputPath).filename().string();
        piece.frame = input.animation.clockOn && c.piece.frameDigits > 0
                          ? input.animation.frameNumber
                          : -1;
        piece.sceneHash = SceneHash(sources);
        piecePath = PiecePath(outputPath, piece.tile, piece.tiles);
        if (PieceUpToDate(piecePath, piece)) {
            // Said even with -q: a farm task's log must show that it rendered nothing.
            std::cerr << "snell: note: " << piecePath << " is complete, skipped\n";
            return kOk;
        }
    }
    if (o.isosurfaceMethod == "pov") scene->globals.isosurfaceMethod = scene::IsosurfaceMethod::Pov;

    render::TraceOptions traceOptions;
    traceOptions.textureFilter = TextureFilterFromName(o.textureFilter);
    traceOptions.width = settings.width;
    traceOptions.height = settings.height;
    traceOptions.samplesPerPixel =
        settings.antiAlias == render::AntiAlias::Stratified ? settings.samplesPerPixel : 1;
    traceOptions.aovs = settings.aovs;
    traceOptions.keepSources = o.trace.Active();
    scene::Camera camera = scene->camera;  // for --trace-overlay (the build takes the scene)
    bool filterChosen = traceOptions.textureFilter != scene::TextureFilter::Default ||
                        scene->globals.textureFilter != scene::TextureFilter::Default;
    std::size_t objectCount = scene->CountObjects();
    std::size_t lightCount = scene->lights.size();
    // Handed over: the build takes the object tree apart as it makes the render objects.
    std::unique_ptr<render::Tracer> tracer =
        render::Tracer::Build(std::move(*scene), traceOptions, diags);
    scene.reset();
    if (!tracer || diags.ErrorCount() > 0) return kSceneError;
    // snell's default filters patterns over the ray footprint; POV-Ray point-samples them, so
    // a first comparison with povray differs. Said once, where the choice takes effect.
    if (!filterChosen && tracer->Features().filteredTextures && !input.quiet && !c.notesShown)
        std::cerr << "snell: note: texture filter: differentials (POV-Ray point-samples; "
                     "--texture-filter none to match)\n";

    auto span = [](int first, int last, int size) {
        return static_cast<std::size_t>((last < 0 ? size - 1 : last) - std::max(first, 0) + 1);
    };
    auto count = [&](std::size_t pixels) {
        std::size_t t = static_cast<std::size_t>(settings.tileSize);
        return (pixels + t - 1) / t;
    };
    std::size_t tiles = count(span(settings.startCol, settings.endCol, settings.width)) *
                        count(span(settings.startRow, settings.endRow, settings.height));
    c.notesShown = true;
    ProgressLine& progress = c.progress;
    progress.StartFrame(c.frameIndex, tiles);
    render::RenderResult result;
    std::string error;
    bool written = false;
    double writeSeconds = 0.0;
    {
        // Covers the write too: a Ctrl-C there must not leave the temporary file behind.
        InterruptScope interrupt;
        try {
            result = render::RenderImage(*tracer, settings, &gCancel,
                                         [&progress](double f) { progress.Update(f); });
        } catch (const std::exception& e) {
            progress.Finish();
            std::cerr << "snell: error: rendering failed: " << e.what() << "\n";
            return kSceneError;
        }
        progress.Finish();

        Clock::time_point writeStart = Clock::now();
        // -o DIR/x.png creates DIR, as compare and converge create their folders.
        if (fs::path parent = fs::path(outputPath).parent_path(); !parent.empty()) {
            std::error_code ec;
            fs::create_directories(parent, ec);
        }
        render::WriteOptions writeOptions;
        writeOptions.format = format;
        writeOptions.bits = o.bits;
        if (settings.pieceCount > 0)  // only a whole piece is written; merge checks for it
            written = !result.interrupted && WritePiece(piecePath, piece, result.image, &error);
        else
            written =
                o.trace.only || render::WriteImage(outputPath, result.image, writeOptions, &error);
        if (written && o.trace.Active())
            written = WritePixelTrace(o.trace, settings, result, recorder, camera, input.file,
                                      sources, *tracer, &error);
        std::vector<std::string> aovNotes;
        if (written && !aovOutputs.empty()) {
            written = WriteAovOutputs(aovOutputs, result.aovs, &error, &aovNotes);
            for (const std::string& note : aovNotes) std::cerr << "snell: " << note << "\n";
        }
        writeSeconds = SecondsSince(writeStart);
    }
    if (!written) std::cerr << "snell: error: " << error << "\n";
    if (result.interrupted)
        std::cerr << "snell: interrupted: " << result.tilesDone << " of " << result.tilesTotal
                  << " tiles finished"
                  << (written ? ", partial image written to " + outputPath : std::string()) << "\n";

    if (!o.stats.empty() || !statsFile.empty()) {
        RenderReport report;
        report.sceneFile = input.file;
        report.outputFile = outputPath;
        report.objects = objectCount;
        report.lights = lightCount;
        report.settings = render::ResolveSettings(*tracer, settings);
        report.parseSeconds = parseSeconds;
        report.buildSeconds = tracer->BuildSeconds();
        report.writeSeconds = writeSeconds;
        report.totalSeconds = SecondsSince(start);
        report.result = &result;
        report.features = &tracer->Features();
        report.peakRssBytes = PeakRssBytes();
        report.sceneBytes = tracer->MemoryBytes();
        bool json = o.stats == "json" || (o.stats.empty() && !statsFile.empty());
        std::string text = json ? FormatStatsJson(report) : FormatStatsText(report);
        if (!statsFile.empty()) {
            if (!WriteFileAtomically(statsFile, text, &error)) {
                std::cerr << "snell: error: " << error << "\n";
                return kSceneError;
            }
        } else if (json) {
            std::cout << text << std::flush;
        } else {
            std::cerr << text;
        }
    }
    if (!written) return kSceneError;
    return result.interrupted ? kInterrupted : kOk;
}

int Run(const RenderOptions& o, const CLI::App& command) {
    render::RenderSettings settings = Settings(o, command);
    AnimationPlan plan;
    if (std::string error; !PlanAnimation(o.animation, &plan, &error))
        throw CLI::ValidationError("animation", error);
    render::ImageFormat format = render::ParseImageFormat(o.format);
    if (format == render::ImageFormat::FromExtension && !o.output.empty())
        format = render::FormatOfPath(o.output);
    if (format == render::ImageFormat::FromExtension) format = render::ImageFormat::Png;
    std::string outputPath = OutputPath(o, format);

    ProgressLine progress(!o.noProgress && isatty(STDERR_FILENO),
                          plan.active ? plan.frames.size() : 1);
    FrameContext context{o, settings, format, progress};
    if (settings.pieceCount > 0) {
        PieceHeader& p = context.piece;
        p.width = settings.width;
        p.height = settings.height;
        p.tileSize = settings.tileSize;
        p.tile = settings.pieceIndex + 1;
        p.tiles = settings.pieceCount;
        p.firstFrame = plan.firstFrame;
        p.lastFrame = plan.lastFrame;
        p.frameDigits = plan.active ? plan.digits : 0;
        p.baseImage = fs::path(outputPath).filename().string();
        p.format = render::FormatExtension(format);
        p.bits = o.bits;
        p.options = PixelOptions(o, settings);
    }
    if (!plan.active) return RenderFrame(context, o.input, outputPath, o.statsFile);
    // POV-Ray's internal animation loop: the frames in order, each a fresh parse with its own
    // clock, each image under its own numbered name. A failed frame stops the loop; the
    // frames written before it stay (each was written atomically).
    for (std::size_t k = 0; k < plan.frames.size(); ++k) {
        SceneInput input = o.input;
        input.animation = plan.frames[k];
        int number = input.animation.frameNumber;
        context.frameIndex = k;
        std::string stats = o.statsFile.empty()
                                ? std::string()
                                : FrameOutputPath(o.statsFile, number, plan.digits);
        int code = RenderFrame(context, input, FrameOutputPath(outputPath, number, plan.digits),
                               stats);
        if (code != kOk) {
            std::cerr << "snell: error: frame " << number << " (" << k + 1 << " of "
                      << plan.frames.size() << ") failed; the " << k
                      << " frames before it are written\n";
            return code;
        }
    }
    return kOk;
}

}  // namespace

void RegisterRenderCommand(CLI::App& app, CommandState& state) {
    auto o = std::make_shared<RenderOptions>();
    CLI::App* render = app.add_subcommand(
        "render",
        "Render a scene to an image.\n"
        "Defaults: 640x480 (POV-Ray's default is 160x120; snell picks a more useful size), "
        "anti-aliasing off, all cores, output <scene name>.png in the current folder.\n"
        "Exit codes: 0 ok, 1 scene/render/write error, 2 usage error, 130 interrupted "
        "(Ctrl-C writes the tiles finished so far).");
    // -h is the image height here, as in POV-Ray's +H; help stays on --help.
    render->set_help_flag("--help", "Print this help and exit");
    o->input.AddOptions(*render);
    render->add_option("-o,--output", o->output,
                       "Output image (a folder gets <scene>.<ext> inside; no extension adds the "
                       "format's); default <scene>.png in the current folder");
    render->add_option("-w,--width", o->width, "Image width in pixels")
        ->check(CLI::Range(1, 1 << 16))
        ->capture_default_str();
    render->add_option("-h,--height", o->height, "Image height in pixels")
        ->check(CLI::Range(1, 1 << 16))
        ->capture_default_str();
    render
        ->add_option("--spp", o->spp,
                     "Stratified supersampling: N samples per pixel, rounded to k*k jittered "
                     "strata (for convergence studies; excludes --aa adaptive)")
        ->check(CLI::Range(1, 1 << 16));
    render
        ->add_option("--aa", o->aa,
                     "Anti-aliasing: off, or adaptive[=THRESHOLD] (POV-Ray's +A, default "
                     "threshold 0.3 on |dr|+|dg|+|db| of gamma-2.5 encoded colours)")
        ->capture_default_str();
    render
        ->add_option("--aa-method", o->aaMethod,
                     "1: POV-Ray +AM1 (supersample differing pixels with an R x R grid plus "
                     "the centre); 2: +AM2 (recursive corner subdivision)")
        ->check(CLI::IsMember({1, 2}))
        ->capture_default_str();
    render->add_option("--aa-depth", o->aaDepth, "Anti-aliasing depth R (POV-Ray's +R)")
        ->check(CLI::Range(1, 9))
        ->capture_default_str();
    render
        ->add_option("--jitter", o->jitter,
                     "Sample jitter amount 0..1 (POV-Ray's +J; 0 = regular grid). Default: 1, "
                     "but 0 when the scene's textures are filtered (a filtered sample already "
                     "covers its stratum)")
        ->check(CLI::Range(0.0, 1.0));
    render->add_option("--threads", o->threads, "Worker threads (0 = all cores)")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    render
        ->add_flag("--stats{text}", o->stats,
                   "Print statistics: --stats (text, to stderr) or --stats=json (to stdout, "
                   "or to --stats-file)")
        ->check(CLI::IsMember({"text", "json"}));
    render->add_option("--stats-file", o->statsFile, "Write the statistics (JSON) to this file");
    render
        ->add_option("--texture-filter", o->textureFilter,
                     "none | distance | differentials (default: the scene's global_settings, "
                     "else differentials)")
        ->check(CLI::IsMember({"none", "distance", "differentials"}));
    render
        ->add_option("--isosurface-method", o->isosurfaceMethod,
                     "certified (default: interval root isolation, no max_gradient needed) | "
                     "pov (POV-Ray's max_gradient bisection)")
        ->check(CLI::IsMember({"certified", "pov"}));
    render
        ->add_option("--format", o->format,
                     "png | exr | ppm | tiff (default: from the output's extension, else png)")
        ->check(CLI::IsMember({"png", "exr", "ppm", "tiff"}));
    render->add_option("--bits", o->bits, "Bits per channel for png/ppm/tiff (sRGB-encoded)")
        ->check(CLI::IsMember({8, 16}))
        ->capture_default_str();
    render->add_option("--start-row", o->startRow,
                       "Partial render, first row (1-based, or a fraction 0.0..1.0; +SR)");
    render->add_option("--end-row", o->endRow, "Partial render, last row (+ER)");
    render->add_option("--start-col", o->startCol, "Partial render, first column (+SC)");
    render->add_option("--end-col", o->endCol, "Partial render, last column (+EC)");
    render
        ->add_option("--aov", o->aovs,
                     "Also write an AOV image: footprint[=FILE] (the texture-space footprint "
                     "width per pixel, as FILE.exr floats and a FILE.png false-colour log "
                     "scale; default <output stem>.footprint.exr/.png). Repeatable")
        ->allow_extra_args(false);
    AddPixelTraceOptions(*render, o->trace);
    o->animation.AddOptions(*render);
    // Listed for --help only: `render --ini F.ini[Section]` is replaced by the
    // file's options where it stands (app/pov_args.cpp ExpandIniOptions, before parsing).
    render->add_option("--ini", o->ini,
                       "Read POV-Ray options from an .ini file, FILE.ini or FILE.ini[Section] "
                       "(read where it stands: a later option wins)");
    // The scene may be named more than once (an .ini's Input_File_Name, then the command
    // line): the last one wins, as in POV-Ray.
    render->get_option("file")->allow_extra_args();
    render->add_option("--tile", o->tile,
                       "Render piece K of N (blocks of the image's 32x32 grid) into "
                       "<output>.tile-K-of-N.piece for `snell merge`; an existing complete piece "
                       "of the same scene and options is kept");
    render->add_flag("--no-progress", o->noProgress,
                     "No progress line (it is shown only when stderr is a terminal)");
    // POV-Ray lets a later switch override an earlier one (an .ini file, then the command
    // line): the last value of a repeated option wins here too.
    for (CLI::Option* option : render->get_options())
        if (option->get_expected_min() > 0 && option->get_items_expected_max() <= 1)
            option->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
    render->callback([o, render, &state] { state.exitCode = Run(*o, *render); });
}

}  // namespace snell::app
