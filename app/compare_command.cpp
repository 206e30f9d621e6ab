// `snell export-pov` (scene -> POV-Ray 3.7 file) and `snell compare` (render a scene with snell
// and with POV-Ray 3.7, write both images, a difference and a side-by-side, print metrics).

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>

#include "app/commands.h"
#include "app/image_metrics.h"
#include "app/os_util.h"
#include "app/pov_export.h"
#include "app/scene_input.h"
#include "render/render_driver.h"
#include "render/tracer.h"

namespace snell::app {

namespace fs = std::filesystem;

namespace {

void PrintWarnings(const std::vector<std::string>& warnings) {
    for (const std::string& w : warnings) std::cerr << "snell: warning: " << w << "\n";
}

std::string JsonString(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        switch (c) {
            case '"': out += "\\\""; break;
            case '\\': out += "\\\\"; break;
            case '\n': out += "\\n"; break;
            case '\t': out += "\\t"; break;
            default:
                if (static_cast<unsigned char>(c) < 0x20) {
                    char buf[8];
                    std::snprintf(buf, sizeof buf, "\\u%04x", c);
                    out += buf;
                } else {
                    out += c;
                }
        }
    }
    return out + "\"";
}

std::string JsonNumber(double v) {
    if (!std::isfinite(v)) return "null";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

/// `--aa off | adaptive[=THRESHOLD]`, the same spelling as `snell render`.
bool ParseAntiAlias(const std::string& text, render::RenderSettings& settings,
                    std::string* error) {
    if (text == "off" || text == "none") {
        settings.antiAlias = render::AntiAlias::Off;
        return true;
    }
    if (text.rfind("adaptive", 0) == 0) {
        settings.antiAlias = render::AntiAlias::Adaptive;
        std::string rest = text.substr(8);
        if (rest.empty()) return true;
        if (rest[0] == '=') {
            char* end = nullptr;
            double thr = std::strtod(rest.c_str() + 1, &end);
            if (end && *end == '\0' && rest.size() > 1 && thr >= 0 && std::isfinite(thr)) {
                settings.aaThreshold = thr;
                return true;
            }
        }
    }
    *error = "--aa: expected 'off' or 'adaptive[=THRESHOLD]', got '" + text + "'";
    return false;
}

bool ParseRect(const std::string& text, PixelRect& rect) {
    return std::sscanf(text.c_str(), "%d,%d,%d,%d", &rect.x0, &rect.y0, &rect.x1, &rect.y1) ==
               4 &&
           rect.x0 <= rect.x1 && rect.y0 <= rect.y1;
}

bool ParseMasks(const std::vector<std::string>& texts, PixelMask& mask) {
    for (const std::string& text : texts) {
        PixelRect rect;
        if (!ParseRect(text, rect)) {
            std::cerr << "snell: error: --mask: expected X0,Y0,X1,Y1 (inclusive pixels), got '"
                      << text << "'\n";
            return false;
        }
        mask.excluded.push_back(rect);
    }
    return true;
}

std::string MetricsJsonFields(const ImageMetrics& m) {
    std::string j;
    auto field = [&](const char* key, const std::string& value) {
        j += "  " + JsonString(key) + ": " + value + ",\n";
    };
    field("width", std::to_string(m.width));
    field("height", std::to_string(m.height));
    field("compared_pixels", std::to_string(m.comparedPixels));
    field("masked_pixels", std::to_string(m.maskedPixels));
    field("psnr", JsonNumber(m.psnr));
    field("rmse", JsonNumber(m.rmse));
    field("rmse_linear", JsonNumber(m.rmseLinear));
    field("rel_mse", JsonNumber(m.relMse));
    field("ssim", JsonNumber(m.ssim));
    field("within1", JsonNumber(m.within1));
    field("within2", JsonNumber(m.within2));
    field("max_diff_8bit", std::to_string(m.maxDiff8));
    return j;
}

struct ExportOptions {
    SceneInput input;
    std::string output;
};

struct CompareOptions {
    SceneInput input;
    int width = 320;
    int height = 240;
    std::string outputDir;
    std::string povray = "povray";
    std::string aa = "off";
    int aaMethod = 1;
    int aaDepth = 3;
    double jitter = 1.0;
    int threads = 0;
    bool json = false;
    bool alwaysExport = false;
    double diffScale = 10.0;
    std::vector<std::string> masks;
};

/// Everything one comparison measured, for the text and JSON reports.
struct CompareReport {
    std::string scene;
    std::string outputDir;
    std::string povrayInput;
    bool exported = false;
    std::vector<std::string> exportWarnings;
    double snellSeconds = 0, snellParseSeconds = 0, snellBuildSeconds = 0, snellTraceSeconds = 0;
    double povraySeconds = 0;
    ImageMetrics metrics;
    std::size_t masks = 0;
};

void PrintReport(const CompareReport& r, const CompareOptions& o) {
    const ImageMetrics& m = r.metrics;
    std::string aa = o.aa == "off" || o.aa == "none" ? "AA off" : "AA " + o.aa;
    std::printf("snell compare: %s at %dx%d, %s\n", r.scene.c_str(), m.width, m.height,
                aa.c_str());
    std::printf("  snell   %8.3f s  (parse %.3f, build %.3f, trace %.3f)\n", r.snellSeconds,
                r.snellParseSeconds, r.snellBuildSeconds, r.snellTraceSeconds);
    std::printf("  povray  %8.3f s  (%s%s)\n", r.povraySeconds, r.povrayInput.c_str(),
                r.exported ? ", exported by export-pov" : "");
    if (r.snellSeconds > 0)
        std::printf("  time ratio povray/snell: %.2f\n", r.povraySeconds / r.snellSeconds);
    std::printf("  PSNR %.2f dB   RMSE %.5f   SSIM %.5f   relMSE %.3g\n", m.psnr, m.rmse, m.ssim,
                m.relMse);
    std::printf("  within 1/255: %.2f%%   within 2/255: %.2f%%   max difference %d/255\n",
                100 * m.within1, 100 * m.within2, m.maxDiff8);
    if (r.masks)
        std::printf("  masked: %zu pixels in %zu rectangle(s), not compared\n", m.maskedPixels,
                    r.masks);
    std::printf("  images: %s/{snell,povray,diff,side_by_side}.png, snell.exr, povray.exr\n",
                r.outputDir.c_str());
}

void PrintJson(const CompareReport& r) {
    const ImageMetrics& m = r.metrics;
    std::string j = "{\n";
    auto field = [&](const char* key, const std::string& value, bool last = false) {
        j += "  " + JsonString(key) + ": " + value + (last ? "\n" : ",\n");
    };
    field("scene", JsonString(r.scene));
    field("output_dir", JsonString(r.outputDir));
    field("diff", JsonString(r.outputDir + "/diff.png"));
    field("povray_input", JsonString(r.povrayInput));
    field("exported", r.exported ? "true" : "false");
    std::string warnings = "[";
    for (std::size_t i = 0; i < r.exportWarnings.size(); ++i)
        warnings += (i ? ", " : "") + JsonString(r.exportWarnings[i]);
    field("export_warnings", warnings + "]");
    j += MetricsJsonFields(m);
    field("snell_seconds", JsonNumber(r.snellSeconds));
    field("snell_parse_seconds", JsonNumber(r.snellParseSeconds));
    field("snell_build_seconds", JsonNumber(r.snellBuildSeconds));
    field("snell_trace_seconds", JsonNumber(r.snellTraceSeconds));
    field("povray_seconds", JsonNumber(r.povraySeconds));
    field("time_ratio", JsonNumber(r.snellSeconds > 0 ? r.povraySeconds / r.snellSeconds : 0),
          true);
    std::cout << j << "}\n";
}

void RunExport(const ExportOptions& o, CommandState& state) {
    support::SourceManager sources;
    support::Diagnostics diags(sources, &std::cerr);
    auto scene = LoadScene(o.input, sources, diags);
    if (!scene) {
        state.exitCode = kSceneError;
        return;
    }
    PovExport result = ExportPov(*scene, {o.input.file});
    PrintWarnings(result.warnings);
    if (o.output.empty() || o.output == "-") {
        std::fwrite(result.text.data(), 1, result.text.size(), stdout);
        std::fflush(stdout);
    } else {
        std::string error;
        if (!WriteFileAtomically(o.output, result.text, &error)) {
            std::cerr << "snell: error: " << error << "\n";
            state.exitCode = kSceneError;
            return;
        }
    }
    state.exitCode = kOk;
}

/// The POV-Ray command line for the comparison (same size, AA and threads as snell's render).
std::vector<std::string> PovrayArguments(const std::string& exe, const std::string& input,
                                         const std::string& output, const CompareOptions& o,
                                         const render::RenderSettings& settings) {
    std::vector<std::string> args{exe, "+I" + input, "+O" + output, "+FE",
                                  "+W" + std::to_string(o.width),
                                  "+H" + std::to_string(o.height), "-D", "-V",
                                  // -GA would also hide parse errors: keep warnings and fatal
                                  // messages for povray.log, drop the chatty streams.
                                  "-GD", "-GR", "-GS"};
    int threads = settings.threads > 0 ? settings.threads
                                       : static_cast<int>(std::thread::hardware_concurrency());
    args.push_back("+WT" + std::to_string(std::max(1, threads)));
    if (settings.antiAlias == render::AntiAlias::Adaptive) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "+A%g", settings.aaThreshold);
        args.push_back(buf);
        args.push_back("+AM" + std::to_string(settings.aaMethod));
        args.push_back("+R" + std::to_string(settings.aaDepth));
        if (settings.jitter > 0) {
            std::snprintf(buf, sizeof buf, "+J%g", settings.jitter);
            args.push_back(buf);
        } else {
            args.push_back("-J");
        }
    } else {
        args.push_back("-A");
    }
    std::vector<std::string> sceneArgs = o.input.PovrayArgs();
    args.insert(args.end(), sceneArgs.begin(), sceneArgs.end());
    return args;
}

