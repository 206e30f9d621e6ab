// The interval extension is sound: for random boxes and random points inside them, every
// operation's point value lies in its interval value. Also the noise Lipschitz bound.
#include "function/interval.h"

#include "function/noise.h"
#include "function/program.h"

#include <gtest/gtest.h>

#include <functional>
#include <random>

namespace snell::fn {
namespace {

struct Case {
    const char* name;
    std::function<double(double, double)> point;
    std::function<Interval(Interval, Interval)> interval;
};

TEST(Interval, EveryOperationEnclosesItsPointValues) {
    const Case cases[] = {
        {"add", [](double a, double b) { return a + b; },
         [](Interval a, Interval b) { return a + b; }},
        {"sub", [](double a, double b) { return a - b; },
         [](Interval a, Interval b) { return a - b; }},
        {"mul", [](double a, double b) { return a * b; },
         [](Interval a, Interval b) { return a * b; }},
        {"div", [](double a, double b) { return a / b; },
         [](Interval a, Interval b) { return a / b; }},
        {"sqr", [](double a, double) { return a * a; },
         [](Interval a, Interval) { return Sqr(a); }},
        {"sqrt", [](double a, double) { return std::sqrt(std::abs(a)); },
         [](Interval a, Interval) { return Sqrt(Abs(a)); }},
        {"exp", [](double a, double) { return std::exp(a); },
         [](Interval a, Interval) { return Exp(a); }},
        {"log", [](double a, double) { return std::log(std::abs(a) + 1e-3); },
         [](Interval a, Interval) { return Log(Abs(a) + Interval(1e-3)); }},
        {"pow", [](double a, double b) { return std::pow(std::abs(a), b); },
         [](Interval a, Interval b) { return Pow(Abs(a), b); }},
        {"pow3", [](double a, double) { return std::pow(a, 3); },
         [](Interval a, Interval) { return PowInt(a, 3); }},
        {"pow4", [](double a, double) { return std::pow(a, 4); },
         [](Interval a, Interval) { return PowInt(a, 4); }},
        {"sin", [](double a, double b) { return std::sin(a * b); },
         [](Interval a, Interval b) { return Sin(a * b); }},
        {"cos", [](double a, double b) { return std::cos(a * b); },
         [](Interval a, Interval b) { return Cos(a * b); }},
        {"tan", [](double a, double) { return std::tan(a); },
         [](Interval a, Interval) { return Tan(a); }},
        {"atan2", [](double a, double b) { return std::atan2(a, b); },
         [](Interval a, Interval b) { return Atan2(a, b); }},
        {"asin", [](double a, double) { return std::asin(std::tanh(a)); },
         [](Interval a, Interval) {
             return Asin(Increasing(a, [](double v) { return std::tanh(v); }));
         }},
        {"acos", [](double a, double) { return std::acos(std::tanh(a)); },
         [](Interval a, Interval) {
             return Acos(Increasing(a, [](double v) { return std::tanh(v); }));
         }},
        {"mod", [](double a, double b) { return std::fmod(a, b); },
         [](Interval a, Interval b) { return Mod(a, b); }},
        {"min", [](double a, double b) { return std::min(a, b); },
         [](Interval a, Interval b) { return Min(a, b); }},
        {"max", [](double a, double b) { return std::max(a, b); },
         [](Interval a, Interval b) { return Max(a, b); }},
        {"floor", [](double a, double) { return std::floor(a); },
         [](Interval a, Interval) { return Floor(a); }},
    };
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> centre(-10, 10), logWidth(-12, 1), t(0, 1);
    for (const Case& c : cases) {
        int checked = 0;
        for (int i = 0; i < 20000; ++i) {
            double ca = centre(rng), cb = centre(rng);
            double wa = std::pow(10, logWidth(rng)), wb = i % 3 ? std::pow(10, logWidth(rng)) : 0;
            Interval a(ca - wa, ca + wa), b(cb - wb, cb + wb);
            Interval r = c.interval(a, b);
            for (int k = 0; k < 4; ++k) {
                double pa = a.lo + t(rng) * (a.hi - a.lo), pb = b.lo + t(rng) * (b.hi - b.lo);
                if (k == 1) pa = a.lo, pb = b.hi;
                double v = c.point(pa, pb);
                if (std::isnan(v)) continue;
                ++checked;
                ASSERT_TRUE(r.Contains(v))
                    << c.name << " at " << pa << ", " << pb << " = " << v << " not in [" << r.lo
                    << ", " << r.hi << "] of [" << a.lo << ", " << a.hi << "] x [" << b.lo << ", "
                    << b.hi << "]";
            }
        }
        EXPECT_GT(checked, 1000) << c.name;
    }
}

TEST(Interval, NoiseEnclosureHoldsOnSmallBoxes) {
    // f_noise3d (internal 76) over boxes: the Lipschitz enclosure contains sampled values.
    const InternalFunction* f = FindInternal(76);
    ASSERT_NE(f, nullptr);
    ASSERT_NE(f->evalInterval, nullptr);
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-30, 30), t(0, 1), w(0, 0.05);
    for (int i = 0; i < 20000; ++i) {
        Interval box[3];
        for (Interval& b : box) {
            double c = u(rng), h = w(rng);
            b = {c - h, c + h};
        }
        Interval r = f->evalInterval(box);
        double p[3];
        for (int k = 0; k < 3; ++k) p[k] = box[k].lo + t(rng) * box[k].Width();
        double v = f->eval(p);
        ASSERT_TRUE(r.Contains(v)) << v << " not in [" << r.lo << ", " << r.hi << "]";
        EXPECT_LE(r.Width(), 1.0);
    }
}

}  // namespace
}  // namespace snell::fn
