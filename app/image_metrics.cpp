#include "app/image_metrics.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "render/image_io.h"

namespace snell::app {

bool PixelMask::Included(int x, int y) const {
    for (const PixelRect& r : excluded)
        if (r.Contains(x, y)) return false;
    return true;
}

namespace {

double LinearToSrgb(double linear) { return render::EncodeSrgb(linear); }
double SrgbToLinear(double encoded) { return render::DecodeSrgb(encoded); }
int Quantize8(double linear) { return static_cast<int>(render::QuantizeSrgb(linear, 255)); }

double Component(const glm::vec3& v, int c) { return static_cast<double>(v[c]); }

/// One display channel as a plain array, for the windowed SSIM sums.
std::vector<double> DisplayChannel(const render::Image& image, int c) {
    std::vector<double> out(image.pixels.size());
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = LinearToSrgb(Component(image.pixels[i], c));
    return out;
}

/// Separable Gaussian blur with clamped borders, weights renormalised at the edges so that a
/// constant image stays constant.
std::vector<double> Blur(const std::vector<double>& in, int w, int h) {
    constexpr int kRadius = 5;
    constexpr double kSigma = 1.5;
    std::array<double, 2 * kRadius + 1> k{};
    for (int i = -kRadius; i <= kRadius; ++i)
        k[i + kRadius] = std::exp(-(i * i) / (2 * kSigma * kSigma));
    std::vector<double> tmp(in.size()), out(in.size());
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            double sum = 0, weight = 0;
            for (int i = -kRadius; i <= kRadius; ++i) {
                int xx = x + i;
                if (xx < 0 || xx >= w) continue;
                sum += k[i + kRadius] * in[static_cast<std::size_t>(y) * w + xx];
                weight += k[i + kRadius];
            }
            tmp[static_cast<std::size_t>(y) * w + x] = sum / weight;
        }
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            double sum = 0, weight = 0;
            for (int i = -kRadius; i <= kRadius; ++i) {
                int yy = y + i;
                if (yy < 0 || yy >= h) continue;
                sum += k[i + kRadius] * tmp[static_cast<std::size_t>(yy) * w + x];
                weight += k[i + kRadius];
            }
            out[static_cast<std::size_t>(y) * w + x] = sum / weight;
        }
    return out;
}

}  // namespace

double Ssim(const render::Image& test, const render::Image& reference, const PixelMask& mask) {
    const int w = test.width, h = test.height;
    if (w != reference.width || h != reference.height || w <= 0 || h <= 0) return 0.0;
    constexpr double c1 = 0.01 * 0.01, c2 = 0.03 * 0.03;
    double total = 0;
    std::size_t count = 0;
    for (int c = 0; c < 3; ++c) {
        std::vector<double> a = DisplayChannel(test, c), b = DisplayChannel(reference, c);
        // Masked pixels take the reference's values, so that what the mask hides does not
        // leak into the windows of the pixels around it.
        if (!mask.excluded.empty())
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x)
                    if (!mask.Included(x, y)) {
                        std::size_t i = static_cast<std::size_t>(y) * w + x;
                        a[i] = b[i];
                    }
        std::vector<double> aa(a.size()), bb(a.size()), ab(a.size());
        for (std::size_t i = 0; i < a.size(); ++i) {
            aa[i] = a[i] * a[i];
            bb[i] = b[i] * b[i];
            ab[i] = a[i] * b[i];
        }
        std::vector<double> ma = Blur(a, w, h), mb = Blur(b, w, h);
        std::vector<double> maa = Blur(aa, w, h), mbb = Blur(bb, w, h), mab = Blur(ab, w, h);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                if (!mask.Included(x, y)) continue;
                std::size_t i = static_cast<std::size_t>(y) * w + x;
                double va = std::max(0.0, maa[i] - ma[i] * ma[i]);
                double vb = std::max(0.0, mbb[i] - mb[i] * mb[i]);
                double cov = mab[i] - ma[i] * mb[i];
                double s = ((2 * ma[i] * mb[i] + c1) * (2 * cov + c2)) /
                           ((ma[i] * ma[i] + mb[i] * mb[i] + c1) * (va + vb + c2));
                total += s;
                ++count;
            }
    }
    return count ? total / static_cast<double>(count) : 1.0;
}

