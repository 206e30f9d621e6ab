// Tests of the image metrics used by `snell compare`, `snell converge` and the parity suite.

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "app/image_metrics.h"
#include "render/image_io.h"

namespace snell::app {
namespace {

double SrgbToLinear(double v) { return render::DecodeSrgb(v); }
double LinearToSrgb(double v) { return render::EncodeSrgb(v); }
int Quantize8(double v) { return static_cast<int>(render::QuantizeSrgb(v, 255)); }

render::Image Flat(int w, int h, glm::vec3 value) {
    render::Image image;
    image.width = w;
    image.height = h;
    image.pixels.assign(static_cast<std::size_t>(w) * h, value);
    return image;
}

render::Image Noise(int w, int h, unsigned seed) {
    render::Image image = Flat(w, h, glm::vec3(0));
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    for (glm::vec3& p : image.pixels) p = {u(rng), u(rng), u(rng)};
    return image;
}

TEST(ImageMetrics, IdenticalImagesAreAPerfectMatch) {
    render::Image a = Noise(40, 30, 1);
    ImageMetrics m;
    ASSERT_TRUE(CompareImages(a, a, {}, m));
    EXPECT_EQ(m.comparedPixels, 1200u);
    EXPECT_EQ(m.rmse, 0.0);
    EXPECT_EQ(m.psnr, kPsnrIdentical);
    EXPECT_EQ(m.within1, 1.0);
    EXPECT_EQ(m.within2, 1.0);
    EXPECT_EQ(m.maxDiff8, 0);
    EXPECT_NEAR(m.ssim, 1.0, 1e-12);
    EXPECT_EQ(m.relMse, 0.0);
}

TEST(ImageMetrics, SizesMustAgree) {
    ImageMetrics m;
    EXPECT_FALSE(CompareImages(Flat(4, 4, {}), Flat(4, 5, {}), {}, m));
}

TEST(ImageMetrics, KnownDifferencesGiveKnownNumbers) {
    // Display values 100/255 everywhere, one pixel 103/255 in red only.
    const float base = static_cast<float>(SrgbToLinear(100 / 255.0));
    render::Image ref = Flat(10, 10, glm::vec3(base));
    render::Image test = ref;
    test.At(3, 4).r = static_cast<float>(SrgbToLinear(103 / 255.0));
    ImageMetrics m;
    ASSERT_TRUE(CompareImages(test, ref, {}, m));
    EXPECT_EQ(m.maxDiff8, 3);
    EXPECT_DOUBLE_EQ(m.within2, 0.99);
    EXPECT_DOUBLE_EQ(m.within1, 0.99);
    double mse = (3 / 255.0) * (3 / 255.0) / 300.0;
    // The float image holds the codes to ~1e-7, so the numbers agree to that.
    EXPECT_NEAR(m.rmse, std::sqrt(mse), 1e-7);
    EXPECT_NEAR(m.psnr, -10 * std::log10(mse), 1e-3);
    EXPECT_LT(m.ssim, 1.0);

    // Two codes off counts as within 2 but not within 1.
    test.At(3, 4).r = static_cast<float>(SrgbToLinear(102 / 255.0));
    ASSERT_TRUE(CompareImages(test, ref, {}, m));
    EXPECT_DOUBLE_EQ(m.within2, 1.0);
    EXPECT_DOUBLE_EQ(m.within1, 0.99);
}

TEST(ImageMetrics, MaskLeavesPixelsOut) {
    render::Image ref = Flat(10, 10, glm::vec3(0.2f));
    render::Image test = ref;
    for (int y = 0; y < 3; ++y)
        for (int x = 5; x < 10; ++x) test.At(x, y) = glm::vec3(1.0f);
    ImageMetrics m;
    ASSERT_TRUE(CompareImages(test, ref, {}, m));
    EXPECT_DOUBLE_EQ(m.within2, 0.85);
    PixelMask mask{{PixelRect{5, 0, 9, 2}}};
    ASSERT_TRUE(CompareImages(test, ref, mask, m));
    EXPECT_EQ(m.maskedPixels, 15u);
    EXPECT_EQ(m.comparedPixels, 85u);
    EXPECT_EQ(m.within2, 1.0);
    EXPECT_EQ(m.psnr, kPsnrIdentical);
    EXPECT_NEAR(m.ssim, 1.0, 1e-12);
}

TEST(ImageMetrics, NonFinitePixelsCountAsWrong) {
    render::Image ref = Flat(4, 4, glm::vec3(0.5f));
    render::Image test = ref;
    test.At(1, 1) = glm::vec3(std::nanf(""));
    ImageMetrics m;
    ASSERT_TRUE(CompareImages(test, ref, {}, m));
    EXPECT_TRUE(std::isfinite(m.psnr));
    EXPECT_DOUBLE_EQ(m.within2, 15.0 / 16.0);
    EXPECT_TRUE(std::isfinite(m.ssim));
}

TEST(ImageMetrics, SsimFallsWithNoiseAndIgnoresAConstantShiftLessThanNoise) {
    render::Image a = Noise(48, 48, 3);
    render::Image noisy = a, shifted = a;
    std::mt19937 rng(4);
    std::normal_distribution<float> n(0.0f, 0.1f);
    for (glm::vec3& p : noisy.pixels) p += glm::vec3(n(rng), n(rng), n(rng));
    for (glm::vec3& p : shifted.pixels) p = glm::clamp(p * 0.9f, 0.0f, 1.0f);
    double sNoisy = Ssim(noisy, a, {}), sShifted = Ssim(shifted, a, {});
    EXPECT_LT(sNoisy, 0.95);
    EXPECT_GT(sShifted, sNoisy);
    EXPECT_GT(sNoisy, 0.0);
}

TEST(ImageMetrics, RelMseIsRelativeToTheReference) {
    render::Image ref = Flat(2, 2, glm::vec3(10.0f));
    render::Image test = Flat(2, 2, glm::vec3(11.0f));
    ImageMetrics m;
    ASSERT_TRUE(CompareImages(test, ref, {}, m));
    EXPECT_NEAR(m.relMse, 1.0 / (100.0 + 0.01), 1e-9);
    EXPECT_NEAR(m.rmseLinear, 1.0, 1e-6);
    EXPECT_EQ(m.within2, 1.0);  // both clamp to white on screen
}

TEST(ImageMetrics, DifferenceImageShowsScaledDisplayDifference) {
    render::Image a = Flat(3, 1, glm::vec3(static_cast<float>(SrgbToLinear(0.5))));
    render::Image b = a;
    b.At(1, 0).g = static_cast<float>(SrgbToLinear(0.52));
    render::Image d = DifferenceImage(a, b, 10.0, PixelMask{{PixelRect{2, 0, 2, 0}}});
    EXPECT_EQ(Quantize8(d.At(0, 0).g), 0);
    EXPECT_NEAR(LinearToSrgb(d.At(1, 0).g), 0.2, 1e-5);
    EXPECT_EQ(Quantize8(d.At(1, 0).r), 0);
    EXPECT_GT(d.At(2, 0).b, 0.0f);  // masked: drawn blue
}

TEST(ImageMetrics, SideBySidePlacesImagesLeftToRight) {
    render::Image a = Flat(3, 2, glm::vec3(1.0f)), b = Flat(2, 3, glm::vec3(0.25f));
    render::Image s = SideBySide({&a, &b});
    EXPECT_EQ(s.width, 3 + 2 + 2);
    EXPECT_EQ(s.height, 3);
    EXPECT_EQ(s.At(0, 0), glm::vec3(1.0f));
    EXPECT_EQ(s.At(5, 2), glm::vec3(0.25f));
    EXPECT_NE(s.At(3, 0), glm::vec3(1.0f));  // the gap
    EXPECT_NE(s.At(0, 2), glm::vec3(1.0f));  // below the shorter image
}

}  // namespace
}  // namespace snell::app
