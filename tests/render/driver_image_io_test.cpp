// Image files: each format round-trips, 8/16-bit files are sRGB-encoded as POV-Ray 3.7 writes
// them (linear 0.5 -> 188), and a failed write never destroys the file it would replace.

#include "render/image_io.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <signal.h>
#include <string>
#include <sys/resource.h>
#include <unistd.h>

namespace snell::render {
namespace {

namespace fs = std::filesystem;

class ImageFiles : public ::testing::Test {
  protected:
    void SetUp() override {
        dir = fs::temp_directory_path() /
              ("snell-image-io-" + std::to_string(getpid()) + "-" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    void TearDown() override { fs::remove_all(dir); }

    std::string Path(const std::string& name) const { return (dir / name).string(); }

    /// Every file in the folder except `keep`: a temporary left behind shows up here.
    std::size_t StrayFiles(const std::string& keep = "") const {
        std::size_t n = 0;
        for (const auto& e : fs::directory_iterator(dir))
            if (e.path().filename() != keep) ++n;
        return n;
    }

    fs::path dir;
};

Image Ramp(int w, int h) {
    Image image;
    image.width = w;
    image.height = h;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) image.pixels.push_back({x / (w - 1.0f), y / (h - 1.0f), 0.5f});
    return image;
}

std::string ReadBytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

TEST(SrgbCurve, MatchesPovRayQuantisation) {
    // Checked against Debian's povray 3.7: rgb 0.5 with assumed_gamma 1 stores 188 in an 8-bit
    // PNG and 48192 in a 16-bit one.
    EXPECT_EQ(QuantizeSrgb(0.5, 255), 188u);
    EXPECT_EQ(QuantizeSrgb(0.5, 65535), 48192u);
    EXPECT_EQ(QuantizeSrgb(0.0, 255), 0u);
    EXPECT_EQ(QuantizeSrgb(1.0, 255), 255u);
    EXPECT_EQ(QuantizeSrgb(7.0, 255), 255u);  // clamped, as POV-Ray does
    EXPECT_EQ(QuantizeSrgb(-1.0, 255), 0u);
    EXPECT_EQ(QuantizeSrgb(std::nan(""), 255), 0u);
    for (double v : {0.001, 0.01, 0.2, 0.5, 0.9}) EXPECT_NEAR(DecodeSrgb(EncodeSrgb(v)), v, 1e-12);
    // The 8-bit table agrees with rounding the curve, all over the range.
    for (int i = 0; i <= 100000; ++i) {
        double v = i / 100000.0;
        ASSERT_EQ(QuantizeSrgb(v, 255), static_cast<unsigned>(std::lround(EncodeSrgb(v) * 255)))
            << v;
    }
}

TEST(ImageFormats, NamesAndExtensions) {
    EXPECT_EQ(FormatOfPath("a/b.PNG"), ImageFormat::Png);
    EXPECT_EQ(FormatOfPath("x.exr"), ImageFormat::Exr);
    EXPECT_EQ(FormatOfPath("x.tif"), ImageFormat::Tiff);
    EXPECT_EQ(FormatOfPath("x.ppm"), ImageFormat::Ppm);
    EXPECT_EQ(FormatOfPath("x"), ImageFormat::FromExtension);
    EXPECT_EQ(ParseImageFormat("tiff"), ImageFormat::Tiff);
    EXPECT_STREQ(FormatExtension(ImageFormat::Exr), "exr");
}

TEST_F(ImageFiles, Png8StoresPovRayValues) {
    Image image;
    image.width = 2;
    image.height = 1;
    image.pixels = {glm::vec3(0.5f), glm::vec3(1.0f, 0.0f, 0.25f)};
    std::string error;
    ASSERT_TRUE(WriteImage(Path("half.png"), image, {}, &error)) << error;

    auto in = OIIO::ImageInput::open(Path("half.png"));
    ASSERT_TRUE(in);
    EXPECT_EQ(in->spec().format, OIIO::TypeDesc::UINT8);
    unsigned char raw[6];
    ASSERT_TRUE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, raw));
    EXPECT_EQ(raw[0], 188);
    EXPECT_EQ(raw[3], 255);
    EXPECT_EQ(raw[4], 0);
    EXPECT_EQ(raw[5], QuantizeSrgb(0.25, 255));

