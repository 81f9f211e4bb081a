// Offscreen rendering: the renderer, stills, plots. Label 'render': needs
// OSMesa (the CLI test checks the message when it is missing).
#include <gtest/gtest.h>
#include <lodepng.h>

#include <cstdio>
#include <filesystem>
#include <set>

#include "sim/render/plot.h"
#include "sim/robot_model.h"

namespace vfsim {
namespace {

// How many distinct colours an RGB frame has: a blank one has one.
std::size_t Colours(const std::vector<std::uint8_t>& rgb) {
  std::set<std::uint32_t> seen;
  for (std::size_t i = 0; i + 2 < rgb.size(); i += 3) seen.insert(rgb[i] << 16 | rgb[i + 1] << 8 | rgb[i + 2]);
  return seen.size();
}

// Pixels near a colour (each channel within tol of rgb * 255).
long PixelsNear(const std::vector<std::uint8_t>& frame, const float rgb[3], int tol = 12) {
  long n = 0;
  for (std::size_t i = 0; i + 2 < frame.size(); i += 3) {
    bool near = true;
    for (int c = 0; c < 3; ++c) near = near && std::abs(frame[i + c] - static_cast<int>(rgb[c] * 255)) <= tol;
    n += near;
  }
  return n;
}

class RenderTest : public ::testing::Test {
 protected:
  RobotModel robot{std::string(VFSIM_MODELS_DIR) + "/pa10.xml"};
};

TEST_F(RenderTest, StillOfTheArmHasItsSizeAndShowsTheArm) {
  OffscreenRenderer r(robot.m(), 320, 240);
  DataPtr d = robot.MakeData();
  mj_forward(robot.m(), d.get());
  mjvCamera cam = r.Camera("overview");
  r.BeginScene(d.get(), &cam);
  r.DrawScene();
  const std::vector<std::uint8_t>& rgb = r.ReadPixels();
  ASSERT_EQ(rgb.size(), 320u * 240u * 3u);
  EXPECT_GT(Colours(rgb), 50u);  // shading, not a flat fill
  // The motors' blue (models/pa10.xml, class motor) is on screen, lit.
  long blue = 0;
  for (std::size_t i = 0; i + 2 < rgb.size(); i += 3) blue += rgb[i + 2] > 120 && rgb[i + 2] > rgb[i] + 60;
  EXPECT_GT(blue, 200);

  const std::string png = ::testing::TempDir() + "/vfsim_still.png";
  WritePng(png, r.width(), r.height(), rgb);
  std::vector<unsigned char> decoded;
  unsigned w = 0, h = 0;
  ASSERT_EQ(lodepng::decode(decoded, w, h, png, LCT_RGB, 8), 0u);
  EXPECT_EQ(w, 320u);
  EXPECT_EQ(h, 240u);
  EXPECT_EQ(decoded, rgb);  // top row first, as read
  std::remove(png.c_str());
}

TEST_F(RenderTest, TheFrameFollowsTheSimulation) {
  OffscreenRenderer r(robot.m(), 160, 120);
  DataPtr d = robot.MakeData();
  mjvCamera cam = r.Camera("side");
  mj_forward(robot.m(), d.get());
  r.BeginScene(d.get(), &cam);
  r.DrawScene();
  const std::vector<std::uint8_t> upright = r.ReadPixels();
  d->qpos[robot.qpos_adr(1)] = 1.0;  // S2 forward
  mj_forward(robot.m(), d.get());
  r.BeginScene(d.get(), &cam);
  r.DrawScene();
  EXPECT_NE(r.ReadPixels(), upright);
}

TEST_F(RenderTest, BadSizeAndUnknownCameraAreRefusedByName) {
  EXPECT_THROW(OffscreenRenderer(robot.m(), 8, 240), std::invalid_argument);
  EXPECT_THROW(OffscreenRenderer(robot.m(), 320, 5000), std::invalid_argument);
  OffscreenRenderer r(robot.m(), 64, 64);
  try {
    r.Camera("ceiling");
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ceiling (allowed: free, overview, side, translational, pivot)"),
              std::string::npos)
        << e.what();
  }
}

TEST(PlotTest, ThinningKeepsEveryPeak) {
  Series s;
  for (int i = 0; i < 5000; ++i) {
    s.x.push_back(i * 0.005);
    s.y.push_back(std::sin(i * 0.01));
  }
  s.y[2345] = 7;   // a one-sample spike
  s.y[4001] = -9;  // and a dip
  const auto pts = ThinSeries(s);
  EXPECT_LE(pts.size(), static_cast<std::size_t>(mjMAXLINEPNT));
  bool spike = false, dip = false;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    spike = spike || (pts[i].second == 7 && pts[i].first == 2345 * 0.005);
    dip = dip || pts[i].second == -9;
    if (i) {
      EXPECT_GE(pts[i].first, pts[i - 1].first);  // still in time order
    }
  }
  EXPECT_TRUE(spike);
  EXPECT_TRUE(dip);
  Series few;
  few.x = {0, 1, 2};
  few.y = {3, 4, 5};
  EXPECT_EQ(ThinSeries(few).size(), 3u);
}

