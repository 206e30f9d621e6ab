#pragma once

#include <cstddef>
#include <string>
#include <vector>

/// A small SVG writer for log-log scatter plots with curves (error against time in
/// `snell converge`). Text only: no library, the output opens in any browser.
namespace snell::app {

struct PlotPoint {
    double x = 0.0;
    double y = 0.0;
    std::string label;  ///< drawn next to the marker; may be empty
};

/// One curve: markers joined by a line in the order given.
struct PlotSeries {
    std::string name;  ///< legend entry
    std::vector<PlotPoint> points;
};

struct LogLogPlot {
    std::string title;
    std::string subtitle;  ///< a second, smaller title line (e.g. how the reference was made)
    std::string xLabel;
    std::string yLabel;
    std::vector<PlotSeries> series;
    /// Non-dominated points, drawn as a dashed line (sorted by x), legend "Pareto front".
    std::vector<PlotPoint> paretoFront;
};

/// Indices into `points` of those not dominated by another (smaller or equal in x and y, and
/// smaller in one), sorted by increasing x: the Pareto front when both are to be minimised.
/// Points with a non-positive or non-finite coordinate are ignored.
std::vector<std::size_t> ParetoFront(const std::vector<PlotPoint>& points);

/// The plot as a standalone SVG document of `width` x `height` user units. Points with a
/// non-positive or non-finite coordinate cannot sit on log axes and are left out.
std::string RenderSvg(const LogLogPlot& plot, int width = 960, int height = 640);

}  // namespace snell::app
