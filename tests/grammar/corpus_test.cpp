// Real files: everything snell ships (stdlib includes, examples) must parse without a
// diagnostic, so a grammar change that breaks them fails here rather than in a render test.

#include "grammar_test_util.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

namespace snell::grammar::testing {
namespace {

std::vector<std::filesystem::path> SceneFiles() {
    std::vector<std::filesystem::path> files;
    for (const char* dir : {"stdlib", "examples"}) {
        std::error_code error;
        std::filesystem::path root = std::filesystem::path(SNELL_SOURCE_DIR) / dir;
        for (const auto& entry : std::filesystem::directory_iterator(root, error)) {
            std::string ext = entry.path().extension().string();
            if (ext == ".inc" || ext == ".pov" || ext == ".scene") files.push_back(entry.path());
        }
    }
    std::sort(files.begin(), files.end());
    return files;
}

TEST(Corpus, ShippedScenesAndIncludesParseCleanly) {
    std::vector<std::filesystem::path> files = SceneFiles();
    EXPECT_GE(files.size(), 5u) << "expected snell's stdlib and examples under " SNELL_SOURCE_DIR;
    for (const auto& path : files) {
        std::ifstream in(path, std::ios::binary);
        std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        Parsed p(text);
        EXPECT_EQ(p.FullText(), "") << path;
        EXPECT_FALSE(p.file->items.empty()) << path;
    }
}

}  // namespace
}  // namespace snell::grammar::testing
