#include "app/image_text.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cmath>
#include <mutex>

namespace snell::app {

namespace {

/// The font, loaded on first use and kept for the process (FreeType faces are not
/// thread-safe: every use takes the lock).
struct Font {
    FT_Library library = nullptr;
    FT_Face face = nullptr;
    std::mutex mutex;

    Font() {
        if (FT_Init_FreeType(&library) != 0) return;
        for (const char* path : {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
                                 "/usr/share/fonts/truetype/povray/cyrvetic.ttf"}) {
            if (FT_New_Face(library, path, 0, &face) == 0) return;
            face = nullptr;
        }
    }
    ~Font() {
        if (face) FT_Done_Face(face);
        if (library) FT_Done_FreeType(library);
    }
    static Font& Get() {
        static Font font;
        return font;
    }
};

/// Calls glyph(bitmap, penX, top) for each character of `text`; returns the advance width.
template <class F>
int Layout(const std::string& text, int pixelHeight, F&& glyph) {
    Font& font = Font::Get();
    if (!font.face) return 0;
    std::lock_guard<std::mutex> lock(font.mutex);
    FT_Set_Pixel_Sizes(font.face, 0, static_cast<FT_UInt>(std::max(4, pixelHeight)));
    int ascender = static_cast<int>(font.face->size->metrics.ascender >> 6);
    int pen = 0;
    for (unsigned char ch : text) {
        if (FT_Load_Char(font.face, ch, FT_LOAD_RENDER) != 0) continue;
        FT_GlyphSlot g = font.face->glyph;
        glyph(g->bitmap, pen + g->bitmap_left, ascender - g->bitmap_top);
        pen += static_cast<int>(g->advance.x >> 6);
    }
    return pen;
}

void Blend(render::Image& image, int x, int y, const glm::vec3& colour, float alpha) {
    if (x < 0 || y < 0 || x >= image.width || y >= image.height || alpha <= 0) return;
    glm::vec3& p = image.At(x, y);
    p = p + (colour - p) * std::min(alpha, 1.0f);
}

}  // namespace

bool TextAvailable() { return Font::Get().face != nullptr; }

int TextWidth(const std::string& text, int pixelHeight) {
    return Layout(text, pixelHeight, [](const FT_Bitmap&, int, int) {});
}

void DrawText(render::Image& image, int x, int y, const std::string& text, int pixelHeight,
              const glm::vec3& colour) {
    Layout(text, pixelHeight, [&](const FT_Bitmap& b, int left, int top) {
        for (unsigned row = 0; row < b.rows; ++row)
            for (unsigned col = 0; col < b.width; ++col) {
                float a = b.buffer[row * b.pitch + col] / 255.0f;
                Blend(image, x + left + static_cast<int>(col), y + top + static_cast<int>(row),
                      colour, a);
            }
    });
}

void FillRect(render::Image& image, int x0, int y0, int x1, int y1, const glm::vec3& colour) {
    x0 = std::max(x0, 0);
    y0 = std::max(y0, 0);
    x1 = std::min(x1, image.width);
    y1 = std::min(y1, image.height);
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) image.At(x, y) = colour;
}

void DrawLine(render::Image& image, double x0, double y0, double x1, double y1,
              const glm::vec3& colour) {
    if (!std::isfinite(x0) || !std::isfinite(y0) || !std::isfinite(x1) || !std::isfinite(y1))
        return;
    // Clip to a generous box first so a far endpoint does not make millions of steps.
    double limit = 4.0 * std::max(image.width, image.height) + 16;
    auto clamp = [&](double v) { return std::clamp(v, -limit, limit); };
    x0 = clamp(x0), y0 = clamp(y0), x1 = clamp(x1), y1 = clamp(y1);
    int steps = static_cast<int>(std::ceil(std::max(std::abs(x1 - x0), std::abs(y1 - y0))));
    for (int i = 0; i <= steps; ++i) {
        double t = steps > 0 ? static_cast<double>(i) / steps : 0.0;
        Blend(image, static_cast<int>(std::floor(x0 + (x1 - x0) * t)),
              static_cast<int>(std::floor(y0 + (y1 - y0) * t)), colour, 1.0f);
    }
}

render::Image WithCaption(const render::Image& image, const std::string& caption,
                          int bandHeight) {
    int textHeight = std::clamp(image.width / 24, 10, 16);
    if (bandHeight <= 0) bandHeight = textHeight + textHeight / 2 + 2;
    render::Image out;
    out.width = image.width;
    out.height = image.height + bandHeight;
    out.pixels.assign(static_cast<std::size_t>(out.width) * out.height, glm::vec3(0.02f));
    std::copy(image.pixels.begin(), image.pixels.end(), out.pixels.begin());
    DrawText(out, 3, image.height + (bandHeight - textHeight) / 2 - 1, caption, textHeight,
             glm::vec3(1.0f));
    return out;
}

}  // namespace snell::app
