#pragma once

#include <cstddef>
#include <vector>

#include "render/render_driver.h"

/// The sRGB curve and 8-bit quantisation are render/image_io.h's (EncodeSrgb, QuantizeSrgb), the
/// ones WriteImage uses, so "within k/255" counts exactly the codes the PNG files hold.
/// Image error metrics shared by `snell compare` (against POV-Ray), `snell converge` (against a
/// converged reference) and the tests. Two value spaces:
///  - display: linear values clamped to [0,1] and sRGB-encoded, what a PNG viewer shows; PSNR,
///    RMSE, SSIM and the 8-bit "within k/255" shares are computed there, as POV-Ray users see it.
///  - linear: the radiance itself; relMSE is computed there.
namespace snell::app {

/// A rectangle of pixels [x0, x1] x [y0, y1] (inclusive, 0-based, y down).
struct PixelRect {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;

    bool Contains(int x, int y) const { return x >= x0 && x <= x1 && y >= y0 && y <= y1; }
};

/// Which pixels take part in a comparison: all but those inside any excluded rectangle.
struct PixelMask {
    std::vector<PixelRect> excluded;

    bool Included(int x, int y) const;
};

/// PSNR stands at this value for identical images (keeps JSON and thresholds finite).
inline constexpr double kPsnrIdentical = 999.0;

struct ImageMetrics {
    int width = 0;
    int height = 0;
    std::size_t comparedPixels = 0;  ///< pixels outside the mask
    std::size_t maskedPixels = 0;
    double rmse = 0.0;       ///< display values, over the three channels
    double psnr = 0.0;       ///< 10 log10(1 / MSE) on display values; kPsnrIdentical if MSE = 0
    double within1 = 0.0;    ///< share of pixels whose largest 8-bit channel difference <= 1
    double within2 = 0.0;    ///< the same for <= 2
    int maxDiff8 = 0;        ///< largest 8-bit channel difference of any compared pixel
    double ssim = 0.0;       ///< mean SSIM of the three display channels
    double relMse = 0.0;     ///< linear: mean of (test - ref)^2 / (ref^2 + 0.01)
    double rmseLinear = 0.0;  ///< linear values, unclamped
};

/// All metrics of `test` against `reference` (same size required: returns false otherwise).
bool CompareImages(const render::Image& test, const render::Image& reference,
                   const PixelMask& mask, ImageMetrics& metrics);

/// Mean structural similarity (Wang et al. 2004: Gaussian window sigma 1.5, 11 taps,
/// C1 = 0.01^2, C2 = 0.03^2) of the display values, averaged over r, g, b and the pixels the
/// mask includes. Images must have the same size.
double Ssim(const render::Image& test, const render::Image& reference, const PixelMask& mask);

/// The absolute difference of display values times `scale`, as a linear image that a PNG
/// writer turns back into exactly those display values. Masked pixels show dark blue.
render::Image DifferenceImage(const render::Image& a, const render::Image& b, double scale,
                              const PixelMask& mask);

/// The images next to each other, left to right, with a 2-pixel grey gap; heights may differ.
render::Image SideBySide(const std::vector<const render::Image*>& images);

}  // namespace snell::app