void RunCompare(const CompareOptions& o, CommandState& state) {
    render::RenderSettings settings;
    settings.width = o.width;
    settings.height = o.height;
    settings.threads = o.threads;
    settings.aaMethod = o.aaMethod;
    settings.aaDepth = o.aaDepth;
    settings.jitter = o.jitter;
    std::string error;
    PixelMask mask;
    if (!ParseAntiAlias(o.aa, settings, &error)) {
        std::cerr << "snell: error: " << error << "\n";
        state.exitCode = kUsageError;
        return;
    }
    if (!ParseMasks(o.masks, mask)) {
        state.exitCode = kUsageError;
        return;
    }
    std::string povray = FindOnPath(o.povray);
    if (povray.empty() || ::access(povray.c_str(), X_OK) != 0) {
        std::cerr << "snell: error: POV-Ray not found ('" << o.povray
                  << "'); install it (scripts/install-deps) or pass --povray PATH\n";
        state.exitCode = kSceneError;
        return;
    }

    CompareReport report;
    report.scene = o.input.file;
    report.masks = mask.excluded.size();
    std::string dirName = o.outputDir;
    if (dirName.empty()) dirName = fs::path(o.input.file).stem().string() + "-compare";
    std::error_code ec;
    fs::create_directories(dirName, ec);
    fs::path dir = fs::absolute(dirName, ec);
    if (!fs::is_directory(dir, ec)) {
        std::cerr << "snell: error: cannot create output folder '" << dirName << "'\n";
        state.exitCode = kSceneError;
        return;
    }
    report.outputDir = dir.string();

    // snell, in process: parse + build + trace is the wall time compared with POV-Ray's run.
    auto snellStart = Clock::now();
    support::SourceManager sources;
    support::Diagnostics diags(sources, &std::cerr);
    auto scene = LoadScene(o.input, sources, diags);
    if (!scene) {
        state.exitCode = kSceneError;
        return;
    }
    report.snellParseSeconds = SecondsSince(snellStart);
    render::TraceOptions traceOptions;
    traceOptions.textureFilter = scene::TextureFilter::None;  // POV-Ray point-samples textures
    traceOptions.width = o.width;
    traceOptions.height = o.height;
    traceOptions.samplesPerPixel = 1;
    auto tracer = render::Tracer::Build(*scene, traceOptions, diags);
    if (!tracer) {
        std::cerr << "snell: error: snell could not build the scene for rendering\n";
        state.exitCode = kSceneError;
        return;
    }
    report.snellBuildSeconds = tracer->BuildSeconds();
    render::RenderResult snell = render::RenderImage(*tracer, settings);
    report.snellSeconds = SecondsSince(snellStart);
    report.snellTraceSeconds = snell.traceSeconds;

    const std::string dirText = dir.string();
    render::WriteOptions png, exr;
    exr.format = render::ImageFormat::Exr;
    if (!render::WriteImage(dirText + "/snell.exr", snell.image, exr, &error) ||
        !render::WriteImage(dirText + "/snell.png", snell.image, png, &error)) {
        std::cerr << "snell: error: " << error << "\n";
        state.exitCode = kSceneError;
        return;
    }

    // POV-Ray reads the original file unless it needs snell's extensions translated.
    std::string povInput = fs::absolute(o.input.file, ec).string();
    if (scene->features.usesExtensions || o.alwaysExport) {
        PovExport exported = ExportPov(*scene, {o.input.file});
        report.exportWarnings = exported.warnings;
        PrintWarnings(exported.warnings);
        povInput = dirText + "/scene.pov";
        if (!WriteFileAtomically(povInput, exported.text, &error)) {
            std::cerr << "snell: error: " << error << "\n";
            state.exitCode = kSceneError;
            return;
        }
        report.exported = true;
    } else if (!o.input.declares.empty()) {
        // POV-Ray's Declare=NAME=VALUE keeps only six significant digits; a wrapper file with
        // #declare lines passes the values exactly as written.
        std::string wrapper;
        for (const std::string& d : o.input.declares) {
            auto eq = d.find('=');
            wrapper += "#declare " + d.substr(0, eq) + " = " +
                       (eq == std::string::npos ? std::string("1") : d.substr(eq + 1)) + ";\n";
        }
        wrapper += "#include \"" + povInput + "\"\n";
        povInput = dirText + "/declares.pov";
        if (!WriteFileAtomically(povInput, wrapper, &error)) {
            std::cerr << "snell: error: " << error << "\n";
            state.exitCode = kSceneError;
            return;
        }
    }
    report.povrayInput = povInput;
    const std::string povOutput = dirText + "/povray.exr";
    const std::string povLog = dirText + "/povray.log";
    fs::remove(povOutput, ec);
    auto povStart = Clock::now();
    int status = RunProcess(PovrayArguments(povray, povInput, povOutput, o, settings), dirText,
                            povLog);
    report.povraySeconds = SecondsSince(povStart);
    render::Image pov;
    if (status != 0 || !render::ReadImage(povOutput, pov, &error)) {
        std::cerr << "snell: error: POV-Ray failed on '" << povInput << "' (exit status "
                  << status << "); its log, " << povLog << ", ends:\n"
                  << LastLines(povLog, 12);
        state.exitCode = kSceneError;
        return;
    }
    if (!render::WriteImage(dirText + "/povray.png", pov, png, &error)) {
        std::cerr << "snell: error: " << error << "\n";
        state.exitCode = kSceneError;
        return;
    }
    if (!CompareImages(snell.image, pov, mask, report.metrics)) {
        std::cerr << "snell: error: image sizes differ: snell " << snell.image.width << "x"
                  << snell.image.height << ", POV-Ray " << pov.width << "x" << pov.height << "\n";
        state.exitCode = kSceneError;
        return;
    }
    render::Image diff = DifferenceImage(snell.image, pov, o.diffScale, mask);
    render::Image sideBySide = SideBySide({&snell.image, &pov, &diff});
    if (!render::WriteImage(dirText + "/diff.png", diff, png, &error) ||
        !render::WriteImage(dirText + "/side_by_side.png", sideBySide, png, &error)) {
        std::cerr << "snell: error: " << error << "\n";
        state.exitCode = kSceneError;
        return;
    }
    if (o.json)
        PrintJson(report);
    else
        PrintReport(report, o);
    state.exitCode = kOk;
}