    Image back;
    ASSERT_TRUE(ReadImage(Path("half.png"), back, &error)) << error;
    EXPECT_NEAR(back.At(0, 0).x, 0.5f, 0.003f);
    EXPECT_EQ(StrayFiles("half.png"), 0u);
}

struct FormatCase {
    std::string file;
    int bits;
    double tolerance;  ///< in linear units, after decoding
};

class RoundTrip : public ImageFiles, public ::testing::WithParamInterface<FormatCase> {};

TEST_P(RoundTrip, WriteThenReadGivesTheImage) {
    const FormatCase& c = GetParam();
    Image image = Ramp(17, 9);
    WriteOptions options;
    options.bits = c.bits;
    std::string error;
    ASSERT_TRUE(WriteImage(Path(c.file), image, options, &error)) << error;
    Image back;
    ASSERT_TRUE(ReadImage(Path(c.file), back, &error)) << error;
    ASSERT_EQ(back.width, 17);
    ASSERT_EQ(back.height, 9);
    double worst = 0.0;
    for (std::size_t i = 0; i < image.pixels.size(); ++i)
        for (int ch = 0; ch < 3; ++ch)
            worst = std::max(worst, std::abs(double(back.pixels[i][ch]) - image.pixels[i][ch]));
    EXPECT_LE(worst, c.tolerance) << c.file;
    EXPECT_EQ(StrayFiles(c.file), 0u);
}

// Half an 8-bit sRGB step is at most 0.5/255 * 2.275 = 0.0045 linear (near white), 16-bit
// 2e-5; EXR keeps floats.
INSTANTIATE_TEST_SUITE_P(
    Formats, RoundTrip,
    ::testing::Values(FormatCase{"a.png", 8, 0.0045}, FormatCase{"a16.png", 16, 2e-5},
                      FormatCase{"a.exr", 8, 0.0}, FormatCase{"a.ppm", 8, 0.0045},
                      FormatCase{"a.tiff", 8, 0.0045}, FormatCase{"a16.tif", 16, 2e-5}),
    [](const ::testing::TestParamInfo<FormatCase>& p) {
        std::string n = p.param.file;
        for (char& ch : n)
            if (ch == '.') ch = '_';
        return n;
    });

TEST_F(ImageFiles, ExplicitFormatOverridesTheExtension) {
    WriteOptions options;
    options.format = ImageFormat::Exr;
    std::string error;
    ASSERT_TRUE(WriteImage(Path("picture.img"), Ramp(4, 4), options, &error)) << error;
    auto in = OIIO::ImageInput::open(Path("picture.img"));
    ASSERT_TRUE(in);
    EXPECT_STREQ(in->format_name(), "openexr");
}

TEST_F(ImageFiles, MissingFolderFailsCleanly) {
    std::string error;
    EXPECT_FALSE(WriteImage(Path("no/such/dir/x.png"), Ramp(4, 4), {}, &error));
    EXPECT_NE(error.find("no/such/dir/x.png"), std::string::npos) << error;
}

TEST_F(ImageFiles, FailedRenameKeepsWhatIsThere) {
    // The target is a non-empty directory: the rename must fail, and neither the directory
    // nor its content may suffer, and no temporary file may stay behind.
    fs::create_directories(dir / "out.png");
    std::ofstream(dir / "out.png" / "keep.txt") << "precious";
    std::string error;
    EXPECT_FALSE(WriteImage(Path("out.png"), Ramp(8, 8), {}, &error));
    EXPECT_FALSE(error.empty());
    EXPECT_EQ(ReadBytes(Path("out.png/keep.txt")), "precious");
    EXPECT_EQ(StrayFiles("out.png"), 0u);
}

/// Runs `write` under a small file-size limit, which makes a write fail half-way even for root
/// (where permissions would not stop it).
bool WriteUnderSizeLimit(rlim_t bytes, const std::function<bool()>& write) {
    struct rlimit saved {};
    if (getrlimit(RLIMIT_FSIZE, &saved) != 0) return true;
    auto* previous = signal(SIGXFSZ, SIG_IGN);
    struct rlimit small = saved;
    small.rlim_cur = bytes;
    bool ok = setrlimit(RLIMIT_FSIZE, &small) == 0 ? write() : true;
    setrlimit(RLIMIT_FSIZE, &saved);
    signal(SIGXFSZ, previous);
    return ok;
}

TEST_F(ImageFiles, FailedWriteKeepsTheOldFile) {
    // Noise does not compress, so every format's file must exceed the 4 KiB limit.
    Image noisy = Ramp(256, 256);
    for (std::size_t i = 0; i < noisy.pixels.size(); ++i)
        noisy.pixels[i].z = static_cast<float>((i * 2654435761u) % 1000) / 1000.0f;
    std::size_t written = 0;
    for (const char* name : {"old.ppm", "old.png", "old.exr", "old.tiff"}) {
        std::string error;
        ASSERT_TRUE(WriteImage(Path(name), Ramp(4, 4), {}, &error)) << error;
        ++written;
        std::string before = ReadBytes(Path(name));
        bool ok =
            WriteUnderSizeLimit(4096, [&] { return WriteImage(Path(name), noisy, {}, &error); });
        EXPECT_FALSE(ok) << name;
        EXPECT_FALSE(error.empty()) << name;
        EXPECT_TRUE(ReadBytes(Path(name)) == before) << name << ": the old file was changed";
        EXPECT_EQ(StrayFiles(), written) << name << ": a temporary file was left behind";
    }
}

TEST_F(ImageFiles, ReadsGreyAndAlphaPngsFromOtherWriters) {
    // The native PNG reader against OpenImageIO's writer: grey 8-bit and RGBA 16-bit.
    {
        auto out = OIIO::ImageOutput::create("png");
        OIIO::ImageSpec spec(3, 2, 1, OIIO::TypeDesc::UINT8);
        unsigned char grey[6] = {0, 60, 120, 188, 240, 255};
        ASSERT_TRUE(out->open(Path("grey.png"), spec));
        ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, grey));
        out->close();
    }
    {
        auto out = OIIO::ImageOutput::create("png");
        OIIO::ImageSpec spec(2, 1, 4, OIIO::TypeDesc::UINT16);
        // Opaque: OpenImageIO treats memory as premultiplied and would divide by alpha.
        std::uint16_t rgba[8] = {48192, 0, 65535, 65535, 0, 65535, 48192, 65535};
        ASSERT_TRUE(out->open(Path("rgba.png"), spec));
        ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT16, rgba));
        out->close();
    }
    Image grey, rgba;
    std::string error;
    ASSERT_TRUE(ReadImage(Path("grey.png"), grey, &error)) << error;
    ASSERT_EQ(grey.width, 3);
    EXPECT_NEAR(grey.At(0, 1).x, 0.5f, 0.003f);  // 188 decodes to linear 0.5
    EXPECT_EQ(grey.At(0, 1).x, grey.At(0, 1).z);
    ASSERT_TRUE(ReadImage(Path("rgba.png"), rgba, &error)) << error;
    EXPECT_NEAR(rgba.At(0, 0).x, 0.5f, 1e-4f);
    EXPECT_EQ(rgba.At(0, 0).y, 0.0f);
    EXPECT_EQ(rgba.At(1, 0).y, 1.0f);
}

