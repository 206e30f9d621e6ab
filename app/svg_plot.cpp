#include "app/svg_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

namespace snell::app {

namespace {

bool Plottable(const PlotPoint& p) {
    return std::isfinite(p.x) && std::isfinite(p.y) && p.x > 0 && p.y > 0;
}

std::string Escape(const std::string& text) {
    std::string out;
    for (char c : text) {
        switch (c) {
            case '&':
                out += "&amp;";
                break;
            case '<':
                out += "&lt;";
                break;
            case '>':
                out += "&gt;";
                break;
            case '"':
                out += "&quot;";
                break;
            default:
                out += c;
        }
    }
    return out;
}

std::string Num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f", v);
    return buf;
}

/// A log axis mapping [lo, hi] (whole decades or a padded range) to pixels [p0, p1].
struct LogAxis {
    double lo = 1, hi = 10;
    double p0 = 0, p1 = 1;

    double Map(double v) const {
        double t = (std::log10(v) - std::log10(lo)) / (std::log10(hi) - std::log10(lo));
        return p0 + t * (p1 - p0);
    }
};

/// Range of the data padded by a tenth of its log span (a decade at least), so markers never
/// sit on the frame.
void FitRange(double minV, double maxV, LogAxis& axis) {
    double a = std::log10(minV), b = std::log10(maxV);
    double span = std::max(b - a, 1.0);
    double mid = 0.5 * (a + b);
    a = std::min(a, mid - 0.5 * span) - 0.08 * span;
    b = std::max(b, mid + 0.5 * span) + 0.08 * span;
    axis.lo = std::pow(10.0, a);
    axis.hi = std::pow(10.0, b);
}

std::string TickLabel(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

struct Tick {
    double value;
    bool major;  ///< a decade
    bool label;  ///< written out
};

/// Ticks at 1..9 x 10^k inside the axis; decades are labelled, and 2 and 5 too when the axis
/// spans less than three decades (else a short axis would carry one label or none).
std::vector<Tick> Ticks(const LogAxis& axis) {
    std::vector<Tick> ticks;
    int k0 = static_cast<int>(std::floor(std::log10(axis.lo)));
    int k1 = static_cast<int>(std::ceil(std::log10(axis.hi)));
    bool dense = std::log10(axis.hi / axis.lo) < 3.0;
    for (int k = k0; k <= k1; ++k) {
        for (int m = 1; m <= 9; ++m) {
            double v = m * std::pow(10.0, k);
            if (v < axis.lo * (1 - 1e-9) || v > axis.hi * (1 + 1e-9)) continue;
            ticks.push_back({v, m == 1, m == 1 || (dense && (m == 2 || m == 5))});
        }
    }
    return ticks;
}

const char* kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd",
                          "#ff7f0e", "#8c564b", "#e377c2", "#17becf"};

/// Marker `shape` (cycled per series) centred at (x, y).
std::string Marker(int shape, double x, double y, const char* colour) {
    const double r = 5.0;
    std::string fill =
        std::string(" fill=\"") + colour + "\" stroke=\"black\" stroke-width=\"0.6\"";
    switch (shape % 5) {
        case 0:
            return "<circle cx=\"" + Num(x) + "\" cy=\"" + Num(y) + "\" r=\"" + Num(r) + "\"" +
                   fill + "/>";
        case 1:
            return "<rect x=\"" + Num(x - r) + "\" y=\"" + Num(y - r) + "\" width=\"" + Num(2 * r) +
                   "\" height=\"" + Num(2 * r) + "\"" + fill + "/>";
        case 2:
            return "<polygon points=\"" + Num(x) + "," + Num(y - 1.2 * r) + " " + Num(x - 1.1 * r) +
                   "," + Num(y + 0.8 * r) + " " + Num(x + 1.1 * r) + "," + Num(y + 0.8 * r) + "\"" +
                   fill + "/>";
        case 3:
            return "<polygon points=\"" + Num(x) + "," + Num(y - 1.3 * r) + " " + Num(x + 1.3 * r) +
                   "," + Num(y) + " " + Num(x) + "," + Num(y + 1.3 * r) + " " + Num(x - 1.3 * r) +
                   "," + Num(y) + "\"" + fill + "/>";
        default:
            return "<polygon points=\"" + Num(x - r) + "," + Num(y + r) + " " + Num(x + r) + "," +
                   Num(y + r) + " " + Num(x + r) + "," + Num(y - r) + " " + Num(x - r) + "," +
                   Num(y - r) + "\" transform=\"rotate(45 " + Num(x) + " " + Num(y) + ")\"" + fill +
                   "/>";
    }
}

}  // namespace