struct ImageDiffOptions {
    std::string test;
    std::string reference;
    std::string output;
    std::vector<std::string> masks;
    double diffScale = 10.0;
    bool json = false;
};

void RunImageDiff(const ImageDiffOptions& o, CommandState& state) {
    PixelMask mask;
    if (!ParseMasks(o.masks, mask)) {
        state.exitCode = kUsageError;
        return;
    }
    render::Image test, reference;
    std::string error;
    if (!render::ReadImage(o.test, test, &error) ||
        !render::ReadImage(o.reference, reference, &error)) {
        std::cerr << "snell: error: " << error << "\n";
        state.exitCode = kSceneError;
        return;
    }
    ImageMetrics m;
    if (!CompareImages(test, reference, mask, m)) {
        std::cerr << "snell: error: image sizes differ: " << test.width << "x" << test.height
                  << " and " << reference.width << "x" << reference.height << "\n";
        state.exitCode = kSceneError;
        return;
    }
    if (!o.output.empty() &&
        !render::WriteImage(o.output, DifferenceImage(test, reference, o.diffScale, mask), {},
                            &error)) {
        std::cerr << "snell: error: " << error << "\n";
        state.exitCode = kSceneError;
        return;
    }
    if (o.json) {
        std::string j = "{\n" + MetricsJsonFields(m);
        j.resize(j.size() - 2);  // the last ",\n"
        std::cout << j << "\n}\n";
    } else {
        std::printf("%s vs %s (%dx%d): PSNR %.2f dB  RMSE %.5f  SSIM %.5f  relMSE %.3g\n"
                    "  within 1/255: %.2f%%  within 2/255: %.2f%%  max difference %d/255\n",
                    o.test.c_str(), o.reference.c_str(), m.width, m.height, m.psnr, m.rmse,
                    m.ssim, m.relMse, 100 * m.within1, 100 * m.within2, m.maxDiff8);
    }
    state.exitCode = kOk;
}

}  // namespace

