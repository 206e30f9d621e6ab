// `snell converge`: the Pareto front and SVG writer on their own, then a small end-to-end run
// of the built binary whose CSV must parse, hold the expected rows and show error falling
// with the sample count.

#include "app/svg_plot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

#ifndef SNELL_BINARY
#error "SNELL_BINARY must name the snell executable"
#endif
#ifndef SNELL_TEST_DATA
#error "SNELL_TEST_DATA must name tests/app/data"
#endif

namespace snell::app {
namespace {

namespace fs = std::filesystem;

std::string Slurp(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

/// Runs snell with `args`, stdout and stderr into files in `dir`; returns the exit status.
int RunSnell(const std::vector<std::string>& args, const fs::path& dir, std::string* out,
             std::string* err) {
    fs::path outPath = dir / "stdout.txt", errPath = dir / "stderr.txt";
    pid_t pid = fork();
    if (pid == 0) {
        int o = open(outPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        int e = open(errPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (o < 0 || e < 0) _exit(127);
        dup2(o, 1);
        dup2(e, 2);
        std::string binary = SNELL_BINARY;
        std::vector<std::string> copy = args;
        std::vector<char*> argv{binary.data()};
        for (std::string& a : copy) argv.push_back(a.data());
        argv.push_back(nullptr);
        execv(binary.c_str(), argv.data());
        _exit(127);
    }
    int status = 0;
    waitpid(pid, &status, 0);
    *out = Slurp(outPath);
    *err = Slurp(errPath);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// Checks that every element opened is closed in order (no attributes with '<' or '>' in
/// them, which is how RenderSvg escapes): enough to catch a broken writer.
bool TagsBalanced(const std::string& xml, std::string* problem) {
    std::vector<std::string> stack;
    std::size_t pos = 0;
    while ((pos = xml.find('<', pos)) != std::string::npos) {
        std::size_t end = xml.find('>', pos);
        if (end == std::string::npos) {
            *problem = "unterminated tag";
            return false;
        }
        std::string tag = xml.substr(pos + 1, end - pos - 1);
        pos = end + 1;
        if (tag.empty()) continue;
        if (tag[0] == '/') {
            std::string name = tag.substr(1);
            if (stack.empty() || stack.back() != name) {
                *problem = "unexpected </" + name + ">";
                return false;
            }
            stack.pop_back();
        } else if (tag.back() != '/' && tag[0] != '?' && tag[0] != '!') {
            stack.push_back(tag.substr(0, tag.find_first_of(" \n\t")));
        }
    }
    if (!stack.empty()) *problem = "<" + stack.back() + "> not closed";
    return stack.empty();
}

TEST(ParetoFront, KeepsOnlyNonDominatedPointsSortedByX) {
    std::vector<PlotPoint> points{
        {1.0, 10.0, "a"},  // front: fastest
        {2.0, 12.0, "b"},  // dominated by a
        {3.0, 5.0, "c"},   // front
        {3.0, 6.0, "d"},   // dominated by c (same time, more error)
        {8.0, 5.0, "e"},   // dominated by c (same error, slower)
        {9.0, 1.0, "f"},   // front: lowest error
        {0.0, 0.5, "g"},   // not plottable on log axes: ignored
    };
    std::vector<std::size_t> front = ParetoFront(points);
    ASSERT_EQ(front.size(), 3u);
    EXPECT_EQ(points[front[0]].label, "a");
    EXPECT_EQ(points[front[1]].label, "c");
    EXPECT_EQ(points[front[2]].label, "f");
}

TEST(SvgPlot, WellFormedWithLegendParetoAndLogTicks) {
    LogLogPlot plot;
    plot.title = "error <against> time & more";  // must be escaped
    plot.xLabel = "seconds";
    plot.yLabel = "RMSE";
    plot.series.push_back({"stratified", {{0.01, 0.1, "1 spp"}, {0.16, 0.02, "16 spp"}}});
    plot.series.push_back({"filtered", {{0.012, 0.03, "1 spp"}, {-1.0, 0.01, "bad"}}});
    plot.paretoFront = {{0.01, 0.1, ""}, {0.012, 0.03, ""}, {0.16, 0.02, ""}};
    std::string svg = RenderSvg(plot);
    EXPECT_EQ(svg.rfind("<svg", 0), 0u);
    std::string problem;
    EXPECT_TRUE(TagsBalanced(svg, &problem)) << problem;
    EXPECT_NE(svg.find("error &lt;against&gt; time &amp; more"), std::string::npos);
    EXPECT_NE(svg.find("class=\"pareto\""), std::string::npos);
    EXPECT_NE(svg.find(">Pareto front<"), std::string::npos);
    EXPECT_NE(svg.find(">stratified<"), std::string::npos);
    EXPECT_NE(svg.find(">filtered<"), std::string::npos);
    // Decade ticks of both axes are labelled.
    EXPECT_NE(svg.find(">0.01<"), std::string::npos);
    EXPECT_NE(svg.find(">0.1<"), std::string::npos);
    EXPECT_EQ(svg.find(">bad<"), std::string::npos);  // negative time: left out
    EXPECT_EQ(svg.find("nan"), std::string::npos);
    EXPECT_EQ(svg.find("inf"), std::string::npos);
}

struct CsvRow {
    std::map<std::string, std::string> fields;

    double Number(const std::string& key) const {
        auto it = fields.find(key);
        if (it == fields.end()) return NAN;
        return std::stod(it->second);
    }
};

/// '#' lines are comments (they state the reference); the first other line is the header.
std::vector<CsvRow> ParseCsv(const std::string& text, std::vector<std::string>* comments) {
    std::istringstream in(text);
    std::string line;
    std::vector<std::string> header;
    std::vector<CsvRow> rows;
    auto split = [](const std::string& l) {
        std::vector<std::string> cells;
        std::stringstream ss(l);
        std::string cell;
        while (std::getline(ss, cell, ',')) cells.push_back(cell);
        return cells;
    };
    while (std::getline(in, line)) {
        if (line.empty()) continue;
        if (line[0] == '#') {
            comments->push_back(line);
            continue;
        }
        std::vector<std::string> cells = split(line);
        if (header.empty()) {
            header = cells;
            continue;
        }
        EXPECT_EQ(cells.size(), header.size()) << line;
        CsvRow row;
        for (std::size_t i = 0; i < cells.size() && i < header.size(); ++i)
            row.fields[header[i]] = cells[i];
        rows.push_back(row);
    }
    return rows;
}

class ConvergeRun : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        dir = new fs::path(fs::temp_directory_path() /
                           ("snell-converge-test-" + std::to_string(getpid())));
        fs::remove_all(*dir);
        fs::create_directories(*dir);
        status =
            RunSnell({"converge", std::string(SNELL_TEST_DATA) + "/converge.pov", "-o",
                      (*dir / "out").string(), "-w", "48", "-h", "36", "--quick", "--threads", "2"},
                     *dir, &out, &err);
    }
    static void TearDownTestSuite() {
        std::error_code ec;
        if (!::testing::Test::HasFailure()) fs::remove_all(*dir, ec);
        delete dir;
    }

    static fs::path* dir;
    static int status;
    static std::string out, err;
};

fs::path* ConvergeRun::dir = nullptr;
int ConvergeRun::status = -1;
std::string ConvergeRun::out;
std::string ConvergeRun::err;

TEST_F(ConvergeRun, WritesCsvWithExpectedRowsAndMonotoneError) {
    ASSERT_EQ(status, 0) << err;
    std::vector<std::string> comments;
    std::vector<CsvRow> rows = ParseCsv(Slurp(*dir / "out" / "converge.csv"), &comments);
    bool statesReference = false;
    for (const std::string& c : comments)
        statesReference |= c.find("reference: stratified 256 spp (16x16") != std::string::npos &&
                           c.find("texture filter none") != std::string::npos;
    EXPECT_TRUE(statesReference) << "the CSV header must state how the reference was made";

    std::map<std::string, const CsvRow*> byName;
    for (const CsvRow& r : rows) byName[r.fields.at("setting")] = &r;
    const std::vector<std::string> expected{
        "stratified-1-none", "stratified-4-none", "stratified-16-none", "stratified-64-none",
        "single-none",       "adaptive-0.3-none", "single-distance",    "single-differentials"};
    ASSERT_EQ(rows.size(), expected.size());
    for (const std::string& name : expected) {
        ASSERT_TRUE(byName.count(name)) << "missing row " << name;
        const CsvRow& r = *byName[name];
        EXPECT_GT(r.Number("seconds"), 0.0) << name;
        EXPECT_GE(r.Number("runs"), 1.0) << name;
        double rmse = r.Number("rmse");
        EXPECT_TRUE(std::isfinite(rmse) && rmse > 0.0) << name;
        EXPECT_NEAR(r.Number("psnr"), -20.0 * std::log10(rmse), 1e-3) << name;
        double ssim = r.Number("ssim");
        EXPECT_TRUE(ssim > 0.0 && ssim <= 1.0) << name << " ssim " << ssim;
        EXPECT_TRUE(std::isfinite(r.Number("relmse"))) << name;
        EXPECT_EQ(r.fields.at("reference"), "snell");
        EXPECT_TRUE(fs::exists(*dir / "out" / (name + ".png"))) << name;
    }
    EXPECT_EQ(byName["single-differentials"]->fields.at("texture_filter"), "differentials");
    EXPECT_EQ(byName["adaptive-0.3-none"]->fields.at("parameter"), "threshold");

    // Stratified: exactly spp camera rays per pixel, and error falling with every step.
    double previous = INFINITY;
    for (int spp : {1, 4, 16, 64}) {
        const CsvRow& r = *byName["stratified-" + std::to_string(spp) + "-none"];
        EXPECT_EQ(r.Number("camera_rays"), 48.0 * 36.0 * spp);
        double rmse = r.Number("rmse");
        EXPECT_LT(rmse, previous) << spp << " spp";
        previous = rmse;
    }
    // Adaptive AA at 0.3 traces more than one sample where it refines, and fewer than 64.
    double adaptiveSpp = byName["adaptive-0.3-none"]->Number("mean_spp");
    EXPECT_GT(adaptiveSpp, 1.0);
    EXPECT_LT(adaptiveSpp, 64.0);
    EXPECT_TRUE(fs::exists(*dir / "out" / "reference.exr"));
}

TEST_F(ConvergeRun, WritesWellFormedSvgAndTable) {
    ASSERT_EQ(status, 0) << err;
    std::string svg = Slurp(*dir / "out" / "converge.svg");
    ASSERT_EQ(svg.rfind("<svg", 0), 0u);
    std::string problem;
    EXPECT_TRUE(TagsBalanced(svg, &problem)) << problem;
    EXPECT_NE(svg.find("class=\"pareto\""), std::string::npos);
    EXPECT_NE(svg.find("stratified, point-sampled textures"), std::string::npos);
    EXPECT_NE(svg.find("differentials texture filter"), std::string::npos);
    // The table names each setting and states the reference.
    EXPECT_NE(out.find("reference: stratified 256 spp"), std::string::npos) << out;
    EXPECT_NE(out.find("stratified-64-none"), std::string::npos) << out;
    EXPECT_NE(out.find("single-differentials"), std::string::npos) << out;
}

TEST(ConvergeUsage, MissingPovrayIsAnErrorBeforeRendering) {
    fs::path dir = fs::temp_directory_path() / ("snell-converge-usage-" + std::to_string(getpid()));
    fs::create_directories(dir);
    std::string out, err;
    int status = RunSnell({"converge", std::string(SNELL_TEST_DATA) + "/converge.pov", "-o",
                           (dir / "out").string(), "--quick", "--povray=/nonexistent/povray"},
                          dir, &out, &err);
    EXPECT_EQ(status, 1);
    EXPECT_NE(err.find("POV-Ray not found"), std::string::npos) << err;
    EXPECT_FALSE(fs::exists(dir / "out" / "converge.csv"));
    std::error_code ec;
    fs::remove_all(dir, ec);
}

}  // namespace
}  // namespace snell::app
