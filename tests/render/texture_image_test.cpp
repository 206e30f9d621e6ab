// Image textures through OpenImageIO's TextureSystem: POV-Ray's point lookup, MIP-filtered
// lookups, the whole-texture mean, `once`, alpha, the cache, and degenerate lookups.

#include "render/texture/image_texture.h"

#include <OpenImageIO/imageio.h>
#include <glm/exponential.hpp>
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <string>
#include <thread>
#include <vector>

namespace snell::render {
namespace {

namespace fs = std::filesystem;

double SrgbToLinear(double c) {
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

/// A fresh directory per test under gtest's temporary directory.
fs::path TestDir(const std::string& name) {
    fs::path dir = fs::path(testing::TempDir()) / ("snell_texture_" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

/// An 8-bit image written by OpenImageIO; row 0 is the top row of the file.
struct ByteImage {
    int width = 0, height = 0, channels = 0;
    std::vector<unsigned char> bytes;

    unsigned char At(int col, int rowFromTop, int c) const {
        return bytes[(static_cast<std::size_t>(rowFromTop) * width + col) * channels + c];
    }
    /// Linear value of a texel as POV-Ray decodes an sRGB file.
    glm::dvec3 Linear(int col, int rowFromTop) const {
        glm::dvec3 v;
        for (int c = 0; c < 3; ++c) v[c] = SrgbToLinear(At(col, rowFromTop, c) / 255.0);
        return v;
    }
    glm::dvec3 LinearMean() const {
        glm::dvec3 sum(0.0);
        for (int j = 0; j < height; ++j)
            for (int i = 0; i < width; ++i) sum += Linear(i, j);
        return sum / double(width * height);
    }
};

ByteImage RandomImage(int w, int h, int channels, unsigned seed) {
    ByteImage img{w, h, channels, {}};
    std::mt19937 rng(seed);
    img.bytes.resize(static_cast<std::size_t>(w) * h * channels);
    for (auto& b : img.bytes) b = static_cast<unsigned char>(rng() & 255);
    return img;
}

void WritePng(const fs::path& path, const ByteImage& img) {
    auto out = OIIO::ImageOutput::create(path.string());
    ASSERT_TRUE(out) << OIIO::geterror();
    OIIO::ImageSpec spec(img.width, img.height, img.channels, OIIO::TypeDesc::UINT8);
    // Write the bytes as given: OpenImageIO would otherwise un-premultiply colour by alpha.
    spec.attribute("oiio:UnassociatedAlpha", 1);
    ASSERT_TRUE(out->open(path.string(), spec)) << out->geterror();
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, img.bytes.data())) << out->geterror();
    out->close();
}

ImageLookup PointLookup(double u, double v,
                        ImageInterpolation interp = ImageInterpolation::Nearest) {
    ImageLookup q;
    q.u = u;
    q.v = v;
    q.interpolation = interp;
    q.mode = ImageFilterMode::Point;
    return q;
}

/// Column and row (from the top) of the texel holding (u, v) on a repeating image.
void NearestTexel(double u, double v, int w, int h, int* col, int* row) {
    double fu = u - std::floor(u), fv = v - std::floor(v);
    *col = static_cast<int>(std::floor(fu * w)) % w;
    *row = h - 1 - static_cast<int>(std::floor(fv * h)) % h;
}

void ExpectNear(const glm::dvec3& a, const glm::dvec3& b, double tol, const std::string& what) {
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(a[c], b[c], tol) << what << " channel " << c;
}

class ImageTextureTest : public testing::Test {
  protected:
    void SetUp() override {
        dir = TestDir(testing::UnitTest::GetInstance()->current_test_info()->name());
        options.cacheDir = (dir / "cache").string();
    }
    int Load(ImageTextures& textures, const fs::path& path) {
        std::string error;
        int id = textures.Load(path.string(), &error);
        EXPECT_GE(id, 0) << error;
        return id;
    }
    fs::path dir;
    ImageTextureOptions options;
};

TEST_F(ImageTextureTest, PointSamplingIsPovRaysNearestTexelDecodedFromSrgb) {
    ByteImage img = RandomImage(64, 48, 3, 1);
    WritePng(dir / "random.png", img);
    ImageTextures textures(options);
    int id = Load(textures, dir / "random.png");
    ASSERT_EQ(textures.Width(id), 64);
    ASSERT_EQ(textures.Height(id), 48);
    std::mt19937_64 rng(8);
    std::uniform_real_distribution<double> coord(-3.0, 3.0);
    int checked = 0;
    for (int i = 0; i < 800; ++i) {
        double u = coord(rng), v = coord(rng);
        double tu = u * 64, tv = v * 48;
        if (std::abs(tu - std::round(tu)) < 1e-6 || std::abs(tv - std::round(tv)) < 1e-6) continue;
        int col, row;
        NearestTexel(u, v, 64, 48, &col, &row);
        ImageSample s = textures.Lookup(id, PointLookup(u, v));
        ExpectNear(s.rgb, img.Linear(col, row), 1e-6,
                   "u=" + std::to_string(u) + " v=" + std::to_string(v));
        EXPECT_EQ(s.alpha, 1.0);
        EXPECT_FALSE(s.filtered);
        ++checked;
    }
    EXPECT_GT(checked, 700);
    // The top row of the file is at v just below 1, the bottom row just above 0.
    ExpectNear(textures.Lookup(id, PointLookup(0.5 / 64, 1.0 - 0.5 / 48)).rgb, img.Linear(0, 0),
               1e-6, "top-left");
    ExpectNear(textures.Lookup(id, PointLookup(0.5 / 64, 0.5 / 48)).rgb, img.Linear(0, 47), 1e-6,
               "bottom-left");
}

TEST_F(ImageTextureTest, BilinearPointSamplingInterpolatesBetweenTexelCentres) {
    ByteImage img = RandomImage(16, 16, 3, 2);
    WritePng(dir / "small.png", img);
    ImageTextures textures(options);
    int id = Load(textures, dir / "small.png");
    for (int i = 0; i < 15; ++i) {
        int row = 5;
        double v = 1.0 - (row + 0.5) / 16.0;
        ImageSample centre =
            textures.Lookup(id, PointLookup((i + 0.5) / 16.0, v, ImageInterpolation::Bilinear));
        ExpectNear(centre.rgb, img.Linear(i, row), 1e-6, "centre");
        ImageSample between =
            textures.Lookup(id, PointLookup((i + 1.0) / 16.0, v, ImageInterpolation::Bilinear));
        ExpectNear(between.rgb, 0.5 * (img.Linear(i, row) + img.Linear(i + 1, row)), 1e-6,
                   "between " + std::to_string(i));
    }
}

TEST_F(ImageTextureTest, FootprintSpanningTheWholeTextureGivesItsMean) {
    ByteImage img = RandomImage(64, 64, 3, 3);
    WritePng(dir / "random64.png", img);
    ImageTextures textures(options);
    int id = Load(textures, dir / "random64.png");
    glm::dvec3 mean = img.LinearMean();
    ExpectNear(textures.MeanRgb(id), mean, 1e-6, "stored mean");
    std::mt19937_64 rng(4);
    std::uniform_real_distribution<double> coord(-10.0, 10.0);
    for (ImageFilterMode mode : {ImageFilterMode::Anisotropic, ImageFilterMode::Isotropic}) {
        for (double size : {1.0, 1.5, 40.0, 1e9}) {
            for (int i = 0; i < 20; ++i) {
                ImageLookup q;
                q.u = coord(rng);
                q.v = coord(rng);
                q.dudx = size;
                q.dvdy = -size;
                q.mode = mode;
                ImageSample s = textures.Lookup(id, q);
                ExpectNear(s.rgb, mean, 1e-5, "size " + std::to_string(size));
                EXPECT_TRUE(s.filtered);
                EXPECT_NEAR(s.footprintTexels, 64.0, 1e-9);  // clamped to the whole texture
            }
        }
    }
}

TEST_F(ImageTextureTest, MipFilteredLookupsAverageBlocksInTheRightPlace) {
    // 8x8-texel blocks of one random colour each: any MIP level up to the block size holds
    // the block colour around the block's centre, so a footprint of 2 to 8 texels there must
    // return it exactly, whatever the level selection -- but only if (u, v) -> (s, t) is
    // oriented right.
    ByteImage img{64, 64, 3, {}};
    img.bytes.resize(64 * 64 * 3);
    std::mt19937 rng(5);
    std::vector<unsigned char> blocks(8 * 8 * 3);
    for (auto& b : blocks) b = static_cast<unsigned char>(rng() & 255);
    for (int j = 0; j < 64; ++j)
        for (int i = 0; i < 64; ++i)
            for (int c = 0; c < 3; ++c)
                img.bytes[(j * 64 + i) * 3 + c] = blocks[((j / 8) * 8 + i / 8) * 3 + c];
    WritePng(dir / "blocks.png", img);
    ImageTextures textures(options);
    int id = Load(textures, dir / "blocks.png");
    for (ImageFilterMode mode : {ImageFilterMode::Anisotropic, ImageFilterMode::Isotropic}) {
        for (ImageInterpolation interp :
             {ImageInterpolation::Nearest, ImageInterpolation::Bilinear}) {
            for (int bj = 0; bj < 8; ++bj) {
                for (int bi = 0; bi < 8; ++bi) {
                    for (double texels : {2.5, 4.0}) {
                        ImageLookup q;
                        q.u = (bi * 8 + 4.0) / 64.0;
                        q.v = 1.0 - (bj * 8 + 4.0) / 64.0;
                        q.dudx = texels / 64.0;
                        q.dvdy = (mode == ImageFilterMode::Anisotropic ? 0.5 : 1.0) * texels / 64.0;
                        q.mode = mode;
                        q.interpolation = interp;
                        ImageSample s = textures.Lookup(id, q);
                        ExpectNear(s.rgb, img.Linear(bi * 8, bj * 8), 2e-5,
                                   "block " + std::to_string(bi) + "," + std::to_string(bj));
                        EXPECT_TRUE(s.filtered);
                    }
                }
            }
        }
    }
}

TEST_F(ImageTextureTest, MagnifiedNearestFootprintsAreExactBoxAveragesOfTexels) {
    ByteImage img = RandomImage(32, 32, 3, 6);
    WritePng(dir / "mag.png", img);
    ImageTextures textures(options);
    int id = Load(textures, dir / "mag.png");
    int row = 9;
    double v = 1.0 - (row + 0.5) / 32.0;
    for (int i = 1; i < 31; ++i) {
        ImageLookup q;
        q.u = i / 32.0;  // on the boundary between columns i-1 and i
        q.v = v;
        q.dudx = 1.0 / 32.0;  // one texel wide in u (box half-width 1/2 texel)
        q.mode = ImageFilterMode::Anisotropic;
        ImageSample s = textures.Lookup(id, q);
        ExpectNear(s.rgb, 0.5 * (img.Linear(i - 1, row) + img.Linear(i, row)), 1e-6,
                   "boundary " + std::to_string(i));
        q.u = (i + 0.5) / 32.0;
        q.dudx = 0.5 / 32.0;  // inside one texel
        ExpectNear(textures.Lookup(id, q).rgb, img.Linear(i, row), 1e-6, "inside");
        q.dudx = 1.5 / 32.0;  // 3/4 texel either side: 1/6, 2/3, 1/6
        ExpectNear(
            textures.Lookup(id, q).rgb,
            (img.Linear(i - 1, row) + 4.0 * img.Linear(i, row) + img.Linear(i + 1, row)) / 6.0,
            1e-6, "three texels");
    }
}

TEST_F(ImageTextureTest, OnceIsClearOutsideAndBlendsCoverageAtTheEdge) {
    ByteImage img = RandomImage(32, 32, 3, 7);
    WritePng(dir / "once.png", img);
    ImageTextures textures(options);
    int id = Load(textures, dir / "once.png");
    ImageLookup q = PointLookup(1.5, 0.5);
    q.once = true;
    q.wraps = {ImageWrap::Clear, ImageWrap::Clear};
    ImageSample s = textures.Lookup(id, q);
    EXPECT_EQ(s.alpha, 0.0);
    EXPECT_EQ(s.rgb, glm::dvec3(1.0));
    q.u = 0.5;
    EXPECT_EQ(textures.Lookup(id, q).alpha, 1.0);
    // A footprint a quarter of the image wide, centred on the left edge: half inside.
    q.mode = ImageFilterMode::Anisotropic;
    q.u = 0.0;
    q.dudx = 0.25;
    s = textures.Lookup(id, q);
    EXPECT_GT(s.alpha, 0.35);
    EXPECT_LT(s.alpha, 0.65);
    // Entirely outside: clear, with no lookup at all.
    q.u = -0.5;
    s = textures.Lookup(id, q);
    EXPECT_EQ(s.alpha, 0.0);
    // Repeating images never become transparent.
    q.wraps = {ImageWrap::Periodic, ImageWrap::Periodic};
    q.once = false;
    EXPECT_NEAR(textures.Lookup(id, q).alpha, 1.0, 1e-6);
}

TEST_F(ImageTextureTest, AlphaBecomesTransmitWithStraightColour) {
    ByteImage img = RandomImage(8, 8, 4, 8);
    for (int i = 0; i < 8 * 8; ++i) img.bytes[i * 4 + 3] = static_cast<unsigned char>(40 + i * 3);
    WritePng(dir / "alpha.png", img);
    ImageTextures textures(options);
    int id = Load(textures, dir / "alpha.png");
    for (int j = 0; j < 8; ++j) {
        for (int i = 0; i < 8; ++i) {
            ImageSample s = textures.Lookup(id, PointLookup((i + 0.5) / 8, 1.0 - (j + 0.5) / 8));
            EXPECT_NEAR(s.alpha, img.At(i, j, 3) / 255.0, 1e-6);
            ExpectNear(s.rgb, img.Linear(i, j), 1e-5, "alpha texel");
        }
    }
}

TEST_F(ImageTextureTest, FloatImagesAreLinearAlready) {
    std::vector<float> pixels = {0.25f, 2.5f, 0.0f, 0.75f, 0.125f, 1.0f,
                                 0.5f,  0.5f, 0.5f, 4.0f,  0.0f,   0.01f};
    fs::path path = dir / "linear.exr";
    auto out = OIIO::ImageOutput::create(path.string());
    ASSERT_TRUE(out);
    ASSERT_TRUE(out->open(path.string(), OIIO::ImageSpec(2, 2, 3, OIIO::TypeDesc::FLOAT)));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, pixels.data()));
    out->close();
    ImageTextures textures(options);
    int id = Load(textures, path);
    // Bottom-right texel: file row 1, column 1.
    ImageSample s = textures.Lookup(id, PointLookup(0.75, 0.25));
    ExpectNear(s.rgb, glm::dvec3(4.0, 0.0, 0.01), 1e-6, "exr");
}

TEST_F(ImageTextureTest, WorkingGammaReencodesLinearValues) {
    ByteImage img = RandomImage(4, 4, 3, 9);
    WritePng(dir / "gamma.png", img);
    ImageTextureOptions legacy = options;
    legacy.workingGamma = 2.2;
    ImageTextures textures(legacy);
    int id = Load(textures, dir / "gamma.png");
    ImageSample s = textures.Lookup(id, PointLookup(0.125, 1.0 - 0.125));
    glm::dvec3 expected = glm::pow(img.Linear(0, 0), glm::dvec3(1.0 / 2.2));
    ExpectNear(s.rgb, expected, 1e-5, "gamma 2.2");
}

TEST_F(ImageTextureTest, MissingAndBrokenFilesAreErrors) {
    ImageTextures textures(options);
    std::string error;
    EXPECT_EQ(textures.Load((dir / "nope.png").string(), &error), -1);
    EXPECT_NE(error.find("nope.png"), std::string::npos) << error;
    std::ofstream((dir / "broken.png").string()) << "this is not a PNG file at all";
    error.clear();
    EXPECT_EQ(textures.Load((dir / "broken.png").string(), &error), -1);
    EXPECT_NE(error.find("broken.png"), std::string::npos) << error;
    error.clear();
    EXPECT_EQ(textures.Load(dir.string(), &error), -1);  // a directory
    EXPECT_FALSE(error.empty());
}

TEST_F(ImageTextureTest, CacheIsReusedAndRebuiltWhenTheSourceChanges) {
    ByteImage first = RandomImage(16, 16, 3, 10);
    WritePng(dir / "cached.png", first);
    std::string cacheFile;
    fs::file_time_type stamp;
    {
        ImageTextures textures(options);
        int id = Load(textures, dir / "cached.png");
        cacheFile = textures.CacheFile(id);
        ASSERT_TRUE(fs::exists(cacheFile));
        stamp = fs::last_write_time(cacheFile);
        EXPECT_EQ(fs::path(cacheFile).parent_path(), fs::path(options.cacheDir));
    }
    {
        ImageTextures textures(options);
        int id = Load(textures, dir / "cached.png");
        EXPECT_EQ(textures.CacheFile(id), cacheFile);
        EXPECT_EQ(fs::last_write_time(cacheFile), stamp);  // not rebuilt
        ExpectNear(textures.Lookup(id, PointLookup(0.5 / 16, 1 - 0.5 / 16)).rgb, first.Linear(0, 0),
                   1e-6, "cached");
    }
    ByteImage second = RandomImage(16, 16, 3, 11);
    WritePng(dir / "cached.png", second);
    fs::last_write_time(dir / "cached.png", stamp + std::chrono::seconds(5));
    {
        ImageTextures textures(options);
        int id = Load(textures, dir / "cached.png");
        EXPECT_NE(textures.CacheFile(id), cacheFile);
        ExpectNear(textures.Lookup(id, PointLookup(0.5 / 16, 1 - 0.5 / 16)).rgb,
                   second.Linear(0, 0), 1e-6, "rebuilt");
    }
    // A corrupt file under the cache name is replaced, not trusted.
    std::string corrupt;
    {
        ImageTextures textures(options);
        corrupt = textures.CacheFile(Load(textures, dir / "cached.png"));
    }
    std::ofstream(corrupt, std::ios::trunc) << "garbage";
    ImageTextures textures(options);
    int id = Load(textures, dir / "cached.png");
    ExpectNear(textures.Lookup(id, PointLookup(0.5 / 16, 1 - 0.5 / 16)).rgb, second.Linear(0, 0),
               1e-6, "after corruption");
}

/// Sets an environment variable for the scope, restoring the old value afterwards.
class ScopedEnv {
  public:
    ScopedEnv(const char* name, const std::string& value) : name(name) {
        if (const char* old = std::getenv(name)) saved = old, had = true;
        ::setenv(name, value.c_str(), 1);
    }
    ~ScopedEnv() {
        if (had)
            ::setenv(name, saved.c_str(), 1);
        else
            ::unsetenv(name);
    }

