// `snell converge`: error against run time. Renders a converged reference of a scene, then
// each quality setting (stratified supersampling, POV-Ray style adaptive anti-aliasing,
// texture filters), and measures wall time and error against the reference. Writes a CSV, an
// SVG plot with the Pareto front, and the images; optionally adds POV-Ray's own AA settings,
// each against POV-Ray's own converged reference.

#include "app/commands.h"
#include "app/image_metrics.h"
#include "app/os_util.h"
#include "app/pov_export.h"
#include "app/scene_input.h"
#include "app/svg_plot.h"
#include "render/render_driver.h"
#include "render/sampler.h"
#include "render/tracer.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <unistd.h>
#include <vector>

namespace snell::app {

namespace fs = std::filesystem;

namespace {

/// Renders longer than this are timed once; shorter ones take the median of three runs.
constexpr double kRepeatBelowSeconds = 2.0;

struct ConvergeOptions {
    SceneInput input;
    std::string outputDir;
    int width = 320;
    int height = 240;
    int referenceSpp = 0;  ///< 0: 1024, or 256 with --quick
    int threads = 0;
    std::string povray;   ///< empty: no POV-Ray curve
    int povrayScale = 0;  ///< 0: 4, or 2 with --quick
    bool quick = false;
};

enum class Method { Single, Stratified, Adaptive, PovraySingle, PovrayAdaptive };

const char* MethodName(Method m) {
    switch (m) {
        case Method::Single:
            return "single";
        case Method::Stratified:
            return "stratified";
        case Method::Adaptive:
            return "adaptive";
        case Method::PovraySingle:
            return "povray-single";
        case Method::PovrayAdaptive:
            return "povray-adaptive";
    }
    return "?";
}

bool IsPovray(Method m) { return m == Method::PovraySingle || m == Method::PovrayAdaptive; }

/// One quality setting: how the pixels are sampled and how textures are filtered.
struct Setting {
    Method method = Method::Single;
    double value = 1;  ///< samples per pixel (single, stratified) or the AA threshold
    scene::TextureFilter filter = scene::TextureFilter::None;

