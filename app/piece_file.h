#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "render/render_driver.h"
#include "support/source.h"

/// Pieces of a render split over processes (`snell render --tile K/N`, `snell farm`): the
/// exact pixels of some blocks of one frame, with what `snell merge` needs to check that the
/// pieces of a set belong together and are all there.
///
/// A piece file is a text header (`snell-piece 1`, then `key=value` lines, then an empty line)
/// followed by the blocks' pixels as little-endian float32 RGB, block after block (in
/// render::PieceBlocks order), row after row. `payload_fnv1a` checks the pixels, so a truncated
/// or damaged piece is refused. Files are written to a temporary name and renamed.
namespace snell::app {

struct PieceHeader {
    std::string image;  ///< file name of the merged image (frame number included), no folder
    int width = 0, height = 0, tileSize = 32;
    int tile = 0, tiles = 0;  ///< 1-based K of N
    int frame = -1;           ///< -1: not an animation
    int firstFrame = 0, lastFrame = 0, frameDigits = 0;  ///< the animation's frames
    std::string baseImage;  ///< the image name without a frame number (to name missing frames)
    std::string format;     ///< png | exr | ppm | tiff
    int bits = 8;
    std::string sceneHash;  ///< FNV-1a of the scene file and every file it included
    std::string options;    ///< every setting that changes pixels, canonical text
    std::uint64_t payloadHash = 0;

    /// Everything that must agree between two renders of the same piece.
    bool SameRender(const PieceHeader& other) const;
};

/// 16 hex digits of the FNV-1a 64-bit hash of `bytes` folded into `seed`.
std::uint64_t Fnv1a(const void* bytes, std::size_t size,
                    std::uint64_t seed = 14695981039346656037ull);
std::string Hex64(std::uint64_t value);

/// `--tile K/N`: 1 <= K <= N. Sets the 0-based `index` and `count`; false + `error` otherwise.
bool ParseTileSpec(const std::string& spec, int* index, int* count, std::string* error);

/// FNV-1a over the text of every file `sources` holds (the scene and what it included).
std::string SceneHash(const support::SourceManager& sources);

/// The piece file's name for image `imagePath` (numbered frame name): "<image>.tile-K-of-N.piece".
std::string PiecePath(const std::string& imagePath, int tile, int tiles);

/// Writes the blocks of `header.tile` of `image` (atomically). False + `error` on failure.
bool WritePiece(const std::string& path, PieceHeader header, const render::Image& image,
                std::string* error);

/// Reads a piece: its header, and with `pixels` non-null its blocks pasted into `*pixels`
/// (which must be header.width x header.height). False + `error` if the file is not a
/// complete, undamaged piece.
bool ReadPiece(const std::string& path, PieceHeader* header, render::Image* pixels,
               std::string* error);

}  // namespace snell::app
