#include "app/trace_pixel_command.h"

#include "app/os_util.h"
#include "app/ray_tree_output.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <iostream>

namespace snell::app {

namespace fs = std::filesystem;

void AddPixelTraceOptions(CLI::App& render, PixelTraceOptions& o) {
    render.add_option("--pixel", o.pixel,
                      "Record the ray tree of pixel X,Y (0-based from the top-left) while "
                      "rendering and print it on stdout (text; --trace-json for JSON)");
    render.add_flag("--trace-json", o.json, "With --pixel: the ray tree as JSON");
    render.add_option("--trace-dot", o.dot,
                      "With --pixel: the ray tree as a Graphviz file (and FILE.svg beside it "
                      "when Graphviz's dot is installed)");
    render.add_option("--trace-overlay", o.overlay,
                      "With --pixel: the picture with the pixel's rays drawn over it (camera "
                      "white, reflected cyan, refracted orange, transmitted yellow, total "
                      "internal magenta, shadow green or red when blocked)");
    render.add_flag("--trace-only", o.only, "With --pixel: write no picture (trace-pixel)")
        ->group("");
}

void PreparePixelTrace(const PixelTraceOptions& o, render::RenderSettings* s,
                       render::RayTreeRecorder* recorder) {
    if (!o.Active()) {
        if (o.json || !o.dot.empty() || !o.overlay.empty())
            throw CLI::ValidationError("--pixel", "--trace-json/--trace-dot/--trace-overlay "
                                                  "need --pixel X,Y");
        return;
    }
    int x = -1, y = -1;
    char comma = 0, extra = 0;
    if (std::sscanf(o.pixel.c_str(), "%d %c %d %c", &x, &comma, &y, &extra) != 3 || comma != ',')
        throw CLI::ValidationError("--pixel", "expected X,Y, got '" + o.pixel + "'");
    if (x < 0 || y < 0 || x >= s->width || y >= s->height)
        throw CLI::ValidationError(
            "--pixel", "pixel " + o.pixel + " is outside the " + std::to_string(s->width) + "x" +
                           std::to_string(s->height) + " image (0-based from the top-left)");
    s->recorder = recorder;
    s->recordX = x;
    s->recordY = y;
    if (o.only && o.overlay.empty()) {
        // Tiles are aligned at the window's corner: a window that is exactly the pixel's tile
        // renders that tile as the full image does (its frame samples included).
        int t = s->tileSize;
        s->startCol = x / t * t;
        s->endCol = std::min(s->startCol + t, s->width) - 1;
        s->startRow = y / t * t;
        s->endRow = std::min(s->startRow + t, s->height) - 1;
    }
}

bool WritePixelTrace(const PixelTraceOptions& o, const render::RenderSettings& settings,
                     const render::RenderResult& result, render::RayTreeRecorder& recorder,
                     const scene::Camera& camera, const std::string& sceneFile,
                     const support::SourceManager& sources, const render::Tracer& tracer,
                     std::string* error) {
    recorder.Resolve();
    RayTreeContext ctx;
    ctx.x = settings.recordX;
    ctx.y = settings.recordY;
    ctx.width = settings.width;
    ctx.height = settings.height;
    ctx.pixel = glm::dvec3(result.image.At(ctx.x, ctx.y));
    ctx.sceneFile = sceneFile;
    ctx.sources = &sources;
    ctx.primitives = &tracer.Sources();
    if (o.json)
        std::cout << RayTreeJson(recorder, ctx).dump(2) << "\n";
    else
        std::cout << RayTreeText(recorder, ctx);
    std::cout << std::flush;
    if (!o.dot.empty()) {
        if (!WriteFileAtomically(o.dot, RayTreeDot(recorder, ctx), error)) return false;
        std::string dot = FindOnPath("dot");
        if (!dot.empty()) {
            std::string svg = fs::path(o.dot).replace_extension(".svg").string();
            std::string log = svg + ".log";
            int status = RunProcess({dot, "-Tsvg", o.dot, "-o", svg}, ".", log);
            std::error_code ec;
            if (status == 0) fs::remove(log, ec);
            std::cerr << "snell: ray tree: " << o.dot
                      << (status == 0 ? ", " + svg : " (dot failed, see " + log + ")") << "\n";
        } else {
            std::cerr << "snell: ray tree: " << o.dot << " (install graphviz for the SVG)\n";
        }
    }
    if (!o.overlay.empty()) {
        render::Image image = result.image;
        if (!DrawRayTreeOverlay(image, camera, recorder)) {
            *error = "cannot project the rays with this camera";
            return false;
        }
        render::WriteOptions png;
        if (!render::WriteImage(o.overlay, image, png, error)) return false;
        std::cerr << "snell: ray overlay: " << o.overlay << "\n";
    }
    return true;
}

bool TranslateTracePixel(std::vector<std::string>& args, std::string* error) {
    if (args.empty() || args[0] != "trace-pixel") return true;
    for (const std::string& a : args)
        if (a == "--help") return true;  // CLI11 prints trace-pixel's own help
    auto positional = [&](std::size_t i) { return i < args.size() && !args[i].empty() && args[i][0] != '-'; };
    if (!positional(1) || !positional(2) || !positional(3)) {
        *error = "usage: snell trace-pixel SCENE X Y [--json] [--dot FILE] [--overlay FILE] "
                 "[render options]";
        return false;
    }
    std::vector<std::string> out{"render", args[1], "--pixel", args[2] + "," + args[3],
                                 "--trace-only"};
    for (std::size_t i = 4; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a == "--json")
            out.push_back("--trace-json");
        else if (a == "--dot")
            out.push_back("--trace-dot");
        else if (a == "--overlay")
            out.push_back("--trace-overlay");
        else if (a.rfind("--dot=", 0) == 0)
            out.push_back("--trace-dot=" + a.substr(6));
        else if (a.rfind("--overlay=", 0) == 0)
            out.push_back("--trace-overlay=" + a.substr(10));
        else
            out.push_back(a);
    }
    args = std::move(out);
    return true;
}

void RegisterTracePixelCommand(CLI::App& app) {
    CLI::App* cmd = app.add_subcommand(
        "trace-pixel",
        "The ray tree of one pixel as the render traces it: every ray of the pixel's samples "
        "(camera, reflected, refracted, transmitted, shadow), what it hit, the interiors, the "
        "Fresnel terms, the footprint and the colour each node contributes (their sum is the "
        "pixel).\nUsage: snell trace-pixel SCENE X Y [--json] [--dot FILE] [--overlay FILE] "
        "[any option of snell render: -w, -h, --aa, --texture-filter...]. X, Y are 0-based "
        "from the top-left corner. Same as snell render SCENE --pixel X,Y without the picture.");
    cmd->allow_extras();
    cmd->add_option("scene")->description("The scene file");
    cmd->add_option("x")->description("Pixel column (0-based)");
    cmd->add_option("y")->description("Pixel row (0-based)");
    cmd->add_flag("--json")->description("The tree as JSON");
    cmd->add_option("--dot")->description("The tree as a Graphviz file (and its SVG when dot "
                                          "exists)");
    cmd->add_option("--overlay")->description("The picture with the pixel's rays drawn over it");
}

}  // namespace snell::app