    const char* Parameter() const {
        return method == Method::Adaptive || method == Method::PovrayAdaptive ? "threshold" : "spp";
    }
    std::string ValueText() const {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%g", value);
        return buf;
    }
    /// File stem and table key, e.g. "stratified-16-none", "adaptive-0.1-differentials".
    std::string Name() const {
        std::string name = MethodName(method);
        if (method != Method::Single && method != Method::PovraySingle) name += "-" + ValueText();
        if (!IsPovray(method)) name += std::string("-") + scene::TextureFilterName(filter);
        return name;
    }
    /// The marker label in the plot.
    std::string Label() const {
        switch (method) {
            case Method::Single:
            case Method::PovraySingle:
                return "1 spp";
            case Method::Stratified:
                return ValueText() + " spp";
            default:
                return "+A" + ValueText();
        }
    }
    /// The plot curve this setting belongs to.
    std::string Family() const {
        if (IsPovray(method)) return "POV-Ray +AM1 +R3 (own reference)";
        if (filter == scene::TextureFilter::None)
            return method == Method::Stratified ? "stratified, point-sampled textures"
                                                : "adaptive +AM1 +R3, point-sampled";
        return std::string(scene::TextureFilterName(filter)) + " texture filter";
    }
};

/// The settings measured, in order. The point-sampled (filter none) adaptive 0.3 and 4 spp
/// settings serve the "none combined with AA" comparisons, so they are not repeated.
std::vector<Setting> Settings(bool quick, bool povray) {
    using TF = scene::TextureFilter;
    std::vector<Setting> list;
    for (int spp : {1, 4, 16, 64}) list.push_back({Method::Stratified, double(spp), TF::None});
    list.push_back({Method::Single, 1, TF::None});
    std::vector<double> thresholds =
        quick ? std::vector<double>{0.3} : std::vector<double>{0.3, 0.1, 0.03};
    for (double t : thresholds) list.push_back({Method::Adaptive, t, TF::None});
    for (TF f : {TF::Distance, TF::Differentials}) {
        list.push_back({Method::Single, 1, f});
        if (quick) continue;
        list.push_back({Method::Adaptive, 0.3, f});
        list.push_back({Method::Stratified, 4, f});
    }
    if (povray) {
        list.push_back({Method::PovraySingle, 1, TF::None});
        for (double t : thresholds) list.push_back({Method::PovrayAdaptive, t, TF::None});
    }
    return list;
}

struct Measurement {
    Setting setting;
    double seconds = 0;  ///< median wall time
    int runs = 0;
    std::uint64_t cameraRays = 0;
    double meanSpp = 0;  ///< camera samples per pixel actually traced (adaptive varies)
    ImageMetrics metrics;
};

struct Rendered {
    render::Image image;
    double seconds = 0;
    int runs = 0;
    std::uint64_t cameraRays = 0;
    std::uint64_t samples = 0;
};

double Median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

/// Renders `setting` with snell: Tracer::Build (its samples-per-pixel scales the ray
/// differentials) plus RenderImage, timed together, repeated when short. Parsing is shared by
/// all settings and not part of the time.
std::optional<Rendered> RenderSnell(const scene::Scene& scene, const Setting& setting,
                                    const ConvergeOptions& o, bool repeat,
                                    support::Diagnostics& diags) {
    render::RenderSettings rs;
    rs.width = o.width;
    rs.height = o.height;
    rs.threads = o.threads;
    if (setting.method == Method::Stratified) {
        rs.antiAlias = render::AntiAlias::Stratified;
        rs.samplesPerPixel = static_cast<int>(setting.value);
    } else if (setting.method == Method::Adaptive) {
        rs.antiAlias = render::AntiAlias::Adaptive;
        rs.aaThreshold = setting.value;
        rs.aaMethod = 1;  // POV-Ray's default; +AM2's shared corners widen a filtered footprint
        rs.aaDepth = 3;
    }
    render::TraceOptions to;
    to.textureFilter = setting.filter;
    to.width = o.width;
    to.height = o.height;
    to.samplesPerPixel = rs.antiAlias == render::AntiAlias::Stratified ? rs.samplesPerPixel : 1;

    Rendered out;
    std::vector<double> times;
    for (int run = 0; run < 3; ++run) {
        Clock::time_point start = Clock::now();
        std::unique_ptr<render::Tracer> tracer = render::Tracer::Build(scene, to, diags);
        if (!tracer || diags.ErrorCount() > 0) return std::nullopt;
        render::RenderResult result = render::RenderImage(*tracer, rs);
        times.push_back(SecondsSince(start));
        if (run == 0) {
            out.image = std::move(result.image);
            out.cameraRays = result.stats.cameraRays;
            out.samples = result.samples;
        } else if (result.image.pixels != out.image.pixels) {
            std::cerr << "snell: warning: " << setting.Name()
                      << ": repeated renders differ (the driver should be deterministic)\n";
        }
        if (!repeat || times[0] > kRepeatBelowSeconds) break;
    }
    out.seconds = Median(times);
    out.runs = static_cast<int>(times.size());
    return out;
}

/// Averages `factor` x `factor` blocks: the pixel integral of an image rendered at `factor`
/// times the resolution.
render::Image BoxDownsample(const render::Image& big, int factor) {
    render::Image small;
    small.width = big.width / factor;
    small.height = big.height / factor;
    small.pixels.assign(static_cast<std::size_t>(small.width) * small.height, glm::vec3(0));
    const double norm = 1.0 / (double(factor) * factor);
    for (int y = 0; y < small.height; ++y)
        for (int x = 0; x < small.width; ++x) {
            glm::dvec3 sum(0.0);
            for (int j = 0; j < factor; ++j)
                for (int i = 0; i < factor; ++i)
                    sum += glm::dvec3(big.At(x * factor + i, y * factor + j));
            small.At(x, y) = glm::vec3(sum * norm);
        }
    return small;
}

/// The number after `key` in POV-Ray's render statistics ("Samples:   16846"), 0 if absent.
std::uint64_t LoggedCount(const std::string& logPath, const std::string& key) {
    std::ifstream in(logPath);
    std::string line;
    while (std::getline(in, line)) {
        std::size_t at = line.find(key);
        if (at == std::string::npos) continue;
        return std::strtoull(line.c_str() + at + key.size(), nullptr, 10);
    }
    return 0;
}

/// Runs POV-Ray on the scene, writing EXR; the scene's folder and -L paths go on its library
/// path as in `snell compare`.
class PovrayRunner {
  public:
    PovrayRunner(std::string exe, std::string input, std::string dir, const ConvergeOptions& o)
        : exe(std::move(exe)), input(std::move(input)), dir(std::move(dir)), o(o) {}

