// tools/output/plot: one drawing code path on two cairo surfaces. The SVG is parsed back (an <svg> root whose
// viewBox and size are MeasurePlot's, glyphs for the text, paths for the series) and the PNG of the same panels read
// back with cairo (the same size; the background, a series' colour and the outlines' fill present); bad colours,
// no panels and unwritable files are errors naming the file.
#include <cairo.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "tools/output/plot.h"

namespace shipsim::tools {
namespace {

namespace fs = std::filesystem;

std::string TempDir() {
  const fs::path d = fs::temp_directory_path() / ("shipsim_plot_test_" + std::to_string(getpid()));
  fs::create_directories(d);
  return d.string();
}

std::string ReadAll(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

std::vector<PlotPanel> TwoPanels() {
  PlotPanel a{"a circle", "y / L", "x / L", {}, {}, {"note one", "note two"}, true};
  PlotSeries circle{{}, {}, "track", "#c03", false};
  for (int i = 0; i <= 360; ++i) {
    circle.x.push_back(std::cos(i * M_PI / 180));
    circle.y.push_back(std::sin(i * M_PI / 180));
  }
  a.series.push_back(circle);
  a.outlines.push_back({{-0.2, 0.2, 0.2, -0.2}, {-0.1, -0.1, 0.1, 0.1}});
  PlotPanel b{"a history", "t [s]", "angle [deg]", {}, {}, {}, false};
  b.series.push_back({{0, 1, 2, 3}, {0, 10, -10, 0}, "rudder", "#036", true});
  return {a, b};
}

TEST(Plot, SvgAndPngOfTheSamePanels) {
  const std::string dir = TempDir();
  const auto panels = TwoPanels();
  const PlotSize size = MeasurePlot(panels);
  EXPECT_EQ(size.width_px, 900);
  EXPECT_GT(size.height_px, 2 * 0.3 * 810);  // two panels, each at least 0.3 of the plot width tall

  ASSERT_TRUE(WritePlot(dir + "/p.svg", panels).has_value());
  const std::string svg = ReadAll(dir + "/p.svg");
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(svg, m, std::regex(R"re(viewBox="0 0 (\d+) (\d+)")re")));
  EXPECT_EQ(std::stoi(m[1]), size.width_px);
  EXPECT_EQ(std::stoi(m[2]), size.height_px);
  ASSERT_TRUE(std::regex_search(svg, m, std::regex(R"re(width="(\d+)(px)?" height="(\d+)(px)?")re")));
  EXPECT_EQ(std::stoi(m[1]), size.width_px);
  EXPECT_EQ(std::stoi(m[3]), size.height_px);
  EXPECT_NE(svg.find("glyph"), std::string::npos) << "text drawn as glyphs";
  EXPECT_NE(svg.find("</svg>"), std::string::npos) << "the file is complete";

  ASSERT_TRUE(WritePlot(dir + "/p.png", panels).has_value());
  cairo_surface_t* s = cairo_image_surface_create_from_png((dir + "/p.png").c_str());
  ASSERT_EQ(cairo_surface_status(s), CAIRO_STATUS_SUCCESS);
  EXPECT_EQ(cairo_image_surface_get_width(s), size.width_px);
  EXPECT_EQ(cairo_image_surface_get_height(s), size.height_px);
  const int stride = cairo_image_surface_get_stride(s), w = size.width_px, h = size.height_px;
  const unsigned char* px = cairo_image_surface_get_data(s);
  auto count = [&](auto pred) {
    int n = 0;
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const unsigned char* p = px + y * stride + 4 * x;  // B, G, R, A
        if (pred(p[2], p[1], p[0])) ++n;
      }
    }
    return n;
  };
  EXPECT_GT(count([](int r, int g, int b) { return r == 0xfa && g == 0xfa && b == 0xfa; }), w * 10) << "background";
  EXPECT_GT(count([](int r, int g, int b) { return r > 0xb0 && g < 0x30 && b > 0x20 && b < 0x50; }), 300)
      << "the red track";
  EXPECT_GT(count([](int r, int g, int b) { return std::abs(r - 0xbb) < 12 && std::abs(b - 0xd2) < 12 && g > 0xc0; }),
            20)
      << "the outline's translucent fill";
  cairo_surface_destroy(s);
  fs::remove_all(dir);
}

TEST(Plot, Errors) {
  const std::string dir = TempDir();
  auto panels = TwoPanels();
  EXPECT_FALSE(WritePlot(dir + "/none.svg", {}).has_value());
  auto e = WritePlot("/nonexistent/dir/x.svg", panels);
  ASSERT_FALSE(e.has_value());
  EXPECT_NE(e.error().find("/nonexistent/dir/x.svg"), std::string::npos) << e.error();
  EXPECT_FALSE(WritePlot("/nonexistent/dir/x.png", panels).has_value());
  panels[1].series[0].color = "blue";
  e = WritePlot(dir + "/bad.svg", panels);
  ASSERT_FALSE(e.has_value());
  EXPECT_NE(e.error().find("blue"), std::string::npos) << e.error();
  fs::remove_all(dir);
}

}  // namespace
}  // namespace shipsim::tools
