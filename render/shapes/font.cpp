#include "render/shapes/font.h"

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_OUTLINE_H

#include <memory>

namespace snell::render {

namespace {

/// Collects FreeType's outline pieces (in font units) as profile pieces, moved by `shift` and
/// scaled by `scale` (one em = one unit).
struct OutlineSink {
    dvec2 shift{0.0};
    double scale = 1.0;
    dvec2 pen{0.0};
    std::vector<ProfileSegment> contour;
    Profile* profile = nullptr;

    dvec2 Map(const FT_Vector* v) const {
        return dvec2(static_cast<double>(v->x), static_cast<double>(v->y)) * scale + shift;
    }
    void Flush() {
        if (!contour.empty()) profile->AddContour(std::move(contour));
        contour.clear();
    }
    void Add(dvec2 a, dvec2 b, dvec2 c, dvec2 end) {
        contour.push_back(ProfileSegment::Make(a, b, c, pen, end));
        pen = end;
    }
};

int MoveTo(const FT_Vector* to, void* user) {
    auto* s = static_cast<OutlineSink*>(user);
    s->Flush();
    s->pen = s->Map(to);
    return 0;
}
int LineTo(const FT_Vector* to, void* user) {
    auto* s = static_cast<OutlineSink*>(user);
    dvec2 p = s->Map(to);
    if (p != s->pen) s->Add(dvec2(0.0), dvec2(0.0), p - s->pen, p);
    return 0;
}
int ConicTo(const FT_Vector* control, const FT_Vector* to, void* user) {
    auto* s = static_cast<OutlineSink*>(user);
    dvec2 c = s->Map(control), p = s->Map(to), p0 = s->pen;
    s->Add(dvec2(0.0), p0 - 2.0 * c + p, 2.0 * (c - p0), p);
    return 0;
}
int CubicTo(const FT_Vector* c1, const FT_Vector* c2, const FT_Vector* to, void* user) {
    auto* s = static_cast<OutlineSink*>(user);
    dvec2 p0 = s->pen, p1 = s->Map(c1), p2 = s->Map(c2), p3 = s->Map(to);
    s->Add(-p0 + 3.0 * p1 - 3.0 * p2 + p3, 3.0 * p0 - 6.0 * p1 + 3.0 * p2, 3.0 * (p1 - p0), p3);
    return 0;
}

struct LibraryDeleter {
    void operator()(FT_Library l) const { FT_Done_FreeType(l); }
};
struct FaceDeleter {
    void operator()(FT_Face f) const { FT_Done_Face(f); }
};

/// POV-Ray's charmap order for `charset ascii`: Macintosh Roman, Microsoft Unicode, Unicode,
/// Microsoft symbol.
void SelectCharmap(FT_Face face) {
    const int order[4][2] = {{1, 0}, {3, 1}, {0, 3}, {3, 0}};
    for (const auto& want : order)
        for (int i = 0; i < face->num_charmaps; ++i)
            if (face->charmaps[i]->platform_id == want[0] &&
                face->charmaps[i]->encoding_id == want[1]) {
                FT_Set_Charmap(face, face->charmaps[i]);
                return;
            }
}

}  // namespace

bool TextProfiles(const scene::TextData& text, std::vector<Profile>* glyphs, std::string* error) {
    FT_Library raw = nullptr;
    if (FT_Init_FreeType(&raw) != 0) {
        *error = "cannot start FreeType";
        return false;
    }
    std::unique_ptr<FT_LibraryRec_, LibraryDeleter> library(raw);
    FT_Face rawFace = nullptr;
    if (FT_New_Face(raw, text.resolvedPath.c_str(), 0, &rawFace) != 0) {
        *error = "cannot read the font file '" + text.font + "'";
        return false;
    }
    std::unique_ptr<FT_FaceRec_, FaceDeleter> face(rawFace);
    if (!FT_IS_SCALABLE(rawFace) || rawFace->units_per_EM == 0) {
        *error = "'" + text.font + "' has no outlines";
        return false;
    }
    SelectCharmap(rawFace);
    const double unit = 1.0 / rawFace->units_per_EM;
    FT_Outline_Funcs funcs{MoveTo, LineTo, ConicTo, CubicTo, 0, 0};
    dvec2 total(0.0);
    FT_UInt previous = 0;
    glyphs->clear();
    for (std::size_t i = 0; i < text.string.size(); ++i) {
        auto code = static_cast<unsigned char>(text.string[i]);
        FT_UInt index = FT_Get_Char_Index(rawFace, code);
        if (index == 0 && rawFace->charmap && rawFace->charmap->encoding == FT_ENCODING_MS_SYMBOL)
            index = FT_Get_Char_Index(rawFace, 0xF000u + code);
        if (FT_Load_Glyph(rawFace, index, FT_LOAD_NO_SCALE | FT_LOAD_NO_HINTING) != 0 ||
            rawFace->glyph->format != FT_GLYPH_FORMAT_OUTLINE) {
            *error = "cannot load the glyph of '" + std::string(1, text.string[i]) + "'";
            return false;
        }
        FT_GlyphSlot g = rawFace->glyph;
        FT_BBox box;
        FT_Outline_Get_CBox(&g->outline, &box);
        double xMin = g->outline.n_points > 0 ? static_cast<double>(box.xMin) : 0.0;
        double lsb = static_cast<double>(g->metrics.horiBearingX);
        double advance = static_cast<double>(g->metrics.horiAdvance);
        dvec2 place;
        if (i == 0) {
            place = dvec2(-xMin * unit, 0.0);
            total = dvec2((advance - lsb) * unit, 0.0);
        } else {
            FT_Vector kern{0, 0};
            if (FT_HAS_KERNING(rawFace))
                FT_Get_Kerning(rawFace, previous, index, FT_KERNING_UNSCALED, &kern);
            double kx = std::max<double>(static_cast<double>(kern.x), -rawFace->units_per_EM);
            double ky = std::max<double>(static_cast<double>(kern.y), -rawFace->units_per_EM);
            place = dvec2(total.x + (lsb - xMin + kx) * unit, total.y + ky * unit);
            total.x += (advance + kx) * unit;
        }
        total += dvec2(text.offset.x, text.offset.y);
        previous = index;
        Profile profile;
        OutlineSink sink;
        sink.shift = place;
        sink.scale = unit;
        sink.profile = &profile;
        FT_Outline_Decompose(&g->outline, &funcs, &sink);
        sink.Flush();
        if (profile.Empty()) continue;  // a space
        profile.Finish();
        glyphs->push_back(std::move(profile));
    }
    return true;
}

}  // namespace snell::render
