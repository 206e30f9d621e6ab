// Golden tests for the language: each case is tests/lang/NAME.scene, run as
//   snell <command> NAME.scene      (in tests/lang, so diagnostics show relative paths)
// where <command> comes from a first line `// test: dump-scene --json` (default: dump-scene).
// NAME.out holds the expected stdout, NAME.err the expected stderr (full diagnostic text,
// underline included). A case with .err expects exit code 1 unless `// exit: N` says otherwise.

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

namespace fs = std::filesystem;

namespace {

std::string ReadFile(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

void WriteFile(const fs::path& p, const std::string& text) {
    std::ofstream out(p, std::ios::binary);
    out << text;
}

std::vector<std::string> Cases() {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(SNELL_LANG_DIR)) {
        if (entry.path().extension() == ".scene") names.push_back(entry.path().stem().string());
    }
    std::sort(names.begin(), names.end());
    return names;
}

// A line "// key: value" among the first lines of the scene.
std::string Header(const std::string& text, const std::string& key, const std::string& def) {
    std::istringstream in(text);
    std::string line;
    for (int i = 0; i < 5 && std::getline(in, line); ++i) {
        std::string prefix = "// " + key + ":";
        if (line.rfind(prefix, 0) == 0) {
            std::string v = line.substr(prefix.size());
            v.erase(0, v.find_first_not_of(' '));
            while (!v.empty() && (v.back() == '\r' || v.back() == ' ')) v.pop_back();
            return v;
        }
    }
    return def;
}

std::string CaseName(const ::testing::TestParamInfo<std::string>& param) {
    std::string n = param.param;
    for (char& c : n)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return n;
}

class Golden : public ::testing::TestWithParam<std::string> {};

TEST_P(Golden, MatchesExpectedOutput) {
    const std::string name = GetParam();
    const fs::path dir = SNELL_LANG_DIR;
    const std::string scene = ReadFile(dir / (name + ".scene"));
    const std::string command = Header(scene, "test", "dump-scene");
    const bool update = std::getenv("SNELL_UPDATE_GOLDEN") != nullptr;
    const bool hasErr = fs::exists(dir / (name + ".err"));
    const bool hasOut = fs::exists(dir / (name + ".out"));
    ASSERT_TRUE(update || hasErr || hasOut) << "case " << name << " has neither .out nor .err";
    const int expectedExit = std::stoi(Header(scene, "exit", hasErr && !hasOut ? "1" : "0"));

    const fs::path tmp = fs::temp_directory_path() / ("snell-golden-" + name);
    const std::string outFile = tmp.string() + ".stdout", errFile = tmp.string() + ".stderr";
    const std::string cmd = "cd '" + dir.string() + "' && '" SNELL_BINARY "' " + command + " '" +
                            name + ".scene' > '" + outFile + "' 2> '" + errFile + "'";
    int status = std::system(cmd.c_str());
    int exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::string out = ReadFile(outFile), err = ReadFile(errFile);
    fs::remove(outFile);
    fs::remove(errFile);

    if (update) {
        // Keep exactly the streams that have text (stdout also when nothing was printed at all).
        const bool writeOut = !out.empty() || err.empty();
        if (writeOut) {
            WriteFile(dir / (name + ".out"), out);
        } else if (hasOut) {
            fs::remove(dir / (name + ".out"));
        }
        if (!err.empty()) {
            WriteFile(dir / (name + ".err"), err);
        } else if (hasErr) {
            fs::remove(dir / (name + ".err"));
        }
        return;
    }
    EXPECT_EQ(exitCode, expectedExit) << "stderr:\n" << err;
    if (hasOut) {
        EXPECT_EQ(out, ReadFile(dir / (name + ".out"))) << "stdout of " << name;
    }
    if (hasErr) {
        EXPECT_EQ(err, ReadFile(dir / (name + ".err"))) << "stderr of " << name;
    } else {
        EXPECT_EQ(err, "") << "unexpected diagnostics for " << name;
    }
}

// The #debug output of every `check` case that succeeds must be exactly what POV-Ray 3.7
// prints for the same file: the golden files are checked against the reference, not only
// against snell's own earlier output. Cases using snell extensions say `// povray: skip`.
class PovrayDebug : public ::testing::TestWithParam<std::string> {};

TEST_P(PovrayDebug, MatchesPovray) {
    const std::string name = GetParam();
    const fs::path dir = SNELL_LANG_DIR;
    const std::string scene = ReadFile(dir / (name + ".scene"));
    const std::string command = Header(scene, "test", "dump-scene");
    // --declare N=V becomes POV-Ray's Declare=N=V.
    std::string povArgs;
    std::istringstream words(command.substr(5));
    // -L DIR becomes +L with the folder made absolute (POV-Ray runs in a private folder).
    for (std::string w; words >> w;) {
        if (w == "-L" && words >> w) {
            povArgs += "'+L" + (dir / w).string() + "' ";
            continue;
        }
        povArgs += w == "--declare" ? " Declare=" : w + " ";
    }
    // POV-Ray's console interleaves the debug stream with its own messages asynchronously
    // (under load the #debug lines can be missing from the log), so read the stream from the
    // file +GD writes. POV-Ray only writes stream files next to the image, so both go into a
    // private folder.
    const fs::path tmp = fs::temp_directory_path() /
                         ("snell-povdebug-" + name + "-" + std::to_string(::getpid()));
    fs::create_directories(tmp);
    const std::string cmd = "cd '" + tmp.string() + "' && HOME='" + tmp.string() +
                            "' povray '+I" + (dir / (name + ".scene")).string() +
                            "' +W1 +H1 -D -V +Oout.png +GDdebug.txt '+L" + dir.string() + "' '+L" +
                            SNELL_LANG_DIR "/../../stdlib' " + povArgs + " > povray.log 2>&1";
    const int status = std::system(cmd.c_str());
    const std::string log = ReadFile(tmp / "povray.log");
    const std::string povray = fs::exists(tmp / "debug.txt") ? ReadFile(tmp / "debug.txt") : "";
    fs::remove_all(tmp);
    ASSERT_EQ(status, 0) << "povray failed on " << name << ":\n" << log;
    std::string expected = ReadFile(dir / (name + ".out"));
    expected = expected.substr(0, expected.find(name + ".scene: ok\n"));
    EXPECT_EQ(povray, expected) << "POV-Ray's #debug output differs for " << name;
}

// Successful `check` cases that are plain POV-Ray (no `// povray: skip`).
std::vector<std::string> PovrayCases() {
    std::vector<std::string> names;
    const fs::path dir = SNELL_LANG_DIR;
    for (const std::string& name : Cases()) {
        const std::string scene = ReadFile(dir / (name + ".scene"));
        if (Header(scene, "test", "dump-scene").rfind("check", 0) == 0 &&
            Header(scene, "povray", "") != "skip" && !fs::exists(dir / (name + ".err")))
            names.push_back(name);
    }
    return names;
}

INSTANTIATE_TEST_SUITE_P(Lang, PovrayDebug, ::testing::ValuesIn(PovrayCases()),
CaseName);

INSTANTIATE_TEST_SUITE_P(Lang, Golden, ::testing::ValuesIn(Cases()),
CaseName);

}  // namespace
