// Every example scene and stdlib include file is exercised by the suite: the list is read
// from the folders at test time, so a new example is tested without a CMake edit.

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace fs = std::filesystem;

namespace {

std::vector<std::string> Files(const std::string& dir, std::vector<std::string> exts) {
    std::vector<std::string> names;
    fs::path root = fs::path(SNELL_SOURCE_DIR) / dir;
    if (!fs::is_directory(root)) return names;
    for (const auto& e : fs::directory_iterator(root)) {
        std::string ext = e.path().extension().string();
        if (std::find(exts.begin(), exts.end(), ext) != exts.end())
            names.push_back(e.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
}

struct Result {
    int exitCode;
    std::string out, err;
};

Result Snell(const std::string& args) {
    fs::path tmp = fs::temp_directory_path() / ("snell-examples-" + std::to_string(::getpid()));
    std::string cmd = "cd '" SNELL_SOURCE_DIR "' && '" SNELL_BINARY "' " + args + " > '" +
                      tmp.string() + ".o' 2> '" + tmp.string() + ".e'";
    int status = std::system(cmd.c_str());
    auto read = [](const std::string& p) {
        std::ifstream in(p);
        std::ostringstream s;
        s << in.rdbuf();
        return s.str();
    };
    Result r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, read(tmp.string() + ".o"),
          read(tmp.string() + ".e")};
    fs::remove(tmp.string() + ".o");
    fs::remove(tmp.string() + ".e");
    return r;
}

std::string Name(const ::testing::TestParamInfo<std::string>& info) {
    std::string n = info.param;
    for (char& c : n)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return n;
}

class Example : public ::testing::TestWithParam<std::string> {};

TEST_P(Example, ChecksWithoutDiagnostics) {
    Result r = Snell("check examples/" + GetParam());
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.err, "");
}

TEST_P(Example, RendersSmallWithFinitePixels) {
    fs::path out = fs::temp_directory_path() / ("snell-example-" + GetParam() + ".exr");
    Result r = Snell("render examples/" + GetParam() + " -w 40 -h 30 --threads 2 --stats=json -o '" +
                  out.string() + "'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(fs::exists(out));
    // The statistics must report no replaced non-finite samples.
    EXPECT_NE(r.out.find("\"nan_samples\": 0"), std::string::npos) << r.out;
    fs::remove(out);
}

INSTANTIATE_TEST_SUITE_P(Examples, Example,
                         ::testing::ValuesIn(Files("examples", {".pov", ".scene"})), Name);

class StdlibFile : public ::testing::TestWithParam<std::string> {};

TEST_P(StdlibFile, IncludesCleanly) {
    fs::path scene = fs::temp_directory_path() / ("snell-stdlib-" + GetParam() + ".pov");
    {
        std::ofstream s(scene);
        s << "#include \"" << GetParam() << "\"\n";
    }
    Result r = Snell("check '" + scene.string() + "'");
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.err, "");
    fs::remove(scene);
}

INSTANTIATE_TEST_SUITE_P(Stdlib, StdlibFile, ::testing::ValuesIn(Files("stdlib", {".inc"})),
                         Name);

}  // namespace