  private:
    const char* name;
    std::string saved;
    bool had = false;
};

TEST_F(ImageTextureTest, UnusableCacheDirectoriesFallBackOrFailClearly) {
    ByteImage img = RandomImage(4, 4, 3, 15);
    WritePng(dir / "fb.png", img);
    std::ofstream((dir / "a-file").string()) << "x";
    std::string blocked = (dir / "a-file" / "cache").string();  // under a file: never creatable
    {
        ScopedEnv env1("SNELL_TEXTURE_CACHE", blocked);
        ScopedEnv env2("XDG_CACHE_HOME", blocked);
        ScopedEnv env3("HOME", blocked);
        ImageTextures textures(ImageTextureOptions{});
        int id = Load(textures, dir / "fb.png");
        EXPECT_NE(textures.CacheDir().find("snell-textures-"), std::string::npos)
            << textures.CacheDir();
        ExpectNear(textures.Lookup(id, PointLookup(0.125, 0.875)).rgb, img.Linear(0, 0), 1e-6,
                   "fallback");
    }
    ImageTextureOptions explicitDir;
    explicitDir.cacheDir = blocked;
    ImageTextures textures(explicitDir);
    std::string error;
    EXPECT_EQ(textures.Load((dir / "fb.png").string(), &error), -1);
    EXPECT_NE(error.find("texture cache directory"), std::string::npos) << error;
}

TEST_F(ImageTextureTest, DegenerateLookupsStayFinite) {
    ByteImage img = RandomImage(8, 8, 3, 12);
    WritePng(dir / "d.png", img);
    ImageTextures textures(options);
    int id = Load(textures, dir / "d.png");
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<double> values = {0.0, 0.3, -1e300, 1e300, nan, inf, -inf, 1e-320};
    for (ImageFilterMode mode :
         {ImageFilterMode::Point, ImageFilterMode::Isotropic, ImageFilterMode::Anisotropic}) {
        for (double a : values) {
            for (double b : values) {
                for (ImageWraps wraps : {ImageWraps{ImageWrap::Periodic, ImageWrap::Clamp},
                                         ImageWraps{ImageWrap::Clear, ImageWrap::Clear}}) {
                    ImageLookup q;
                    q.u = a;
                    q.v = b;
                    q.dudx = b;
                    q.dvdx = a;
                    q.dudy = a;
                    q.dvdy = b;
                    q.mode = mode;
                    q.wraps = wraps;
                    q.once = wraps.u == ImageWrap::Clear;
                    ImageSample s = textures.Lookup(id, q);
                    for (int c = 0; c < 3; ++c) EXPECT_TRUE(std::isfinite(s.rgb[c]));
                    EXPECT_TRUE(std::isfinite(s.alpha));
                    EXPECT_TRUE(std::isfinite(s.footprintTexels));
                    EXPECT_GE(s.alpha, 0.0);
                    EXPECT_LE(s.alpha, 1.0);
                }
            }
        }
    }
}

TEST_F(ImageTextureTest, ConcurrentLookupsMatchSequentialOnes) {
    ByteImage img = RandomImage(128, 128, 3, 13);
    WritePng(dir / "mt.png", img);
    ImageTextures textures(options);
    int id = Load(textures, dir / "mt.png");
    std::vector<ImageLookup> queries;
    std::mt19937_64 rng(14);
    std::uniform_real_distribution<double> coord(-2.0, 2.0), d(-0.05, 0.05);
    for (int i = 0; i < 3000; ++i) {
        ImageLookup q;
        q.u = coord(rng);
        q.v = coord(rng);
        q.dudx = d(rng);
        q.dvdx = d(rng);
        q.dudy = d(rng);
        q.dvdy = d(rng);
        q.mode = static_cast<ImageFilterMode>(i % 3);
        q.interpolation = i % 2 ? ImageInterpolation::Bilinear : ImageInterpolation::Nearest;
        queries.push_back(q);
    }
    std::vector<ImageSample> expected;
    for (const auto& q : queries) expected.push_back(textures.Lookup(id, q));
    std::atomic<int> mismatches{0};
    auto worker = [&](int offset) {
        for (std::size_t k = 0; k < queries.size(); ++k) {
            std::size_t i = (k + offset) % queries.size();
            ImageSample s = textures.Lookup(id, queries[i]);
            if (s.rgb != expected[i].rgb || s.alpha != expected[i].alpha) ++mismatches;
        }
    };
    std::thread a(worker, 0), b(worker, 1500);
    a.join();
    b.join();
    EXPECT_EQ(mismatches.load(), 0);
}

}  // namespace
}  // namespace snell::render
