#include "app/piece_file.h"

#include "app/os_util.h"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>

namespace snell::app {

namespace {

constexpr const char* kMagic = "snell-piece 1";

std::vector<render::PixelRect> Blocks(const PieceHeader& h) {
    return render::PieceBlocks(h.width, h.height, h.tileSize, h.tile - 1, h.tiles);
}

std::size_t PixelCount(const std::vector<render::PixelRect>& blocks) {
    std::size_t n = 0;
    for (const render::PixelRect& b : blocks)
        n += static_cast<std::size_t>(b.Width()) * static_cast<std::size_t>(b.Height());
    return n;
}

std::string HeaderText(const PieceHeader& h) {
    std::ostringstream out;
    out << kMagic << "\n"
        << "image=" << h.image << "\n"
        << "base_image=" << h.baseImage << "\n"
        << "width=" << h.width << "\nheight=" << h.height << "\ntile_size=" << h.tileSize << "\n"
        << "tile=" << h.tile << "\ntiles=" << h.tiles << "\n"
        << "frame=" << h.frame << "\nfirst_frame=" << h.firstFrame
        << "\nlast_frame=" << h.lastFrame << "\nframe_digits=" << h.frameDigits << "\n"
        << "format=" << h.format << "\nbits=" << h.bits << "\n"
        << "scene_hash=" << h.sceneHash << "\n"
        << "options=" << h.options << "\n"
        << "payload_fnv1a=" << Hex64(h.payloadHash) << "\n\n";
    return out.str();
}

}  // namespace

bool PieceHeader::SameRender(const PieceHeader& o) const {
    return image == o.image && width == o.width && height == o.height &&
           tileSize == o.tileSize && tile == o.tile && tiles == o.tiles && frame == o.frame &&
           format == o.format && bits == o.bits && sceneHash == o.sceneHash &&
           options == o.options;
}

std::uint64_t Fnv1a(const void* bytes, std::size_t size, std::uint64_t seed) {
    const auto* p = static_cast<const unsigned char*>(bytes);
    for (std::size_t i = 0; i < size; ++i) seed = (seed ^ p[i]) * 1099511628211ull;
    return seed;
}

std::string Hex64(std::uint64_t value) {
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(value));
    return buf;
}

bool ParseTileSpec(const std::string& spec, int* index, int* count, std::string* error) {
    std::size_t slash = spec.find('/');
    int k = 0, n = 0;
    if (slash == std::string::npos || !ParseInt(spec.substr(0, slash), &k) ||
        !ParseInt(spec.substr(slash + 1), &n)) {
        *error = "expected K/N (piece K of N, 1 <= K <= N), got '" + spec + "'";
        return false;
    }
    if (n < 1 || k < 1 || k > n) {
        *error = "piece " + spec + " does not exist: K/N needs 1 <= K <= N";
        return false;
    }
    *index = k - 1;
    *count = n;
    return true;
}

std::string SceneHash(const support::SourceManager& sources) {
    std::uint64_t h = Fnv1a(nullptr, 0);
    for (std::size_t id = 1; id <= sources.FileCount(); ++id) {
        std::string_view text = sources.Text(static_cast<support::FileId>(id));
        std::uint64_t size = text.size();
        h = Fnv1a(&size, sizeof size, h);  // file boundaries count
        h = Fnv1a(text.data(), text.size(), h);
    }
    return Hex64(h);
}

std::string PiecePath(const std::string& imagePath, int tile, int tiles) {
    return imagePath + ".tile-" + std::to_string(tile) + "-of-" + std::to_string(tiles) +
           ".piece";
}

bool WritePiece(const std::string& path, PieceHeader header, const render::Image& image,
                std::string* error) {
    std::vector<render::PixelRect> blocks = Blocks(header);
    std::vector<float> payload;
    payload.reserve(PixelCount(blocks) * 3);
    for (const render::PixelRect& b : blocks)
        for (int y = b.y0; y <= b.y1; ++y)
            for (int x = b.x0; x <= b.x1; ++x) {
                const glm::vec3& p = image.At(x, y);
                payload.insert(payload.end(), {p.x, p.y, p.z});
            }
    // float32 in the machine's order: snell builds for little-endian machines only (x86-64,
    // arm64), so this is the documented little-endian layout.
    std::size_t bytes = payload.size() * sizeof(float);
    header.payloadHash = Fnv1a(payload.data(), bytes);
    std::string text = HeaderText(header);
    text.append(reinterpret_cast<const char*>(payload.data()), bytes);
    return WriteFileAtomically(path, text, error);
}

bool ReadPiece(const std::string& path, PieceHeader* h, render::Image* pixels,
               std::string* error) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        *error = "cannot read '" + path + "'";
        return false;
    }
    std::string data((std::istreambuf_iterator<char>(in)), {});
    auto fail = [&](const std::string& why) {
        *error = "'" + path + "' is not a complete piece: " + why;
        return false;
    };
    std::size_t end = data.find("\n\n");
    if (data.rfind(std::string(kMagic) + "\n", 0) != 0 || end == std::string::npos)
        return fail("no snell-piece header");
    std::map<std::string, std::string> keys;
    std::istringstream lines(data.substr(0, end));
    std::string line;
    std::getline(lines, line);  // the magic
    while (std::getline(lines, line)) {
        std::size_t eq = line.find('=');
        if (eq == std::string::npos) return fail("bad header line '" + line + "'");
        keys[line.substr(0, eq)] = line.substr(eq + 1);
    }
    *h = {};
    h->image = keys["image"];
    h->baseImage = keys["base_image"];
    h->format = keys["format"];
    h->sceneHash = keys["scene_hash"];
    h->options = keys["options"];
    const std::pair<const char*, int*> ints[] = {
        {"width", &h->width},          {"height", &h->height},
        {"tile_size", &h->tileSize},   {"tile", &h->tile},
        {"tiles", &h->tiles},          {"frame", &h->frame},
        {"first_frame", &h->firstFrame}, {"last_frame", &h->lastFrame},
        {"frame_digits", &h->frameDigits}, {"bits", &h->bits}};
    for (const auto& [key, value] : ints)
        if (!ParseInt(keys[key], value)) return fail(std::string("bad '") + key + "'");
    std::vector<render::PixelRect> blocks = Blocks(*h);
    if (blocks.empty() || h->image.empty()) return fail("no blocks for its tile and size");
    std::size_t bytes = PixelCount(blocks) * 3 * sizeof(float);
    const char* payload = data.data() + end + 2;
    if (data.size() - end - 2 != bytes)
        return fail(std::to_string(data.size() - end - 2) + " bytes of pixels, expected " +
                    std::to_string(bytes));
    if (Hex64(Fnv1a(payload, bytes)) != keys["payload_fnv1a"]) return fail("damaged pixels");
    h->payloadHash = Fnv1a(payload, bytes);
    if (!pixels) return true;
    std::vector<float> copy(bytes / sizeof(float));
    std::memcpy(copy.data(), payload, bytes);  // the payload need not be aligned
    std::size_t i = 0;
    for (const render::PixelRect& b : blocks)
        for (int y = b.y0; y <= b.y1; ++y)
            for (int x = b.x0; x <= b.x1; ++x, i += 3)
                pixels->At(x, y) = glm::vec3(copy[i], copy[i + 1], copy[i + 2]);
    return true;
}

}  // namespace snell::app