void RegisterCompareCommands(CLI::App& app, CommandState& state) {
    auto exportOptions = std::make_shared<ExportOptions>();
    CLI::App* exportPov = app.add_subcommand(
        "export-pov", "Write the evaluated scene as a flat POV-Ray 3.7 scene file");
    exportOptions->input.AddOptions(*exportPov);
    exportPov->add_option("-o,--output", exportOptions->output, "Output .pov file (default: stdout)");
    exportPov->callback([exportOptions, &state] { RunExport(*exportOptions, state); });

    auto o = std::make_shared<CompareOptions>();
    CLI::App* compare = app.add_subcommand(
        "compare", "Render a scene with snell and with POV-Ray 3.7 and compare the images");
    compare->set_help_flag("--help", "Print this help message and exit");  // -h is the height
    o->input.AddOptions(*compare);
    compare->add_option("-w,--width", o->width, "Image width")->capture_default_str()
        ->check(CLI::Range(1, 16384));
    compare->add_option("-h,--height", o->height, "Image height")->capture_default_str()
        ->check(CLI::Range(1, 16384));
    compare->add_option("-o,--output-dir", o->outputDir,
                        "Folder for the images and logs (default: SCENE-compare)");
    compare->add_option("--povray", o->povray, "POV-Ray 3.7 executable")->capture_default_str();
    compare->add_option("--aa", o->aa, "Anti-aliasing for both: off | adaptive[=THRESHOLD]")
        ->capture_default_str();
    compare->add_option("--aa-method", o->aaMethod, "Adaptive method, POV-Ray's +AM (1 or 2)")
        ->capture_default_str()->check(CLI::Range(1, 2));
    compare->add_option("--aa-depth", o->aaDepth, "Adaptive depth, POV-Ray's +R (1..9)")
        ->capture_default_str()->check(CLI::Range(1, 9));
    compare->add_option("--jitter", o->jitter, "Adaptive jitter amount, POV-Ray's +J (0 = off)")
        ->capture_default_str()->check(CLI::Range(0.0, 1.0));
    compare->add_option("--threads", o->threads, "Threads for both renderers (0 = all cores)")
        ->capture_default_str()->check(CLI::NonNegativeNumber);
    compare->add_option("--mask", o->masks,
                        "Leave the pixel rectangle X0,Y0,X1,Y1 (inclusive) out of the metrics")
        ->type_name("X0,Y0,X1,Y1");
    compare->add_option("--diff-scale", o->diffScale, "Gain of diff.png")->capture_default_str();
    compare->add_flag("--export", o->alwaysExport,
                      "Give POV-Ray the export-pov output even without snell extensions");
    compare->add_flag("--json", o->json, "Print the metrics as JSON");
    compare->callback([o, &state] {
        // What snell accepts but POV-Ray rejects would make POV-Ray's side fail: say so.
        o->input.povStrict = true;
        RunCompare(*o, state);
    });

    auto d = std::make_shared<ImageDiffOptions>();
    CLI::App* diff = app.add_subcommand(
        "image-diff", "Compare two images with the metrics of `snell compare`");
    diff->add_option("test", d->test, "Image to judge")->required();
    diff->add_option("reference", d->reference, "Reference image")->required();
    diff->add_option("-o,--output", d->output, "Write the difference image here");
    diff->add_option("--mask", d->masks,
                     "Leave the pixel rectangle X0,Y0,X1,Y1 (inclusive) out of the metrics")
        ->type_name("X0,Y0,X1,Y1");
    diff->add_option("--diff-scale", d->diffScale, "Gain of the difference image")
        ->capture_default_str();
    diff->add_flag("--json", d->json, "Print the metrics as JSON");
    diff->callback([d, &state] { RunImageDiff(*d, state); });
}

}  // namespace snell::app