// MuJoCo draws at most mjMAXLINE lines a panel. Seven series, four of them
// dashed or dotted (Fig. 5), and a band: every series must still be drawn,
// over the whole x range, the band under them, and the first series on top
// of none (the last series is line 0, drawn last by mjr_figure).
TEST(PlotTest, StyledSeriesShareTheLineBudgetAndNoneIsDropped) {
  std::vector<Series> series(7);
  for (int l = 0; l < 7; ++l) {
    for (int i = 0; i <= 2000; ++i) series[l].x.push_back(i * 0.013), series[l].y.push_back(l);
    std::copy(PlotColour(l), PlotColour(l) + 3, series[l].rgb);
    series[l].style = PlotStyle(l);
  }
  series[0].lo.assign(2001, -0.5);
  series[0].hi.assign(2001, 0.5);
  const std::vector<FigureLine> lines = FigureLines(series);
  ASSERT_LE(lines.size(), static_cast<std::size_t>(mjMAXLINE));
  for (int l = 0; l < 7; ++l) {
    double last_x = -1;
    int pieces = 0;
    for (const FigureLine& f : lines)
      if (std::equal(f.rgb, f.rgb + 3, series[l].rgb)) {
        ++pieces;
        for (const auto& p : f.points) last_x = std::max(last_x, p.first);
      }
    EXPECT_GT(pieces, 0) << "series " << l;
    EXPECT_GT(last_x, 0.95 * 26) << "series " << l << " stops early";
    if (series[l].style != LineStyle::kSolid) {
      EXPECT_GE(pieces, 4) << "series " << l << " not dashed";
    }
  }
  EXPECT_TRUE(std::equal(lines.front().rgb, lines.front().rgb + 3, series[6].rgb));  // on top
  EXPECT_GT(lines.back().rgb[0], series[0].rgb[0]);  // the band, a lighter tint, at the bottom
}

TEST(PlotTest, XAxesEndWhereTheDataEnd) {
  float range[2];
  char fmt[20];
  EXPECT_EQ(XAxis(0, 25.995, range, fmt), 14);  // 26 s: 13 steps of 2 s
  EXPECT_FLOAT_EQ(range[1], 25.995f);
  EXPECT_EQ(XAxis(0, 50.995, range, fmt), 18);  // the pivot's 51 s: 17 steps of 3 s
  EXPECT_FLOAT_EQ(range[1], 50.995f);
  XAxis(0, 25.6, range, fmt);                   // no round step ends there: the least overshoot
  EXPECT_FLOAT_EQ(range[1], 26.0f);
  XAxis(0, 7.3, range, fmt);
  EXPECT_FLOAT_EQ(range[1], 7.5f);
}

TEST_F(RenderTest, PlotDrawsItsSeriesInTheirColours) {
  OffscreenRenderer r(robot.m(), 640, 400, RenderLook{false, false, 0, 100});
  Panel p{"a title", "time (s)", "error (mm)", {}};
  for (int l = 0; l < 2; ++l) {
    Series s;
    s.name = l ? "b" : "a";
    for (int i = 0; i <= 100; ++i) s.x.push_back(i * 0.1), s.y.push_back(l + std::sin(i * 0.1));
    std::copy(PlotColour(l), PlotColour(l) + 3, s.rgb);
    p.series.push_back(s);
  }
  const std::vector<std::uint8_t>& rgb = DrawPlot(&r, "heading", {p});
  ASSERT_EQ(rgb.size(), 640u * 400u * 3u);
  EXPECT_GT(PixelsNear(rgb, PlotColour(0)), 300);
  EXPECT_GT(PixelsNear(rgb, PlotColour(1)), 300);
  EXPECT_EQ(PixelsNear(rgb, PlotColour(2)), 0);  // no third series, no third colour
}

}  // namespace
}  // namespace vfsim