    /// `quality` are POV-Ray's AA switches; `scale` multiplies the resolution.
    std::optional<Rendered> Render(const std::string& name, const std::vector<std::string>& quality,
                                   int scale, bool repeat) const {
        std::string output = dir + "/" + name + ".exr";
        std::string log = dir + "/" + name + ".log";
        std::vector<std::string> args{exe,
                                      "+I" + input,
                                      "+O" + output,
                                      "+FE",
                                      "+W" + std::to_string(o.width * scale),
                                      "+H" + std::to_string(o.height * scale),
                                      "-D",
                                      "-V",
                                      "-GD",
                                      "-GR"};  // the statistics stream gives the samples
        int threads =
            o.threads > 0 ? o.threads : static_cast<int>(std::thread::hardware_concurrency());
        args.push_back("+WT" + std::to_string(std::max(1, threads)));
        args.insert(args.end(), quality.begin(), quality.end());
        std::vector<std::string> sceneArgs = o.input.PovrayArgs();
        args.insert(args.end(), sceneArgs.begin(), sceneArgs.end());
        std::error_code ec;

        Rendered out;
        std::vector<double> times;
        for (int run = 0; run < 3; ++run) {
            fs::remove(output, ec);
            Clock::time_point start = Clock::now();
            int status = RunProcess(args, dir, log);
            times.push_back(SecondsSince(start));
            std::string error;
            if (status != 0 || !render::ReadImage(output, out.image, &error)) {
                std::cerr << "snell: error: POV-Ray failed on '" << input << "' (exit status "
                          << status << "); its log, " << log << ", ends:\n"
                          << LastLines(log, 12);
                return std::nullopt;
            }
            if (!repeat || times[0] > kRepeatBelowSeconds) break;
        }
        fs::remove(output, ec);
        out.samples = LoggedCount(log, "Samples:");
        out.cameraRays = out.samples;
        out.seconds = Median(times);
        out.runs = static_cast<int>(times.size());
        return out;
    }

