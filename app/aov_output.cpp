#include "app/aov_output.h"

#include "render/render_driver.h"

#include <CLI/CLI.hpp>

#include <cctype>
#include <cstdio>
#include <filesystem>

namespace snell::app {

namespace fs = std::filesystem;

namespace {

/// `path` without an .exr or .png extension (other dots are part of the name).
std::string StemOf(const std::string& path) {
    fs::path p(path);
    std::string ext = p.extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext == ".exr" || ext == ".png") return p.replace_extension().string();
    return path;
}

std::vector<std::string> SplitCommas(const std::string& s) {
    std::vector<std::string> parts;
    std::size_t start = 0;
    for (;;) {
        std::size_t comma = s.find(',', start);
        parts.push_back(s.substr(start, comma - start));
        if (comma == std::string::npos) return parts;
        start = comma + 1;
    }
}

}  // namespace

const std::vector<std::string>& AovNames() {
    static const std::vector<std::string> names = {"footprint"};
    return names;
}

std::vector<AovOutput> ParseAovOutputs(const std::vector<std::string>& values,
                                       const std::string& imagePath, render::AovSet* set) {
    std::vector<AovOutput> outputs;
    *set = render::AovSet{};
    for (const std::string& value : values) {
        for (const std::string& item : SplitCommas(value)) {
            std::size_t eq = item.find('=');
            std::string name = item.substr(0, eq);
            if (name != "footprint") {
                std::string known;
                for (const std::string& n : AovNames()) known += (known.empty() ? "" : ", ") + n;
                throw CLI::ValidationError("--aov",
                                           "unknown AOV '" + name + "' (known: " + known + ")");
            }
            if (set->footprint)
                throw CLI::ValidationError("--aov", "AOV '" + name + "' is given twice");
            set->footprint = true;
            std::string stem;
            if (eq == std::string::npos) {
                stem = fs::path(imagePath).replace_extension().string() + "." + name;
            } else {
                std::string file = item.substr(eq + 1);
                if (file.empty())
                    throw CLI::ValidationError("--aov", "expected '" + name + "=FILE'");
                stem = StemOf(file);
            }
            outputs.push_back(AovOutput{name, stem + ".exr", stem + ".png"});
        }
    }
    return outputs;
}

bool WriteAovOutputs(const std::vector<AovOutput>& outputs, const render::AovImages& images,
                     std::string* error, std::vector<std::string>* notes) {
    for (const AovOutput& out : outputs) {
        // Only the footprint exists so far; each new AOV adds its images here.
        render::WriteOptions exr;
        exr.format = render::ImageFormat::Exr;
        if (!render::WriteImage(out.floatPath, render::FootprintImage(images), exr, error))
            return false;
        double lo = 0.0, hi = 0.0;
        render::Image colour = render::FootprintFalseColour(images, &lo, &hi);
        render::WriteOptions png;
        png.format = render::ImageFormat::Png;
        if (!render::WriteImage(out.colourPath, colour, png, error)) return false;
        char line[256];
        std::snprintf(line, sizeof line, "%s AOV: %s (float), %s (log scale %.3g .. %.3g)",
                      out.name.c_str(), out.floatPath.c_str(), out.colourPath.c_str(), lo, hi);
        notes->push_back(line);
    }
    return true;
}

}  // namespace snell::app
