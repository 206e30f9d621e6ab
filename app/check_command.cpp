// `snell check`, `snell dump-ast` and `snell dump-scene`: the language stage on its own.

#include <cstdio>
#include <iostream>
#include <map>
#include <memory>

#include <CLI/CLI.hpp>

#include "app/commands.h"
#include "app/scene_input.h"
#include "grammar/parser.h"
#include "scene/scene_printer.h"

namespace snell::app {

namespace {

const char* ShapeName(scene::ShapeKind kind, const scene::Object& o) {
    switch (kind) {
        case scene::ShapeKind::Sphere: return "sphere";
        case scene::ShapeKind::Plane: return "plane";
        case scene::ShapeKind::Box: return "box";
        case scene::ShapeKind::Cylinder: return "cylinder";
        case scene::ShapeKind::Cone: return "cone";
        case scene::ShapeKind::Disc: return "disc";
        case scene::ShapeKind::Torus: return "torus";
        case scene::ShapeKind::Text: return "text";
        case scene::ShapeKind::Prism: return "prism";
        case scene::ShapeKind::Isosurface: return "isosurface";
        case scene::ShapeKind::Lathe: return "lathe";
        case scene::ShapeKind::Sor: return "sor";
        case scene::ShapeKind::Mesh: return "mesh";
        case scene::ShapeKind::Polygon: return "polygon";
        case scene::ShapeKind::Poly: return std::get<scene::Poly>(o.shape).keyword.c_str();
        case scene::ShapeKind::Superellipsoid: return "superellipsoid";
        case scene::ShapeKind::Blob: return "blob";
        case scene::ShapeKind::HeightField: return "height_field";
        case scene::ShapeKind::BicubicPatch: return "bicubic_patch";
        case scene::ShapeKind::SphereSweep: return "sphere_sweep";
        case scene::ShapeKind::Csg:
            switch (o.AsCsg()->op) {
                case scene::CsgOp::Union: return "union";
                case scene::CsgOp::Merge: return "merge";
                case scene::CsgOp::Intersection: return "intersection";
                case scene::CsgOp::Difference: return "difference";
            }
    }
    return "object";
}

void CountShapes(const scene::ObjectList& objects, std::map<std::string, size_t>& n) {
    for (const scene::Object& o : objects) {
        ++n[ShapeName(o.Kind(), o)];
        if (const scene::Csg* csg = o.AsCsg()) CountShapes(csg->children, n);
    }
}

/// One paragraph saying what the scene holds (for `check` and `make demo`).
std::string Summary(const scene::Scene& s, const std::string& file) {
    std::map<std::string, size_t> counts;
    CountShapes(s.objects, counts);
    std::string text = file + ": ok\n";
    text += "  objects: " + std::to_string(s.CountObjects());
    if (!counts.empty()) {
        text += " (";
        bool first = true;
        for (auto& [name, n] : counts) {
            text += (first ? "" : ", ") + std::to_string(n) + " " + name;
            first = false;
        }
        text += ")";
    }
    text += "\n  lights: " + std::to_string(s.lights.size()) + "\n";
    char buf[256];
    const auto& c = s.camera;
    std::snprintf(buf, sizeof buf, "  camera: %s at <%g, %g, %g> direction <%g, %g, %g>\n",
                  s.hasCamera ? "perspective" : "default", c.location.x, c.location.y,
                  c.location.z, c.direction.x, c.direction.y, c.direction.z);
    text += buf;
    std::snprintf(buf, sizeof buf, "  max_trace_level %d, adc_bailout %g, assumed_gamma %g\n",
                  s.globals.maxTraceLevel, s.globals.adcBailout, s.globals.assumedGamma);
    text += buf;
    if (!s.features.extensions.empty()) {
        text += "  snell extensions:";
        for (const std::string& e : s.features.extensions) text += " " + e;
        text += "\n";
    }
    return text;
}

struct DumpOptions {
    SceneInput input;
    bool json = false;
};

}  // namespace

void RegisterCheckCommands(CLI::App& app, CommandState& state) {
    auto checkInput = std::make_shared<SceneInput>();
    CLI::App* check = app.add_subcommand("check", "Parse and evaluate a scene, print diagnostics");
    checkInput->AddOptions(*check);
    check->callback([checkInput, &state] {
        support::SourceManager sources;
        support::Diagnostics diags(sources, &std::cerr);
        auto scene = LoadScene(*checkInput, sources, diags);
        if (!scene) {
            state.exitCode = kSceneError;
            return;
        }
        std::cout << Summary(*scene, checkInput->file);
        if (diags.WarningCount())
            std::cout << "  " << diags.WarningCount() << " warning"
                      << (diags.WarningCount() == 1 ? "" : "s") << "\n";
        state.exitCode = kOk;
    });

    auto astOptions = std::make_shared<DumpOptions>();
    CLI::App* dumpAst = app.add_subcommand("dump-ast", "Print the syntax tree of a scene file");
    dumpAst->add_option("file", astOptions->input.file, "Scene file")->required();
    dumpAst->add_flag("--json", astOptions->json, "Print JSON");
    dumpAst->callback([astOptions, &state] {
        support::SourceManager sources;
        support::Diagnostics diags(sources, &std::cerr);
        std::string error;
        support::FileId file = sources.Load(astOptions->input.file, {}, &error);
        if (file == 0) {
            diags.Error({}, error);
            state.exitCode = kSceneError;
            return;
        }
        auto ast = grammar::Parse(sources, file, diags);
        std::cout << (astOptions->json ? grammar::DumpAstJson(*ast, sources)
                                       : grammar::DumpAst(*ast, sources));
        state.exitCode = diags.ErrorCount() ? kSceneError : kOk;
    });

    auto sceneOptions = std::make_shared<DumpOptions>();
    CLI::App* dumpScene =
        app.add_subcommand("dump-scene", "Evaluate a scene and print the resulting scene data");
    sceneOptions->input.AddOptions(*dumpScene);
    dumpScene->add_flag("--json", sceneOptions->json, "Print JSON");
    dumpScene->callback([sceneOptions, &state] {
        support::SourceManager sources;
        support::Diagnostics diags(sources, &std::cerr);
        auto scene = LoadScene(sceneOptions->input, sources, diags);
        if (!scene) {
            state.exitCode = kSceneError;
            return;
        }
        std::cout << (sceneOptions->json ? scene::DumpSceneJson(*scene, sources)
                                         : scene::DumpScene(*scene, sources));
        state.exitCode = kOk;
    });
}

}  // namespace snell::app