std::vector<std::size_t> ParetoFront(const std::vector<PlotPoint>& points) {
    std::vector<std::size_t> order;
    for (std::size_t i = 0; i < points.size(); ++i)
        if (Plottable(points[i])) order.push_back(i);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        if (points[a].x != points[b].x) return points[a].x < points[b].x;
        return points[a].y < points[b].y;
    });
    // Sweeping by increasing x, a point is on the front when its y beats every point before.
    std::vector<std::size_t> front;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i : order) {
        if (points[i].y < best) {
            front.push_back(i);
            best = points[i].y;
        }
    }
    return front;
}

std::string RenderSvg(const LogLogPlot& plot, int width, int height) {
    const double left = 84, right = 250, top = plot.subtitle.empty() ? 44 : 62, bottom = 62;
    double minX = std::numeric_limits<double>::infinity(), maxX = 0;
    double minY = minX, maxY = 0;
    for (const PlotSeries& s : plot.series) {
        for (const PlotPoint& p : s.points) {
            if (!Plottable(p)) continue;
            minX = std::min(minX, p.x), maxX = std::max(maxX, p.x);
            minY = std::min(minY, p.y), maxY = std::max(maxY, p.y);
        }
    }
    if (!(maxX > 0)) minX = 1, maxX = 10, minY = 1, maxY = 10;  // nothing to plot: empty axes
    LogAxis xAxis, yAxis;
    FitRange(minX, maxX, xAxis);
    FitRange(minY, maxY, yAxis);
    xAxis.p0 = left, xAxis.p1 = width - right;
    yAxis.p0 = height - bottom, yAxis.p1 = top;  // y grows downwards in SVG

    std::string svg;
    svg += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(width) +
           "\" height=\"" + std::to_string(height) + "\" viewBox=\"0 0 " + std::to_string(width) +
           " " + std::to_string(height) + "\" font-family=\"sans-serif\" font-size=\"12\">\n";
    svg += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    svg += "<text x=\"" + Num(left) + "\" y=\"22\" font-size=\"16\" font-weight=\"bold\">" +
           Escape(plot.title) + "</text>\n";
    if (!plot.subtitle.empty())
        svg += "<text x=\"" + Num(left) + "\" y=\"42\" font-size=\"12\" fill=\"#444\">" +
               Escape(plot.subtitle) + "</text>\n";

    // Frame, grid and ticks.
    svg += "<g class=\"axes\" stroke=\"black\" fill=\"none\">\n";
    svg += "<rect x=\"" + Num(xAxis.p0) + "\" y=\"" + Num(yAxis.p1) + "\" width=\"" +
           Num(xAxis.p1 - xAxis.p0) + "\" height=\"" + Num(yAxis.p0 - yAxis.p1) + "\"/>\n";
    for (const Tick& t : Ticks(xAxis)) {
        double x = xAxis.Map(t.value);
        if (t.major)
            svg += "<line x1=\"" + Num(x) + "\" y1=\"" + Num(yAxis.p1) + "\" x2=\"" + Num(x) +
                   "\" y2=\"" + Num(yAxis.p0) + "\" stroke=\"#ddd\"/>\n";
        svg += "<line x1=\"" + Num(x) + "\" y1=\"" + Num(yAxis.p0) + "\" x2=\"" + Num(x) +
               "\" y2=\"" + Num(yAxis.p0 - (t.major ? 8 : 4)) + "\"/>\n";
        if (t.label)
            svg += "<text x=\"" + Num(x) + "\" y=\"" + Num(yAxis.p0 + 18) +
                   "\" text-anchor=\"middle\" stroke=\"none\" fill=\"black\">" +
                   TickLabel(t.value) + "</text>\n";
    }
    for (const Tick& t : Ticks(yAxis)) {
        double y = yAxis.Map(t.value);
        if (t.major)
            svg += "<line x1=\"" + Num(xAxis.p0) + "\" y1=\"" + Num(y) + "\" x2=\"" +
                   Num(xAxis.p1) + "\" y2=\"" + Num(y) + "\" stroke=\"#ddd\"/>\n";
        svg += "<line x1=\"" + Num(xAxis.p0) + "\" y1=\"" + Num(y) + "\" x2=\"" +
               Num(xAxis.p0 + (t.major ? 8 : 4)) + "\" y2=\"" + Num(y) + "\"/>\n";
        if (t.label)
            svg += "<text x=\"" + Num(xAxis.p0 - 6) + "\" y=\"" + Num(y + 4) +
                   "\" text-anchor=\"end\" stroke=\"none\" fill=\"black\">" + TickLabel(t.value) +
                   "</text>\n";
    }
    svg += "</g>\n";
    svg += "<text x=\"" + Num(0.5 * (xAxis.p0 + xAxis.p1)) + "\" y=\"" + Num(height - 18.0) +
           "\" text-anchor=\"middle\" font-size=\"13\">" + Escape(plot.xLabel) + "</text>\n";
    double yMid = 0.5 * (yAxis.p0 + yAxis.p1);
    svg += "<text x=\"22\" y=\"" + Num(yMid) + "\" text-anchor=\"middle\" font-size=\"13\" " +
           "transform=\"rotate(-90 22 " + Num(yMid) + ")\">" + Escape(plot.yLabel) + "</text>\n";

    // The Pareto front under the curves, so the markers stay readable.
    std::vector<PlotPoint> front;
    for (const PlotPoint& p : plot.paretoFront)
        if (Plottable(p)) front.push_back(p);
    std::sort(front.begin(), front.end(),
              [](const PlotPoint& a, const PlotPoint& b) { return a.x < b.x; });
    if (!front.empty()) {
        svg +=
            "<polyline class=\"pareto\" fill=\"none\" stroke=\"black\" stroke-width=\"1.5\" "
            "stroke-dasharray=\"7 4\" points=\"";
        for (const PlotPoint& p : front)
            svg += Num(xAxis.Map(p.x)) + "," + Num(yAxis.Map(p.y)) + " ";
        svg += "\"/>\n";
        for (const PlotPoint& p : front)
            svg += "<circle class=\"pareto\" cx=\"" + Num(xAxis.Map(p.x)) + "\" cy=\"" +
                   Num(yAxis.Map(p.y)) +
                   "\" r=\"9\" fill=\"none\" stroke=\"black\" "
                   "stroke-dasharray=\"2 2\"/>\n";
    }

    const int colourCount = static_cast<int>(sizeof kColours / sizeof kColours[0]);
    for (std::size_t si = 0; si < plot.series.size(); ++si) {
        const PlotSeries& s = plot.series[si];
        const char* colour = kColours[si % colourCount];
        svg += "<g class=\"series\">\n<title>" + Escape(s.name) + "</title>\n";
        std::string line;
        for (const PlotPoint& p : s.points)
            if (Plottable(p)) line += Num(xAxis.Map(p.x)) + "," + Num(yAxis.Map(p.y)) + " ";
        svg += std::string("<polyline fill=\"none\" stroke=\"") + colour +
               "\" stroke-width=\"2\" points=\"" + line + "\"/>\n";
        for (const PlotPoint& p : s.points) {
            if (!Plottable(p)) continue;
            double x = xAxis.Map(p.x), y = yAxis.Map(p.y);
            svg += Marker(static_cast<int>(si), x, y, colour) + "\n";
            if (!p.label.empty())
                svg += "<text x=\"" + Num(x + 8) + "\" y=\"" + Num(y - 7) +
                       "\" font-size=\"10\" fill=\"" + colour + "\">" + Escape(p.label) +
                       "</text>\n";
        }
        svg += "</g>\n";
    }

    // Legend, right of the plot area.
    double lx = xAxis.p1 + 16, ly = yAxis.p1 + 10;
    svg += "<g class=\"legend\">\n";
    for (std::size_t si = 0; si < plot.series.size(); ++si) {
        const char* colour = kColours[si % colourCount];
        double y = ly + 22.0 * static_cast<double>(si);
        svg += std::string("<line x1=\"") + Num(lx) + "\" y1=\"" + Num(y) + "\" x2=\"" +
               Num(lx + 28) + "\" y2=\"" + Num(y) + "\" stroke=\"" + colour +
               "\" stroke-width=\"2\"/>\n";
        svg += Marker(static_cast<int>(si), lx + 14, y, colour) + "\n";
        svg += "<text x=\"" + Num(lx + 36) + "\" y=\"" + Num(y + 4) + "\">" +
               Escape(plot.series[si].name) + "</text>\n";
    }
    if (!front.empty()) {
        double y = ly + 22.0 * static_cast<double>(plot.series.size());
        svg += "<line class=\"pareto\" x1=\"" + Num(lx) + "\" y1=\"" + Num(y) + "\" x2=\"" +
               Num(lx + 28) + "\" y2=\"" + Num(y) +
               "\" stroke=\"black\" stroke-width=\"1.5\" stroke-dasharray=\"7 4\"/>\n";
        svg += "<text x=\"" + Num(lx + 36) + "\" y=\"" + Num(y + 4) + "\">Pareto front</text>\n";
    }
    svg += "</g>\n</svg>\n";
    return svg;
}

}  // namespace snell::app