bool CompareImages(const render::Image& test, const render::Image& reference,
                   const PixelMask& mask, ImageMetrics& m) {
    if (test.width != reference.width || test.height != reference.height) return false;
    m = ImageMetrics{};
    m.width = test.width;
    m.height = test.height;
    double sumSq = 0, sumSqLinear = 0, sumRel = 0;
    std::size_t in1 = 0, in2 = 0;
    for (int y = 0; y < test.height; ++y)
        for (int x = 0; x < test.width; ++x) {
            if (!mask.Included(x, y)) {
                ++m.maskedPixels;
                continue;
            }
            ++m.comparedPixels;
            const glm::vec3& a = test.At(x, y);
            const glm::vec3& b = reference.At(x, y);
            int worst = 0;
            for (int c = 0; c < 3; ++c) {
                double la = Component(a, c), lb = Component(b, c);
                if (!std::isfinite(la)) la = 0;  // a NaN pixel must count as wrong, not vanish
                if (!std::isfinite(lb)) lb = 0;
                double d = LinearToSrgb(la) - LinearToSrgb(lb);
                sumSq += d * d;
                sumSqLinear += (la - lb) * (la - lb);
                sumRel += (la - lb) * (la - lb) / (lb * lb + 0.01);
                worst = std::max(worst, std::abs(Quantize8(la) - Quantize8(lb)));
            }
            if (worst <= 1) ++in1;
            if (worst <= 2) ++in2;
            m.maxDiff8 = std::max(m.maxDiff8, worst);
        }
    if (m.comparedPixels == 0) {
        m.psnr = kPsnrIdentical;
        m.within1 = m.within2 = m.ssim = 1.0;
        return true;
    }
    const double n = static_cast<double>(m.comparedPixels);
    double mse = sumSq / (3 * n);
    m.rmse = std::sqrt(mse);
    m.psnr = mse > 0 ? std::min(kPsnrIdentical, -10.0 * std::log10(mse)) : kPsnrIdentical;
    m.rmseLinear = std::sqrt(sumSqLinear / (3 * n));
    m.relMse = sumRel / (3 * n);
    m.within1 = static_cast<double>(in1) / n;
    m.within2 = static_cast<double>(in2) / n;
    m.ssim = Ssim(test, reference, mask);
    return true;
}

render::Image DifferenceImage(const render::Image& a, const render::Image& b, double scale,
                              const PixelMask& mask) {
    render::Image out;
    out.width = std::min(a.width, b.width);
    out.height = std::min(a.height, b.height);
    out.pixels.resize(static_cast<std::size_t>(out.width) * out.height);
    const glm::vec3 maskColour(0.0f, 0.0f, static_cast<float>(SrgbToLinear(0.3)));
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x) {
            if (!mask.Included(x, y)) {
                out.At(x, y) = maskColour;
                continue;
            }
            glm::vec3 p;
            for (int c = 0; c < 3; ++c) {
                double d = std::abs(LinearToSrgb(Component(a.At(x, y), c)) -
                                    LinearToSrgb(Component(b.At(x, y), c)));
                p[c] = static_cast<float>(SrgbToLinear(std::min(1.0, d * scale)));
            }
            out.At(x, y) = p;
        }
    return out;
}

render::Image SideBySide(const std::vector<const render::Image*>& images) {
    constexpr int kGap = 2;
    render::Image out;
    for (const render::Image* image : images) {
        out.width += image->width;
        out.height = std::max(out.height, image->height);
    }
    if (!images.empty()) out.width += kGap * static_cast<int>(images.size() - 1);
    const float grey = static_cast<float>(SrgbToLinear(0.5));
    out.pixels.assign(static_cast<std::size_t>(out.width) * out.height, glm::vec3(grey));
    int left = 0;
    for (const render::Image* image : images) {
        for (int y = 0; y < image->height; ++y)
            for (int x = 0; x < image->width; ++x) out.At(left + x, y) = image->At(x, y);
        left += image->width + kGap;
    }
    return out;
}

}  // namespace snell::app
