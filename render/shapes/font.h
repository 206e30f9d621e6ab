#pragma once

#include "render/shapes/prism.h"
#include "scene/scene.h"

#include <string>
#include <vector>

namespace snell::render {

/// The glyph outlines of a text object, one profile per character, in the xy plane of the
/// text (one em = one unit) and placed along the string as POV-Ray 3.7 places them: the
/// first glyph's left edge at x = 0, each following glyph at the previous pen position plus
/// its left side bearing and the font's kerning (the `kern` table), and the pen moved on by
/// the advance width, the kerning and `offset` after every character. Characters are looked
/// up in the font's Macintosh Roman map first, then the Unicode and symbol maps (POV-Ray's
/// order for `charset ascii`). Read with FreeType, unscaled and unhinted; quadratic and cubic
/// outline pieces become profile pieces as they are. False with `error` set when the font
/// cannot be read.
bool TextProfiles(const scene::TextData& text, std::vector<Profile>* glyphs, std::string* error);

}  // namespace snell::render
