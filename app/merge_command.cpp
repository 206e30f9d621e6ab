// `snell merge`: pieces written by `snell render --tile K/N` (by hand or by `snell farm`) back
// into images, byte-identical to a single-process render. A set that is incomplete or mixes
// renders (scene, size, options) is refused before anything is written.

#include "app/animation.h"
#include "app/commands.h"
#include "app/piece_file.h"
#include "render/image_io.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace snell::app {

namespace fs = std::filesystem;

namespace {

struct MergeOptions {
    std::vector<std::string> inputs;  ///< piece files or folders holding them
    std::string outputDir;            ///< default: the folder of the first piece
    std::string frames;               ///< "A-B": the frames that must be there
};

struct Piece {
    std::string path;
    PieceHeader header;
};

/// The piece files named by `inputs` (folders: their *.piece files, sorted).
std::vector<std::string> PieceFiles(const std::vector<std::string>& inputs, std::string* error) {
    std::vector<std::string> files;
    for (const std::string& in : inputs) {
        std::error_code ec;
        if (fs::is_directory(in, ec)) {
            std::vector<std::string> found;
            for (const auto& e : fs::directory_iterator(in, ec))
                if (e.path().extension() == ".piece") found.push_back(e.path().string());
            std::sort(found.begin(), found.end());
            files.insert(files.end(), found.begin(), found.end());
        } else if (fs::exists(in, ec)) {
            files.push_back(in);
        } else {
            *error = "no such piece or folder '" + in + "'";
            return {};
        }
    }
    if (files.empty() && error->empty()) *error = "no pieces (*.piece) found";
    return files;
}

/// "" if `b` belongs to the same render as `a`, else what differs.
std::string Mismatch(const Piece& a, const Piece& b) {
    const PieceHeader &x = a.header, &y = b.header;
    auto differ = [&](const std::string& what, const std::string& u, const std::string& v) {
        return what + " differs: '" + u + "' in " + a.path + ", '" + v + "' in " + b.path;
    };
    if (x.sceneHash != y.sceneHash) return differ("the scene (hash)", x.sceneHash, y.sceneHash);
    if (x.width != y.width || x.height != y.height)
        return differ("the size", std::to_string(x.width) + "x" + std::to_string(x.height),
                      std::to_string(y.width) + "x" + std::to_string(y.height));
    if (x.options != y.options) return differ("the options", x.options, y.options);
    if (x.tiles != y.tiles || x.tileSize != y.tileSize)
        return differ("the split", std::to_string(x.tiles) + " tiles",
                      std::to_string(y.tiles) + " tiles");
    if (x.format != y.format || x.bits != y.bits)
        return differ("the format", x.format + "/" + std::to_string(x.bits),
                      y.format + "/" + std::to_string(y.bits));
    if (x.baseImage != y.baseImage || x.firstFrame != y.firstFrame ||
        x.lastFrame != y.lastFrame || x.frameDigits != y.frameDigits)
        return differ("the animation", x.baseImage, y.baseImage);
    return "";
}

/// Tiles 1..N as "tile 2/4" or "tiles 1-4/4" for the message naming what is missing.
std::string TileList(const std::vector<int>& missing, int tiles) {
    if (static_cast<int>(missing.size()) == tiles)
        return "all " + std::to_string(tiles) + " tiles";
    std::string s = missing.size() == 1 ? "tile " : "tiles ";
    for (std::size_t i = 0; i < missing.size(); ++i)
        s += (i ? "," : "") + std::to_string(missing[i]);
    return s + " of " + std::to_string(tiles);
}

int RunMerge(const MergeOptions& o) {
    std::string error;
    std::vector<std::string> files = PieceFiles(o.inputs, &error);
    if (files.empty()) {
        std::cerr << "snell merge: error: " << error << "\n";
        return kUsageError;
    }
    std::vector<Piece> pieces;
    for (const std::string& f : files) {
        Piece p{f, {}};
        if (!ReadPiece(f, &p.header, nullptr, &error)) {
            std::cerr << "snell merge: error: " << error << "\n";
            return kSceneError;
        }
        if (std::string why = pieces.empty() ? "" : Mismatch(pieces.front(), p); !why.empty()) {
            std::cerr << "snell merge: error: the pieces are not of one render: " << why << "\n";
            return kSceneError;
        }
        pieces.push_back(std::move(p));
    }
    const PieceHeader& ref = pieces.front().header;
    // image name -> tile -> piece; the images that must be there.
    std::map<std::string, std::map<int, const Piece*>> images;
    for (const Piece& p : pieces) {
        const Piece*& slot = images[p.header.image][p.header.tile];
        if (slot && slot->header.payloadHash != p.header.payloadHash) {
            std::cerr << "snell merge: error: " << slot->path << " and " << p.path
                      << " are the same piece with different pixels\n";
            return kSceneError;
        }
        slot = &p;
    }
    std::vector<std::string> expected;
    if (ref.frame >= 0 || !o.frames.empty()) {
        int first = ref.firstFrame, last = ref.lastFrame;
        if (!o.frames.empty() && !ParseFrameRange(o.frames, &first, &last, &error)) {
            std::cerr << "snell merge: error: --frames: " << error << "\n";
            return kUsageError;
        }
        if (ref.frame < 0) {
            std::cerr << "snell merge: error: --frames: the pieces are not of an animation\n";
            return kUsageError;
        }
        for (int f = first; f <= last; ++f)
            expected.push_back(FrameOutputPath(ref.baseImage, f, ref.frameDigits));
    } else {
        expected.push_back(ref.image);
    }
    std::vector<std::string> missing;
    for (const std::string& name : expected) {
        std::vector<int> absent;
        for (int t = 1; t <= ref.tiles; ++t)
            if (!images[name].count(t)) absent.push_back(t);
        if (!absent.empty()) missing.push_back(name + " (" + TileList(absent, ref.tiles) + ")");
    }
    if (!missing.empty()) {
        std::cerr << "snell merge: error: the set is incomplete, " << missing.size() << " of "
                  << expected.size() << " images lack pieces:\n";
        for (const std::string& m : missing) std::cerr << "  " << m << "\n";
        return kSceneError;
    }

    std::string dir =
        o.outputDir.empty() ? fs::path(pieces.front().path).parent_path().string() : o.outputDir;
    std::error_code ec;
    if (!dir.empty()) fs::create_directories(dir, ec);
    render::WriteOptions write;
    write.format = render::ParseImageFormat(ref.format);
    write.bits = ref.bits;
    for (const std::string& name : expected) {
        render::Image image;
        image.width = ref.width;
        image.height = ref.height;
        image.pixels.assign(static_cast<std::size_t>(ref.width) * ref.height, glm::vec3(0.0f));
        for (const auto& [tile, piece] : images[name]) {
            PieceHeader again;
            if (!ReadPiece(piece->path, &again, &image, &error)) {
                std::cerr << "snell merge: error: " << error << "\n";
                return kSceneError;
            }
        }
        std::string path = (fs::path(dir) / name).string();
        if (!render::WriteImage(path, image, write, &error)) {
            std::cerr << "snell merge: error: " << error << "\n";
            return kSceneError;
        }
    }
    std::cerr << "snell merge: " << expected.size() << (expected.size() == 1 ? " image" : " images")
              << " from " << pieces.size() << " pieces written to "
              << (dir.empty() ? std::string(".") : dir) << "\n";
    return kOk;
}

}  // namespace

void RegisterMergeCommand(CLI::App& app, CommandState& state) {
    auto o = std::make_shared<MergeOptions>();
    CLI::App* merge = app.add_subcommand(
        "merge",
        "Merge the pieces of `snell render --tile K/N` into images, byte-identical to a "
        "single-process render. Refuses (exit 1, nothing written) a set with a missing piece "
        "or pieces of different renders (scene, size, options), naming them.");
    merge->add_option("pieces", o->inputs, "Piece files, or folders holding *.piece files")
        ->required();
    merge->add_option("-o,--output-dir", o->outputDir,
                      "Folder for the images (default: the folder of the first piece)");
    merge->add_option("--frames", o->frames,
                      "Frames A-B that must all be there (default: every frame of the "
                      "animation the pieces belong to)");
    merge->callback([o, &state] { state.exitCode = RunMerge(*o); });
}

}  // namespace snell::app