  private:
    std::string exe, input, dir;
    const ConvergeOptions& o;
};

/// POV-Ray's switches for a setting (jitter on, as snell's point-sampled adaptive settings).
std::vector<std::string> PovrayQuality(const Setting& s) {
    if (s.method == Method::PovraySingle) return {"-A"};
    return {"+A" + s.ValueText(), "+AM1", "+R3", "+J1"};
}

std::string General(double v) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

std::string CsvText(const std::vector<Measurement>& rows, const std::string& header) {
    std::string csv = header;
    csv +=
        "setting,method,parameter,value,texture_filter,seconds,runs,rmse,psnr,relmse,ssim,"
        "rmse_linear,camera_rays,mean_spp,reference\n";
    for (const Measurement& m : rows) {
        const Setting& s = m.setting;
        csv += s.Name() + "," + MethodName(s.method) + "," + s.Parameter() + "," + s.ValueText() +
               "," + scene::TextureFilterName(s.filter) + "," + General(m.seconds) + "," +
               std::to_string(m.runs) + "," + General(m.metrics.rmse) + "," +
               General(m.metrics.psnr) + "," + General(m.metrics.relMse) + "," +
               General(m.metrics.ssim) + "," + General(m.metrics.rmseLinear) + "," +
               std::to_string(m.cameraRays) + "," + General(m.meanSpp) + "," +
               (IsPovray(s.method) ? "povray" : "snell") + "\n";
    }
    return csv;
}

std::string PlotSvg(const std::vector<Measurement>& rows, const std::string& title,
                    const std::string& subtitle) {
    LogLogPlot plot;
    plot.title = title;
    plot.subtitle = subtitle;
    plot.xLabel = "wall time (s, build + render; POV-Ray: whole run)";
    plot.yLabel = "RMSE against the converged reference (sRGB display values)";
    std::vector<PlotPoint> snellPoints;
    // Each curve runs from the cheapest sampling to the densest (mean samples per pixel), not
    // by measured time, which is noisy on a shared machine.
    std::vector<Measurement> ordered = rows;
    std::stable_sort(
        ordered.begin(), ordered.end(),
        [](const Measurement& a, const Measurement& b) { return a.meanSpp < b.meanSpp; });
    for (const Measurement& m : ordered) {
        std::string family = m.setting.Family();
        auto it = std::find_if(plot.series.begin(), plot.series.end(),
                               [&](const PlotSeries& s) { return s.name == family; });
        if (it == plot.series.end()) {
            plot.series.push_back({family, {}});
            it = plot.series.end() - 1;
        }
        PlotPoint p{m.seconds, m.metrics.rmse, m.setting.Label()};
        it->points.push_back(p);
        // POV-Ray's errors are against another reference: its points stay off snell's front.
        if (!IsPovray(m.setting.method)) snellPoints.push_back(p);
    }
    for (std::size_t i : ParetoFront(snellPoints)) plot.paretoFront.push_back(snellPoints[i]);
    return RenderSvg(plot);
}

void PrintTable(const std::vector<Measurement>& rows) {
    std::printf("%-30s %5s %9s %9s %8s %9s %7s %11s\n", "setting", "spp", "seconds", "RMSE", "PSNR",
                "relMSE", "SSIM", "camera rays");
    for (const Measurement& m : rows) {
        std::printf("%-30s %5.1f %9.4f %9.5f %8.2f %9.3g %7.4f %11llu%s\n",
                    m.setting.Name().c_str(), m.meanSpp, m.seconds, m.metrics.rmse, m.metrics.psnr,
                    m.metrics.relMse, m.metrics.ssim, static_cast<unsigned long long>(m.cameraRays),
                    IsPovray(m.setting.method) ? "  (vs POV-Ray reference)" : "");
    }
}

const Measurement* Find(const std::vector<Measurement>& rows, Method method, double value,
                        scene::TextureFilter filter) {
    for (const Measurement& m : rows)
        if (m.setting.method == method && m.setting.value == value && m.setting.filter == filter)
            return &m;
    return nullptr;
}

/// The comparison issue 4 asks for: filtered 1-spp rendering against point sampling,
/// the ray-length filter, and 16-spp supersampling.
void PrintSummary(const std::vector<Measurement>& rows) {
    using TF = scene::TextureFilter;
    const Measurement* diff = Find(rows, Method::Single, 1, TF::Differentials);
    const Measurement* none = Find(rows, Method::Single, 1, TF::None);
    const Measurement* dist = Find(rows, Method::Single, 1, TF::Distance);
    const Measurement* s16 = Find(rows, Method::Stratified, 16, TF::None);
    if (!diff || !none || !dist || !s16) return;
    std::printf("1 spp RMSE: differentials %.5f, distance %.5f, none %.5f (differentials %s)\n",
                diff->metrics.rmse, dist->metrics.rmse, none->metrics.rmse,
                diff->metrics.rmse < dist->metrics.rmse && diff->metrics.rmse < none->metrics.rmse
                    ? "lowest"
                    : "not lowest");
    std::printf(
        "16 spp point-sampled: RMSE %.5f in %.3f s; 1 spp differentials: RMSE %.5f in "
        "%.3f s (%.2fx the time, RMSE %s)\n",
        s16->metrics.rmse, s16->seconds, diff->metrics.rmse, diff->seconds,
        s16->seconds > 0 ? diff->seconds / s16->seconds : 0.0,
        diff->metrics.rmse <= s16->metrics.rmse ? "at most 16 spp's" : "above 16 spp's");
    // The cheapest of snell's settings that is at least as good, whatever its method.
    const Measurement* fastest = nullptr;
    for (const Measurement& m : rows)
        if (!IsPovray(m.setting.method) && m.metrics.rmse <= s16->metrics.rmse &&
            (!fastest || m.seconds < fastest->seconds))
            fastest = &m;
    if (fastest && s16->seconds > 0)
        std::printf(
            "fastest setting with RMSE at most 16 spp's: %s, RMSE %.5f in %.3f s (%.2fx "
            "the time)\n",
            fastest->setting.Name().c_str(), fastest->metrics.rmse, fastest->seconds,
            fastest->seconds / s16->seconds);
}

bool WriteImages(const std::string& dir, const std::string& stem, const render::Image& image,
                 bool exr) {
    std::string error;
    render::WriteOptions png, exrOptions;
    exrOptions.format = render::ImageFormat::Exr;
    bool ok = render::WriteImage(dir + "/" + stem + ".png", image, png, &error);
    if (ok && exr) ok = render::WriteImage(dir + "/" + stem + ".exr", image, exrOptions, &error);
    if (!ok) std::cerr << "snell: error: " << error << "\n";
    return ok;
}

int Run(const ConvergeOptions& given) {
    ConvergeOptions o = given;
    if (o.referenceSpp == 0) o.referenceSpp = o.quick ? 256 : 1024;
    if (o.povrayScale == 0) o.povrayScale = o.quick ? 2 : 4;
    const int k = render::StratifiedGridSize(o.referenceSpp);
    const bool withPovray = !o.povray.empty();

    std::string povrayExe;
    if (withPovray) {
        povrayExe = FindOnPath(o.povray);
        if (povrayExe.empty() || ::access(povrayExe.c_str(), X_OK) != 0) {
            std::cerr << "snell: error: POV-Ray not found ('" << o.povray
                      << "'); install it (scripts/install-deps) or pass --povray=PATH\n";
            return kSceneError;
        }
    }
    std::string dirName = o.outputDir;
    if (dirName.empty()) dirName = fs::path(o.input.file).stem().string() + "-converge";
    std::error_code ec;
    fs::create_directories(dirName, ec);
    if (!fs::is_directory(dirName, ec)) {
        std::cerr << "snell: error: cannot create output folder '" << dirName << "'\n";
        return kSceneError;
    }
    const std::string dir = fs::absolute(dirName, ec).string();

    support::SourceManager sources;
    support::Diagnostics diags(sources, &std::cerr);
    Clock::time_point parseStart = Clock::now();
    std::optional<scene::Scene> scene = LoadSceneAtSize(o.input, o.width, o.height, sources, diags);
    double parseSeconds = SecondsSince(parseStart);
    if (!scene) return kSceneError;

    char refText[256];
    std::snprintf(refText, sizeof refText,
                  "stratified %d spp (%dx%d jittered strata per pixel), texture filter none", k * k,
                  k, k);
    std::printf("snell converge: %s at %dx%d (parse %.3f s, not in the times)\n",
                o.input.file.c_str(), o.width, o.height, parseSeconds);
    std::printf("reference: %s\n", refText);
    std::fflush(stdout);

    std::cerr << "converge: reference (" << k * k << " spp)...\n";
    Setting refSetting{Method::Stratified, double(k * k), scene::TextureFilter::None};
    std::optional<Rendered> reference = RenderSnell(*scene, refSetting, o, false, diags);
    if (!reference) return kSceneError;
    std::printf("reference time: %.3f s, %llu camera rays\n", reference->seconds,
                static_cast<unsigned long long>(reference->cameraRays));
    if (!WriteImages(dir, "reference", reference->image, true)) return kSceneError;

    std::optional<PovrayRunner> povray;
    std::optional<Rendered> povReference;
    std::string povRefText;
    if (withPovray) {
        // POV-Ray reads the original file unless snell's extensions (or --declare values,
        // which its Declare= would round) need the evaluated scene written out.
        std::string povInput = fs::absolute(o.input.file, ec).string();
        if (scene->features.usesExtensions || !o.input.declares.empty()) {
            PovExport exported = ExportPov(*scene, {o.input.file});
            for (const std::string& w : exported.warnings)
                std::cerr << "snell: warning: " << w << "\n";
            povInput = dir + "/scene.pov";
            std::string error;
            if (!WriteFileAtomically(povInput, exported.text, &error)) {
                std::cerr << "snell: error: " << error << "\n";
                return kSceneError;
            }
        }
        povray.emplace(povrayExe, povInput, dir, o);
        // +A0.0 supersamples every pixel that differs from a neighbour at all, with a 3x3
        // jittered grid; at `scale` times the resolution and box-filtered that is
        // (3 scale)^2 stratified samples per output pixel.
        povRefText = "POV-Ray at " + std::to_string(o.povrayScale) +
                     "x resolution, +A0.0 +AM1 "
                     "+R3 +J1, box-downsampled (" +
                     std::to_string(9 * o.povrayScale * o.povrayScale) +
                     " jittered samples per pixel where it varies)";
        std::printf("POV-Ray reference: %s\n", povRefText.c_str());
        std::fflush(stdout);
        std::cerr << "converge: POV-Ray reference...\n";
        std::optional<Rendered> big = povray->Render(
            "povray-reference-big", {"+A0.0", "+AM1", "+R3", "+J1"}, o.povrayScale, false);
        if (!big) return kSceneError;
        if (big->image.width != o.width * o.povrayScale ||
            big->image.height != o.height * o.povrayScale) {
            std::cerr << "snell: error: POV-Ray wrote a " << big->image.width << "x"
                      << big->image.height << " image\n";
            return kSceneError;
        }
        povReference.emplace();
        povReference->image = BoxDownsample(big->image, o.povrayScale);
        povReference->seconds = big->seconds;
        std::printf("POV-Ray reference time: %.3f s\n", big->seconds);
        if (!WriteImages(dir, "povray-reference", povReference->image, true)) return kSceneError;
    }

    std::vector<Measurement> rows;
    const double pixels = double(o.width) * o.height;
    for (const Setting& s : Settings(o.quick, withPovray)) {
        std::cerr << "converge: " << s.Name() << "...\n";
        std::optional<Rendered> r = IsPovray(s.method)
                                        ? povray->Render(s.Name(), PovrayQuality(s), 1, true)
                                        : RenderSnell(*scene, s, o, true, diags);
        if (!r) return kSceneError;
        Measurement m;
        m.setting = s;
        m.seconds = r->seconds;
        m.runs = r->runs;
        // POV-Ray prints no sample count without anti-aliasing: one per pixel.
        if (s.method == Method::PovraySingle && r->samples == 0)
            r->samples = r->cameraRays = static_cast<std::uint64_t>(pixels);
        m.cameraRays = r->cameraRays;
        m.meanSpp = double(r->samples) / pixels;
        const render::Image& ref = IsPovray(s.method) ? povReference->image : reference->image;
        if (!CompareImages(r->image, ref, PixelMask{}, m.metrics)) {
            std::cerr << "snell: error: " << s.Name() << ": image is " << r->image.width << "x"
                      << r->image.height << ", expected " << o.width << "x" << o.height << "\n";
            return kSceneError;
        }
        if (!WriteImages(dir, s.Name(), r->image, false)) return kSceneError;
        rows.push_back(m);
    }

    std::string header = "# snell converge: " + o.input.file + " at " + std::to_string(o.width) +
                         "x" + std::to_string(o.height) + "\n" +
                         "# reference: " + std::string(refText) + "\n";
    if (withPovray) header += "# povray rows: against " + povRefText + "\n";
    header +=
        "# seconds: median of 3 runs (1 run above 2 s); snell: build + render, POV-Ray: "
        "the whole process\n";
    std::string error;
    if (!WriteFileAtomically(dir + "/converge.csv", CsvText(rows, header), &error) ||
        !WriteFileAtomically(
            dir + "/converge.svg",
            PlotSvg(rows,
                    "snell converge: " + fs::path(o.input.file).filename().string() + " " +
                        std::to_string(o.width) + "x" + std::to_string(o.height),
                    "reference: " + std::string(refText) +
                        (withPovray ? "; POV-Ray against its own" : "")),
            &error)) {
        std::cerr << "snell: error: " << error << "\n";
        return kSceneError;
    }
    PrintTable(rows);
    PrintSummary(rows);
    std::printf("output: %s/{converge.csv,converge.svg,reference.exr,<setting>.png}\n",
                dir.c_str());
    return kOk;
}

}  // namespace

void RegisterConvergeCommand(CLI::App& app, CommandState& state) {
    auto o = std::make_shared<ConvergeOptions>();
    CLI::App* converge = app.add_subcommand(
        "converge",
        "Error against run time: render a converged reference (stratified supersampling, "
        "point-sampled textures), then each quality setting (stratified 1/4/16/64 spp, "
        "adaptive +A0.3/0.1/0.03 +AM1 +R3, texture filters none/distance/differentials at "
        "1 spp and with AA), and write DIR/converge.csv, DIR/converge.svg (RMSE against time, "
        "log-log, Pareto front) and the images.");
    converge->set_help_flag("--help", "Print this help message and exit");  // -h is the height
    o->input.AddOptions(*converge);
    converge->add_option("-o,--output-dir", o->outputDir,
                         "Folder for the CSV, plot and images (default: SCENE-converge)");
    converge->add_option("-w,--width", o->width, "Image width")
        ->capture_default_str()
        ->check(CLI::Range(1, 16384));
    converge->add_option("-h,--height", o->height, "Image height")
        ->capture_default_str()
        ->check(CLI::Range(1, 16384));
    converge
        ->add_option("--reference-spp", o->referenceSpp,
                     "Samples per pixel of the reference, rounded to k*k (default 1024; 256 "
                     "with --quick)")
        ->check(CLI::Range(1, 1 << 16));
    converge->add_option("--threads", o->threads, "Threads (0 = all cores)")
        ->capture_default_str()
        ->check(CLI::NonNegativeNumber);
    converge
        ->add_option("--povray", o->povray,
                     "Add POV-Ray's own AA settings as a curve, against POV-Ray's own "
                     "converged reference; optional executable (write --povray=PATH)")
        ->expected(0, 1)
        ->default_str("povray");
    converge
        ->add_option("--povray-reference-scale", o->povrayScale,
                     "Resolution factor of POV-Ray's reference (default 4; 2 with --quick)")
        ->check(CLI::Range(1, 16));
    converge->add_flag("--quick", o->quick,
                       "Small reference (256 spp) and a subset of settings (for tests)");
    converge->callback([o, &state] { state.exitCode = Run(*o); });
}

}  // namespace snell::app
