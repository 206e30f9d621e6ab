// POV-Ray's patterns against values printed by the reference binary (Debian's povray 3.7.0):
// `#debug str(F(x, y, z), 0, 12)` with F = function { pattern { ... } } at the points below.
#include "render/texture/pattern.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace snell::render {
namespace {

using scene::PatternKind;
using scene::WaveType;

constexpr double kPrinted = 1.5e-12;  // the oracle prints 12 decimals

const glm::dvec3 kPoints[8] = {{0.13, 0.27, 0.35},  {1.55, -2.25, 3.125}, {-0.7, 0.01, -5.3},
                               {10.3, 20.7, -30.1}, {0.61, 0.44, 0.05},   {-0.5, 0.55, 0.25},
                               {2.2, -0.3, 0.8},    {-1.37, 1.91, -0.62}};

scene::Pattern P(PatternKind k) {
    scene::Pattern p;
    p.kind = k;
    if (k == PatternKind::Agate) p.param = 1.0;
    return p;
}
scene::Pattern Gradient(glm::dvec3 v) {
    scene::Pattern p = P(PatternKind::Gradient);
    p.vector = v;
    return p;
}
scene::Pattern Turbulent(PatternKind k, glm::dvec3 amount) {
    scene::Pattern p = P(k);
    scene::Warp w;
    w.turbulence = amount;
    p.warps.push_back(w);
    p.classicTurbulence = 0;
    return p;
}
scene::Pattern Octaves(PatternKind k) {
    scene::Pattern p = Turbulent(k, {0.5, 0.2, 0.1});
    p.warps[0].octaves = 3;
    p.warps[0].omega = double(0.7f);
    p.warps[0].lambda = 3.0;
    return p;
}
scene::Pattern Generator(PatternKind k, int g) {
    scene::Pattern p = P(k);
    p.noiseGenerator = g;
    return p;
}
scene::Pattern Wave(WaveType w, double exponent = 1.0) {
    scene::Pattern p = Gradient({1, 0, 0});
    p.wave = w;
    p.waveSet = true;
    p.waveExponent = exponent;
    return p;
}
scene::Pattern SineFrequencyPhase() {
    scene::Pattern p = Wave(WaveType::Sine);
    p.frequency = 2.0;
    p.phase = double(0.1f);  // single precision, as POV-Ray
    return p;
}
scene::Pattern Spiral1(double arms) {
    scene::Pattern p = P(PatternKind::Spiral1);
    p.param = arms;
    return p;
}
scene::Pattern AgateTurb(double s) {
    scene::Pattern p = P(PatternKind::Agate);
    p.param = s;
    return p;
}

struct Case {
    const char* pov;
    scene::Pattern pattern;
    double expected[8];
};

TEST(Pattern, ValuesMatchPovray) {
    const Case cases[] = {
        {"agate",
         P(PatternKind::Agate),
         {0.320651400746, 0.848195079401, 0.934529209573, 0.878503462675, 0.432860938493,
          0.014333852504, 0.502824931729, 0.043869858040}},
        {"granite",
         P(PatternKind::Granite),
         {0.390337247332, 0.438461458739, 0.206034381246, 0.308092661498, 0.451787566157,
          0.307509386130, 0.433591703445, 0.453807479451}},
        {"leopard",
         P(PatternKind::Leopard),
         {0.060723372779, 0.006309784691, 0.004358182159, 0.149811069047, 0.122216919098,
          0.009387391094, 0.168190837671, 0.042425465903}},
        {"onion",
         P(PatternKind::Onion),
         {0.460760241340, 0.150978800235, 0.346035914582, 0.955105058477, 0.753790421802,
          0.784219357068, 0.360084744241, 0.430925749586}},
        {"radial",
         P(PatternKind::Radial),
         {0.806601208927, 0.823281698575, 0.270899501218, 0.197516189833, 0.986983611557,
          0.573791808825, 0.944491370773, 0.432362901832}},
        {"spherical",
         P(PatternKind::Spherical),
         {0.539239758660, 0.000000000000, 0.000000000000, 0.000000000000, 0.246209578198,
          0.215780642932, 0.000000000000, 0.000000000000}},
        {"gradient <1,1,0>",
         Gradient({1, 1, 0}),
         {0.282842712475, 0.505025253169, 0.512096320981, 0.920310216783, 0.742462120246,
          0.035355339059, 0.343502884254, 0.381837661841}},
        {"dents",
         P(PatternKind::Dents),
         {0.079121449407, 0.067450405012, 0.099108540668, 0.083976243194, 0.057786013080,
          0.035004884713, 0.238302885746, 0.226628604419}},
        {"bumps",
         P(PatternKind::Bumps),
         {0.429303811988, 0.407062898421, 0.462775501861, 0.437910623039, 0.386611033181,
          0.327121847665, 0.619978221353, 0.609684154701}},
        {"cylindrical",
         P(PatternKind::Cylindrical),
         {0.626636905948, 0.000000000000, 0.000000000000, 0.000000000000, 0.387954250076,
          0.440983005625, 0.000000000000, 0.000000000000}},
        {"planar",
         P(PatternKind::Planar),
         {0.730000000000, 0.000000000000, 0.990000000000, 0.000000000000, 0.560000000000,
          0.450000000000, 0.700000000000, 0.000000000000}},
        {"boxed",
         P(PatternKind::Boxed),
         {0.650000000000, 0.000000000000, 0.000000000000, 0.000000000000, 0.390000000000,
          0.450000000000, 0.000000000000, 0.000000000000}},
        {"marble turbulence 0.6",
         Turbulent(PatternKind::Marble, glm::dvec3(0.6)),
         {0.626366866177, 0.016559786095, 0.316582202572, 0.263647065715, 0.043525622621,
          0.580211434561, 0.077910048526, 0.543153034759}},
        {"wood turbulence 0.3",
         Turbulent(PatternKind::Wood, glm::dvec3(0.3)),
         {0.974716481548, 0.586904978501, 0.332144517135, 0.350175820857, 0.243242778906,
          0.047508546349, 0.612538486284, 0.426870365034}},
        {"wood",
         P(PatternKind::Wood),
         {0.599332962551, 0.535609563074, 0.599857150145, 0.241512276277, 0.495739384282,
          0.513393125268, 0.440680662235, 0.701023709417}},
        {"granite noise_generator 1",
         Generator(PatternKind::Granite, 1),
         {0.385091195635, 0.418802793045, 0.262823213880, 0.271860472788, 0.466098331299,
          0.362435676750, 0.493110938581, 0.509781415707}},
        {"gradient x scallop_wave",
         Wave(WaveType::Scallop),
         {0.397147890635, 0.987688340595, 0.809016994375, 0.809016994375, 0.940880768954,
          1.000000000000, 0.587785252292, 0.917742148462}},
        {"gradient x cubic_wave",
         Wave(WaveType::Cubic),
         {0.046306000000, 0.574750000000, 0.216000000000, 0.216000000000, 0.662338000000,
          0.500000000000, 0.104000000000, 0.690619985922}},
        {"gradient x poly_wave 2.5",
         Wave(WaveType::Poly, 2.5),
         {0.006093381656, 0.224340004235, 0.049295030175, 0.049295030175, 0.290619390440,
          0.176776695297, 0.017888543820, 0.315042109932}},
        {"gradient x sine_wave frequency 2 phase 0.1",
         SineFrequencyPhase(),
         {0.885256618404, 0.975518550601, 0.024462033290, 0.024471740406, 0.952426899598,
          0.793892629934, 0.499999995319, 0.885216564831}},
        {"bozo turbulence <0.5,0.2,0.1> octaves 3 omega 0.7 lambda 3",
         Octaves(PatternKind::Bozo),
         {0.397000799297, 0.301346136849, 0.478835946604, 0.415590289251, 0.364369898979,
          0.437458581297, 0.590931107637, 0.687816724008}},
        {"marble turbulence <0.5,0.2,0.1> octaves 3 omega 0.7 lambda 3",
         Octaves(PatternKind::Marble),
         {0.759966120985, 0.419918545891, 0.369579993186, 0.425912894754, 0.154487707579,
          0.390632392276, 0.440568110141, 0.795477147010}},
        {"onion turbulence 0.3",
         Turbulent(PatternKind::Onion, glm::dvec3(0.3)),
         {0.331234872977, 0.033798195415, 0.356400878862, 0.954080516927, 0.584128471144,
          0.949178712508, 0.413193526974, 0.479145543602}},
        {"spiral1 3",
         Spiral1(3),
         {0.129186267129, 0.290352514407, 0.713458074507, 0.601168480323, 0.299036982476,
          0.308871641833, 0.588758771406, 0.944812583738}},
        {"agate agate_turb 0.5",
         AgateTurb(0.5),
         {0.552727874429, 0.342082978324, 0.002708009822, 0.570373797519, 0.583330518513,
          0.579638121324, 0.049757452115, 0.623038888738}},
        {"agate turbulence 0.4",
         Turbulent(PatternKind::Agate, glm::dvec3(0.4)),
         {0.776397063300, 0.070624271064, 0.599787041625, 0.988583329962, 0.516155672246,
          0.741598511926, 0.820278226160, 0.592682413121}},
    };
    for (const Case& c : cases)
        for (int i = 0; i < 8; ++i)
            EXPECT_NEAR(PatternValue(c.pattern, kPoints[i]), c.expected[i], kPrinted)
                << c.pov << " at point " << i;
}

TEST(Pattern, ClippedOctavesMatchPovray) {
    // Points of the z = 0 plane where octaves leave the usual range: granite's terms are
    // clipped to 0.5, wrinkles' to [0, 1], and Turbulence's first octave (agate) to [0, 1].
    struct Point {
        glm::dvec3 p;
        double granite, wrinkles, agate;
    };
    const Point points[] = {
        {{-0.1943340913886622, -0.46766152001835615, 0},
         0.338109548188,
         0.536226215701,
         0.905890209101},
        {{-0.2780972589227525, 0.1443539963707161, 0},
         0.149844006047,
         0.166949550452,
         0.78851440372},
        {{-0.18734173382139518, 0.10992636067962436, 0},
         0.373625233719,
         0.091672003421,
         0.980676039276},
        {{0.03458254897036794, 0.38584422057859347, 0},
         0.654885041468,
         0.222139556376,
         0.403146255457},
        {{-0.446712716868533, 0.6372518594276328, 0},
         0.832877969353,
         0.27294331412,
         0.052557188447},
    };
    for (const Point& q : points) {
        EXPECT_NEAR(PatternValue(P(PatternKind::Granite), q.p), q.granite, kPrinted);
        EXPECT_NEAR(PatternValue(P(PatternKind::Wrinkles), q.p), q.wrinkles, kPrinted);
        EXPECT_NEAR(PatternValue(P(PatternKind::Agate), q.p), q.agate, kPrinted);
    }
}

scene::Pattern Fractal(PatternKind k, int iterations, glm::dvec2 c = {}, int exponent = 2) {
    scene::Pattern p = P(k);
    p.iterations = iterations;
    p.juliaParam = c;
    p.exponent = exponent;
    return p;
}

TEST(Pattern, FractalsMatchPovray) {
    // `#debug str(F(x, y, 0), 0, 6)` (6 decimals) with F = function { pattern { ... } } for
    // mandel 30; julia <0.353, 0.288>, 30 interior 1, 1; mandel 20 exponent 3 exterior 6, 0.2;
    // julia <-0.5, 0.5>, 40 exterior 2, 0.5 interior 2, 0.8.
    scene::Pattern m = Fractal(PatternKind::Mandel, 30);
    scene::Pattern j = Fractal(PatternKind::Julia, 30, {0.353, 0.288});
    j.interiorType = 1;
    scene::Pattern m3 = Fractal(PatternKind::Mandel, 20, {}, 3);
    m3.exteriorType = 6;
    m3.exteriorFactor = 0.2;
    scene::Pattern j2 = Fractal(PatternKind::Julia, 40, {-0.5, 0.5});
    j2.exteriorType = 2;
    j2.exteriorFactor = 0.5;
    j2.interiorType = 2;
    j2.interiorFactor = 0.8;
    struct Row {
        glm::dvec2 p;
        double v[4];
    };
    const Row rows[] = {{{3, 0}, {0, 0, 0.999950, 0.249960}},
                        {{2.1, 0}, {0, 0, 0.272180, 0.954990}},
                        {{1.5, 0.5}, {0, 0, 0.060650, 0.75}},
                        {{1, 1}, {0, 0, 0.632456, 0.75}},
                        {{0.5, 0.5}, {0.1, 0.023269, 1, 0.548838}},
                        {{-0.75, 0.1}, {1, 0.066667, 0.464297, 0.700902}},
                        {{0.3, 0.02}, {0.833333, 0.088079, 1, 0.783184}},
                        {{0, 0}, {1, 0, 1, 0.755590}}};
    const scene::Pattern* patterns[4] = {&m, &j, &m3, &j2};
    for (const Row& r : rows)
        for (int k = 0; k < 4; ++k)
            EXPECT_NEAR(PatternValue(*patterns[k], {r.p.x, r.p.y, 0.0}), r.v[k], 6e-7)
                << "pattern " << k << " at " << r.p.x << ", " << r.p.y;
}

TEST(Pattern, ColourMapBlendsAndClamps) {
    scene::ColourMap m;
    m.entries.push_back({0.2, scene::Colour{{1, 0, 0}, 0, 0}});
    m.entries.push_back({0.6, scene::Colour{{0, 0, 1}, 0.5, 0}});
    m.entries.push_back({0.6, scene::Colour{{0, 1, 0}, 0, 0}});
    EXPECT_EQ(MapColour(m, 0.0).rgb, glm::dvec3(1, 0, 0));
    scene::Colour mid = MapColour(m, 0.4);
    EXPECT_NEAR(mid.rgb.x, 0.5, 1e-12);
    EXPECT_NEAR(mid.rgb.z, 0.5, 1e-12);
    EXPECT_NEAR(mid.filter, 0.25, 1e-12);
    EXPECT_EQ(MapColour(m, 0.6).rgb, glm::dvec3(0, 0, 1));  // the first of equal entries
    EXPECT_EQ(MapColour(m, 0.9).rgb, glm::dvec3(0, 1, 0));
}

TEST(Pattern, BuiltInMapsMatchPovray) {
    // eval_pigment(pigment { marble }, <x, 0, 0>): value 2x on [0, 0.5].
    scene::Colour c = MapColour(DefaultColourMap(PatternKind::Marble), 0.45);
    EXPECT_NEAR(c.rgb.x, 0.9, 1e-9);
    EXPECT_NEAR(c.rgb.y, 0.44, 1e-9);
    c = MapColour(DefaultColourMap(PatternKind::Radial), 0.3);
    EXPECT_NEAR(c.rgb.x, 0.900901, 1e-6);
    EXPECT_NEAR(c.rgb.z, 0.099099, 1e-6);
    EXPECT_EQ(MapColour(DefaultColourMap(PatternKind::Bozo), 0.5).rgb, glm::dvec3(0, 1, 0));
    c = MapColour(DefaultColourMap(PatternKind::Agate), 0.6416);
    EXPECT_NEAR(c.rgb.y, 0.6584, 1e-4);
    EXPECT_EQ(MapColour(DefaultColourMap(PatternKind::Gradient), 0.25).rgb, glm::dvec3(0.25));
}

TEST(Pattern, NeverNaNAndInRange) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (PatternKind k :
         {PatternKind::Agate, PatternKind::Bozo, PatternKind::Granite, PatternKind::Marble,
          PatternKind::Wood, PatternKind::Radial, PatternKind::Wrinkles, PatternKind::Onion}) {
        scene::Pattern p = Turbulent(k, glm::dvec3(1.0));
        EXPECT_EQ(PatternValue(p, {nan, 0, 0}), 0.0);
        for (double big : {1e12, -1e12, 1e-300, 0.0}) {
            double v = PatternValue(p, {big, 0.5 * big, -big});
            EXPECT_TRUE(v >= 0.0 && v <= 1.0) << scene::PatternKindName(k) << " " << big;
        }
    }
}

}  // namespace
}  // namespace snell::render