TEST_F(ImageFiles, DamagedPngIsAnErrorNotACrash) {
    std::string error;
    ASSERT_TRUE(WriteImage(Path("whole.png"), Ramp(64, 64), {}, &error)) << error;
    std::string bytes = ReadBytes(Path("whole.png"));
    for (std::size_t keep :
         {std::size_t(8), std::size_t(40), bytes.size() / 2, bytes.size() - 13}) {
        std::ofstream(Path("cut.png"), std::ios::binary) << bytes.substr(0, keep);
        Image image;
        EXPECT_FALSE(ReadImage(Path("cut.png"), image, &error)) << keep;
    }
    std::string flipped = bytes;
    flipped[bytes.size() / 2] ^= 0x55;  // inside the image data: the CRC catches it
    std::ofstream(Path("flip.png"), std::ios::binary) << flipped;
    Image image;
    EXPECT_FALSE(ReadImage(Path("flip.png"), image, &error));
}

TEST_F(ImageFiles, ReadingAMissingFileFails) {
    Image image;
    std::string error;
    EXPECT_FALSE(ReadImage(Path("absent.png"), image, &error));
    EXPECT_FALSE(error.empty());
}

TEST_F(ImageFiles, InconsistentImageIsRefused) {
    Image bad;
    bad.width = 3;
    bad.height = 3;
    bad.pixels.resize(4);
    std::string error;
    EXPECT_FALSE(WriteImage(Path("bad.png"), bad, {}, &error));
    EXPECT_EQ(StrayFiles(), 0u);
}

}  // namespace
}  // namespace snell::render
