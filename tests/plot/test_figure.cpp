// Behaviour of has::plot::write_png: the PNG is read back with libpng and
// its pixels are checked, so these tests fail if nothing (or the wrong
// thing) is drawn, not only if no file appears.
#include "plot/figure.h"

#include <gtest/gtest.h>
#include <png.h>
#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using has::plot::Cell;
using has::plot::Figure;
using has::plot::Marker;
using has::plot::Panel;
using has::plot::Series;
using has::plot::Span;
using has::plot::write_png;

namespace {

// ------------------------------------------------------------- helpers ---

struct Rgb {
  int r, g, b;
};

struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;  // row-major, 3 bytes per pixel
  Rgb at(int x, int y) const {
    const std::size_t i = 3 * (static_cast<std::size_t>(y) * width + x);
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
};

Image read_png(const std::string& path) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str()))
    throw std::runtime_error("libpng cannot open " + path + ": " + png.message);
  png.format = PNG_FORMAT_RGB;
  Image img;
  img.width = static_cast<int>(png.width);
  img.height = static_cast<int>(png.height);
  img.rgb.resize(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, img.rgb.data(), 0, nullptr))
    throw std::runtime_error("libpng cannot decode " + path + ": " + png.message);
  return img;
}

bool is_red(Rgb c) { return c.r > 150 && c.g < 100 && c.b < 100; }
bool is_grey(Rgb c) {
  return c.r < 240 && c.r > 150 && std::abs(c.r - c.g) < 8 && std::abs(c.g - c.b) < 8;
}

// Bounding box of the pixels satisfying pred; empty (count 0) if none.
struct Extent {
  int left = std::numeric_limits<int>::max(), right = -1;
  int top = std::numeric_limits<int>::max(), bottom = -1;
  long count = 0;
  int width() const { return right - left + 1; }
  int height() const { return bottom - top + 1; }
};

Extent extent_of(const Image& img, const std::function<bool(int, int)>& pred) {
  Extent e;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      if (pred(x, y)) {
        e.left = std::min(e.left, x);
        e.right = std::max(e.right, x);
        e.top = std::min(e.top, y);
        e.bottom = std::max(e.bottom, y);
        ++e.count;
      }
  return e;
}

Extent red_extent(const Image& img) {
  return extent_of(img, [&](int x, int y) { return is_red(img.at(x, y)); });
}

// Pixels where b is darker than a (sum of channels lower by > 30).
Extent darker_extent(const Image& a, const Image& b) {
  return extent_of(a, [&](int x, int y) {
    const Rgb p = a.at(x, y), q = b.at(x, y);
    return (p.r + p.g + p.b) - (q.r + q.g + q.b) > 30;
  });
}

// A thick red horizontal line at height y across x in [0, 1], on fixed
// unit ranges so that data coordinates map to known fractions of the frame.
Series red_line(double y) {
  Series s;
  s.x = {0.0, 0.5, 1.0};
  s.y = {y, y, y};
  s.style = "r-6";
  return s;
}

Panel unit_panel() {
  Panel p;
  p.x_range = std::pair{0.0, 1.0};
  p.y_range = std::pair{0.0, 1.0};
  p.x_label = "x";
  p.y_label = "y";
  return p;
}

Figure one_panel(const Panel& p, int width = 800, int height = 600) {
  Figure f;
  f.width = width;
  f.height = height;
  f.panels = {p};
  return f;
}

// A fresh, empty directory per test, so parallel ctest runs do not collide.
class PlotTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const char* base = std::getenv("HAS_PLOT_TEST_DIR");
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(info->test_suite_name()) + "." + info->name();
    std::replace(name.begin(), name.end(), '/', '_');
    dir_ = fs::path(base ? base : ::testing::TempDir()) / ("has_plot_" + name);
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  std::string path(const std::string& file) const { return (dir_ / file).string(); }
  std::size_t files_in_dir() const {
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir_), {}));
  }
  Image render(const Figure& f, const std::string& file = "out.png") {
    write_png(f, path(file));
    return read_png(path(file));
  }
  fs::path dir_;
};

// Runs f and returns the message of the std::runtime_error it must throw.
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  ADD_FAILURE() << "no std::runtime_error thrown";
  return {};
}

// -------------------------------------------------------------- output ---

TEST_F(PlotTest, PngHasRequestedSize) {
  Figure f = one_panel(unit_panel(), 640, 480);
  f.panels[0].series = {red_line(0.5)};
  const Image img = render(f);
  EXPECT_EQ(img.width, 640);
  EXPECT_EQ(img.height, 480);
}

TEST_F(PlotTest, GridFigureHasRequestedSize) {
  Figure f;
  f.width = 500;
  f.height = 1100;
  f.rows = 5;
  f.title = "five rows";
  for (int i = 0; i < 5; ++i) f.panels.push_back(unit_panel());
  const Image img = render(f);
  EXPECT_EQ(img.width, 500);
  EXPECT_EQ(img.height, 1100);
}

TEST_F(PlotTest, WorksWithoutDisplay) {
  ::unsetenv("DISPLAY");
  ::unsetenv("WAYLAND_DISPLAY");
  Figure f = one_panel(unit_panel());
  f.panels[0].series = {red_line(0.5)};
  EXPECT_NO_THROW(write_png(f, path("headless.png")));
  EXPECT_GT(red_extent(read_png(path("headless.png"))).count, 0);
}

TEST_F(PlotTest, ThickRedLineIsRedAcrossThePlotArea) {
  Figure f = one_panel(unit_panel());
  f.panels[0].series = {red_line(0.5)};
  const Image img = render(f);
  const Extent red = red_extent(img);
  ASSERT_GT(red.count, 0);
  // Spans most of the width (the frame minus margins) ...
  EXPECT_GT(red.width(), img.width * 7 / 10);
  // ... as a thin horizontal band, roughly half-way up ...
  EXPECT_LT(red.height(), 15);
  EXPECT_GT(red.top, img.height * 3 / 10);
  EXPECT_LT(red.bottom, img.height * 7 / 10);
  // ... and well inside the image: margins hold the labels.
  EXPECT_GT(red.left, img.width / 20);
  EXPECT_LT(red.right, img.width - 5);
  // Red dominates along the band.
  const int mid = (red.top + red.bottom) / 2;
  int red_pixels = 0;
  for (int x = red.left; x <= red.right; ++x) red_pixels += is_red(img.at(x, mid));
  EXPECT_GT(red_pixels, red.width() * 9 / 10);
}

TEST_F(PlotTest, LineWidthDoesNotDependOnPanelSize) {
  // MathGL's own widths grow with the panel; has::plot's must not.
  Figure big = one_panel(unit_panel());
  big.panels[0].series = {red_line(0.5)};
  Figure stacked = big;
  stacked.rows = 5;
  stacked.panels.resize(5, unit_panel());
  const Extent a = red_extent(render(big, "big.png"));
  const Extent b = red_extent(render(stacked, "stacked.png"));
  ASSERT_GT(b.count, 0);
  EXPECT_GE(a.height(), 4);
  EXPECT_NEAR(a.height(), b.height(), 2) << "thick in one, thin in the other";
}

TEST_F(PlotTest, FlatPanelsMapAndClipDataToTheirFrame) {
  // In flat panels lines are drawn in a taller box and clipped by hand, so
  // check both the mapping and the clipping there. Lines along y = 0 and
  // y = 1 mark the frame of the middle panel (plus half a line width).
  Figure f;
  f.width = 800;
  f.height = 800;
  f.rows = 5;
  f.panels.resize(5, unit_panel());
  f.panels[2].series = {red_line(0.0), red_line(1.0)};
  const Extent frame = red_extent(render(f, "frame.png"));
  ASSERT_GT(frame.count, 0);
  EXPECT_GT(frame.top, f.height * 2 / 5);
  EXPECT_LT(frame.bottom, f.height * 3 / 5);
  f.panels[2].series = {red_line(0.5)};
  const Extent middle = red_extent(render(f, "middle.png"));
  EXPECT_NEAR(middle.top + middle.bottom, frame.top + frame.bottom, 3);
  Series slanted;
  slanted.x = {0.0, 1.0};
  slanted.y = {-3.0, 4.0};  // crosses the frame from below to above
  slanted.style = "r-6";
  f.panels[2].series = {red_line(1.5), red_line(-0.5), slanted};
  f.panels[2].markers = {Marker{0.5, 1.5, ""}};
  const Extent clipped = red_extent(render(f, "clipped.png"));
  ASSERT_GT(clipped.count, 0);
  EXPECT_GE(clipped.top, frame.top - 1);
  EXPECT_LE(clipped.bottom, frame.bottom + 1);
  EXPECT_GT(clipped.height(), (frame.height() * 3) / 4);  // but the inside part is drawn
}

TEST_F(PlotTest, HigherDataValueIsDrawnHigher) {
  Figure low = one_panel(unit_panel()), high = low;
  low.panels[0].series = {red_line(0.2)};
  high.panels[0].series = {red_line(0.8)};
  const Extent a = red_extent(render(low, "low.png"));
  const Extent b = red_extent(render(high, "high.png"));
  EXPECT_LT(b.bottom, a.top);  // image rows grow downwards
}

TEST_F(PlotTest, ShadedSpanIsGreyInItsXBandOnly) {
  // The red line runs over the full x range, so its ends mark the columns
  // of x = 0 and x = 1; the band [0.25, 0.5] must land in between.
  Figure plain = one_panel(unit_panel());
  plain.panels[0].series = {red_line(0.9)};
  Figure shaded = plain;
  shaded.panels[0].shaded = {Span{0.25, 0.5}};
  const Image a = render(plain, "plain.png"), b = render(shaded, "shaded.png");
  const Extent line = red_extent(a);
  const double x0 = line.left, scale = line.right - line.left;
  const Extent band = darker_extent(a, b);
  ASSERT_GT(band.count, 0) << "the span changed nothing";
  EXPECT_NEAR(band.left, x0 + 0.25 * scale, 4);
  EXPECT_NEAR(band.right, x0 + 0.5 * scale, 4);
  // Full height of the frame, i.e. far more than a line.
  EXPECT_GT(band.height(), a.height / 2);
  // Grey, not white, at the band's centre, and white outside it.
  const int cx = (band.left + band.right) / 2, cy = (band.top + band.bottom) / 2;
  EXPECT_TRUE(is_grey(b.at(cx, cy)));
  const Rgb outside = b.at(static_cast<int>(x0 + 0.75 * scale), cy);
  EXPECT_GT(outside.r + outside.g + outside.b, 3 * 245);
}

TEST_F(PlotTest, SeriesStaysVisibleOverShading) {
  Figure f = one_panel(unit_panel());
  f.panels[0].series = {red_line(0.5)};
  f.panels[0].shaded = {Span{0.0, 1.0}};
  const Image img = render(f);
  const Extent red = red_extent(img);
  EXPECT_GT(red.width(), img.width * 7 / 10);
}

TEST_F(PlotTest, LaterSeriesIsDrawnOnTop) {
  Figure f = one_panel(unit_panel());
  Series blue = red_line(0.5);
  blue.style = "b-6";
  f.panels[0].series = {red_line(0.5), blue};
  const Image img = render(f);
  const Extent b = extent_of(img, [&](int x, int y) {
    const Rgb c = img.at(x, y);
    return c.b > 150 && c.r < 100 && c.g < 100;
  });
  ASSERT_GT(b.count, 0);
  // Blue covers the red line completely along its middle.
  const int mid = (b.top + b.bottom) / 2;
  int red = 0;
  for (int x = b.left; x <= b.right; ++x) red += is_red(img.at(x, mid));
  EXPECT_EQ(red, 0);
}

TEST_F(PlotTest, SpanOutsideTheRangeIsClippedAway) {
  Figure plain = one_panel(unit_panel());
  plain.panels[0].series = {red_line(0.5)};
  Figure shaded = plain;
  shaded.panels[0].shaded = {Span{2.0, 3.0}};
  EXPECT_EQ(darker_extent(render(plain, "a.png"), render(shaded, "b.png")).count, 0);
}

TEST_F(PlotTest, MarkerIsDrawnAtItsPosition) {
  Figure plain = one_panel(unit_panel());
  plain.panels[0].series = {red_line(0.5)};
  Figure marked = plain;
  marked.panels[0].markers = {Marker{0.75, 0.25, ""}};
  const Image a = render(plain, "a.png"), b = render(marked, "b.png");
  const Extent line = red_extent(a);
  const Extent mark = darker_extent(a, b);
  ASSERT_GT(mark.count, 0);
  const double expected_x = line.left + 0.75 * (line.right - line.left);
  EXPECT_NEAR(0.5 * (mark.left + mark.right), expected_x, 3);
  // y = 0.25 is below the line at y = 0.5.
  EXPECT_GT(mark.top, line.bottom);
  EXPECT_LT(mark.width(), a.width / 10);  // a mark, not a line
}

TEST_F(PlotTest, PointSeriesDrawsASmallSquareAtEachPointAndNoLine) {
  // A reference line fixes the columns of x = 0 and x = 1 and the row of y = 0.5.
  Figure plain = one_panel(unit_panel());
  plain.panels[0].series = {red_line(0.5)};
  Figure dotted = plain;
  Series points{"", {0.2, 0.8}, {0.25, 0.75}, "b", true};
  dotted.panels[0].series.push_back(points);
  const Image a = render(plain, "a.png"), b = render(dotted, "b.png");
  const Extent line = red_extent(a);
  const double x0 = line.left, scale = line.right - line.left;
  auto blue_near = [&](double x, double y_above_line) {
    return extent_of(b, [&](int px, int py) {
      const Rgb c = b.at(px, py);
      return c.b > 150 && c.r < 100 && c.g < 100 && std::abs(px - (x0 + x * scale)) < 40 &&
             (y_above_line > 0 ? py < line.top : py > line.bottom);
    });
  };
  const Extent low = blue_near(0.2, -1), high = blue_near(0.8, +1);
  ASSERT_GT(low.count, 0) << "the point at (0.2, 0.25) is missing";
  ASSERT_GT(high.count, 0) << "the point at (0.8, 0.75) is missing";
  EXPECT_NEAR(0.5 * (low.left + low.right), x0 + 0.2 * scale, 3);
  EXPECT_NEAR(0.5 * (high.left + high.right), x0 + 0.8 * scale, 3);
  // Squares, not a line between them: no blue half-way (x = 0.5).
  const Extent all_blue = extent_of(b, [&](int px, int py) {
    const Rgb c = b.at(px, py);
    return c.b > 150 && c.r < 100 && c.g < 100 && std::abs(px - (x0 + 0.5 * scale)) < 20 && py != 0;
  });
  EXPECT_EQ(all_blue.count, 0);
  EXPECT_LT(low.width(), a.width / 20);
  EXPECT_NEAR(low.width(), low.height(), 2);
}

TEST_F(PlotTest, CellFillsItsRectangleWithItsColour) {
  Figure plain = one_panel(unit_panel());
  plain.panels[0].series = {red_line(0.9)};
  Figure filled = plain;
  filled.panels[0].cells = {Cell{0.25, 0.5, 0.1, 0.6, "{x3B528B}"}};
  const Image a = render(plain, "a.png"), b = render(filled, "b.png");
  const Extent line = red_extent(a);
  const double x0 = line.left, scale = line.right - line.left;
  const Extent cell = darker_extent(a, b);
  ASSERT_GT(cell.count, 0) << "the cell changed nothing";
  EXPECT_NEAR(cell.left, x0 + 0.25 * scale, 4);
  EXPECT_NEAR(cell.right, x0 + 0.5 * scale, 4);
  EXPECT_GT(cell.top, line.bottom);  // y 0.6 is below the line at 0.9
  const Rgb centre = b.at((cell.left + cell.right) / 2, (cell.top + cell.bottom) / 2);
  EXPECT_NEAR(centre.r, 0x3B, 12);  // MathGL's colour, up to its light blending
  EXPECT_NEAR(centre.g, 0x52, 12);
  EXPECT_NEAR(centre.b, 0x8B, 12);
}

TEST_F(PlotTest, AutomaticRangeAddsFivePercentMargins) {
  Panel p = unit_panel();
  p.series = {red_line(0.5)};
  const Extent fixed = red_extent(render(one_panel(p), "fixed.png"));
  p.x_range.reset();
  p.y_range.reset();
  const Extent automatic = red_extent(render(one_panel(p), "auto.png"));
  // The frame is the same; the data now fill 1 / 1.1 of it, centred.
  EXPECT_NEAR(automatic.width(), fixed.width() / 1.1, fixed.width() * 0.02);
  EXPECT_NEAR(automatic.left + automatic.right, fixed.left + fixed.right, 4);
}

TEST_F(PlotTest, PanelsAreLaidOutRowMajor) {
  Figure f;
  f.width = 800;
  f.height = 800;
  f.rows = 2;
  f.cols = 2;
  for (int i = 0; i < 4; ++i) f.panels.push_back(unit_panel());
  f.panels[1].series = {red_line(0.5)};  // row 0, column 1: top right
  const Extent red = red_extent(render(f));
  ASSERT_GT(red.count, 0);
  EXPECT_GT(red.left, f.width / 2);
  EXPECT_LT(red.bottom, f.height / 2);
}

TEST_F(PlotTest, FewerPanelsThanCellsLeavesCellsBlank) {
  Figure f;
  f.rows = 2;
  f.cols = 2;
  f.panels = {unit_panel()};
  f.panels[0].series = {red_line(0.5)};
  const Extent red = red_extent(render(f));
  EXPECT_LT(red.right, f.width / 2);
  EXPECT_LT(red.bottom, f.height / 2);
}

TEST_F(PlotTest, LegendAppearsOnlyForLabelledSeries) {
  Figure unlabelled = one_panel(unit_panel());
  unlabelled.panels[0].series = {red_line(0.1)};
  Figure labelled = unlabelled;
  labelled.panels[0].series[0].label = "tau_a (vv1)";
  Figure hidden = labelled;
  hidden.panels[0].legend = false;
  const Image a = render(unlabelled, "a.png");
  const Extent legend = darker_extent(a, render(labelled, "b.png"));
  EXPECT_GT(legend.count, 50) << "no legend drawn";
  // The line is low, so the legend goes to the (empty) top of the frame.
  EXPECT_LT(legend.bottom, a.height / 2);
  EXPECT_EQ(darker_extent(a, render(hidden, "c.png")).count, 0);
}

TEST_F(PlotTest, MarkupCharactersInTextDoNotBreakRendering) {
  Figure f = one_panel(unit_panel());
  f.title = "a_b ^c \\d @e #f {g}";
  f.panels[0].title = "tau_a";
  f.panels[0].x_label = "{";
  f.panels[0].y_label = "\\";
  f.panels[0].series = {red_line(0.5)};
  f.panels[0].series[0].label = "}_";
  EXPECT_GT(red_extent(render(f)).count, 0);
}

TEST_F(PlotTest, ReplacesAnExistingFile) {
  { std::ofstream(path("out.png")) << "old"; }
  Figure f = one_panel(unit_panel());
  f.panels[0].series = {red_line(0.5)};
  const Image img = render(f);
  EXPECT_EQ(img.width, 800);
  EXPECT_EQ(files_in_dir(), 1u);  // no temporary left behind
}

TEST_F(PlotTest, FileGetsUsualPermissions) {
  const mode_t mask = ::umask(022);
  write_png(one_panel(unit_panel()), path("out.png"));
  ::umask(mask);
  struct stat st{};
  ASSERT_EQ(::stat(path("out.png").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0644u);
}

// ---------------------------------------------------------- validation ---

struct BadCase {
  const char* name;
  std::function<void(Figure&)> spoil;
  std::vector<std::string> message_parts;  // all must appear in what()
};

// Names the case in gtest output instead of dumping its bytes.
void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }

Figure valid_figure() {
  Figure f;
  f.rows = 1;
  f.cols = 2;
  Panel a = unit_panel(), b = unit_panel();
  a.title = "theta";
  b.title = "omega";
  Series s = red_line(0.5);
  s.label = "set A";
  b.series = {s, s};
  b.series[1].label = "set B";
  b.markers = {Marker{0.5, 0.5, "target"}};
  b.shaded = {Span{0.1, 0.2}};
  f.panels = {a, b};
  return f;
}

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

class PlotInvalid : public PlotTest, public ::testing::WithParamInterface<BadCase> {};

TEST_P(PlotInvalid, ThrowsNamingTheProblemAndWritesNothing) {
  Figure f = valid_figure();
  GetParam().spoil(f);
  const std::string target = path("bad.png");
  const std::string msg = error_of([&] { write_png(f, target); });
  EXPECT_NE(msg.find(target), std::string::npos) << msg;
  for (const std::string& part : GetParam().message_parts)
    EXPECT_NE(msg.find(part), std::string::npos) << "missing \"" << part << "\" in: " << msg;
  EXPECT_EQ(files_in_dir(), 0u) << "a file was left behind";
}

TEST_P(PlotInvalid, LeavesAnExistingFileUntouched) {
  { std::ofstream(path("bad.png")) << "old"; }
  Figure f = valid_figure();
  GetParam().spoil(f);
  EXPECT_THROW(write_png(f, path("bad.png")), std::runtime_error);
  std::ifstream in(path("bad.png"));
  std::string content;
  in >> content;
  EXPECT_EQ(content, "old");
  EXPECT_EQ(files_in_dir(), 1u);
}

const BadCase kBadCases[] = {
    {"NoPanels", [](Figure& f) { f.panels.clear(); }, {"no panels"}},
    {"TooManyPanels", [](Figure& f) { f.cols = 1; }, {"2 panels", "1x1 grid"}},
    {"ZeroRows", [](Figure& f) { f.rows = 0; }, {"grid", "0x2"}},
    {"TinyImage", [](Figure& f) { f.width = 10; }, {"image size", "10x900"}},
    {"HugeImage", [](Figure& f) { f.height = 100000; }, {"image size"}},
    {"NaNInY", [](Figure& f) { f.panels[1].series[1].y[2] = kNaN; },
     {"panel 1 (\"omega\")", "series 1 (\"set B\")", "y[2]", "not finite"}},
    {"InfInX", [](Figure& f) { f.panels[1].series[0].x[0] = -kInf; },
     {"panel 1", "series 0 (\"set A\")", "x[0]", "not finite"}},
    {"LengthMismatch", [](Figure& f) { f.panels[1].series[0].y.pop_back(); },
     {"series 0", "x has 3 points but y has 2"}},
    {"EmptySeries", [](Figure& f) { f.panels[1].series[1] = Series{}; },
     {"panel 1", "series 1", "no points"}},
    {"NaNMarker", [](Figure& f) { f.panels[1].markers[0].y = kNaN; },
     {"marker 0 (\"target\")", "not finite"}},
    {"ReversedSpan", [](Figure& f) { f.panels[1].shaded[0] = Span{0.5, 0.4}; },
     {"panel 1", "span 0", "x_begin > x_end"}},
    {"InfSpan", [](Figure& f) { f.panels[1].shaded[0].x_end = kInf; },
     {"span 0", "not finite"}},
    {"EmptyXRange", [](Figure& f) { f.panels[0].x_range = std::pair{1.0, 1.0}; },
     {"panel 0 (\"theta\")", "x_range", "empty or reversed"}},
    {"ReversedYRange", [](Figure& f) { f.panels[0].y_range = std::pair{2.0, 1.0}; },
     {"y_range", "empty or reversed"}},
    {"NaNRange", [](Figure& f) { f.panels[0].y_range = std::pair{0.0, kNaN}; },
     {"y_range", "not finite"}},
};

INSTANTIATE_TEST_SUITE_P(Cases, PlotInvalid, ::testing::ValuesIn(kBadCases),
                         [](const auto& info) { return std::string(info.param.name); });

// ------------------------------------------------------ unwritable paths ---

TEST_F(PlotTest, UnwritableDirectoryThrows) {
  const std::string target = "/proc/forbidden/x.png";
  const std::string msg = error_of([&] { write_png(valid_figure(), target); });
  EXPECT_NE(msg.find(target), std::string::npos) << msg;
  EXPECT_NE(msg.find("cannot create"), std::string::npos) << msg;
}

TEST_F(PlotTest, MissingDirectoryThrowsAndIsNotCreated) {
  const std::string target = path("no/such/dir/x.png");
  const std::string msg = error_of([&] { write_png(valid_figure(), target); });
  EXPECT_NE(msg.find(target), std::string::npos) << msg;
  EXPECT_NE(msg.find("No such file or directory"), std::string::npos) << msg;
  EXPECT_FALSE(fs::exists(path("no")));
}

TEST_F(PlotTest, DirectoryInTheWayThrowsAndCleansUp) {
  fs::create_directory(path("taken.png"));
  const std::string msg = error_of([&] { write_png(valid_figure(), path("taken.png")); });
  EXPECT_NE(msg.find("cannot replace"), std::string::npos) << msg;
  EXPECT_EQ(files_in_dir(), 1u) << "temporary file left behind";
  EXPECT_TRUE(fs::is_directory(path("taken.png")));
}

TEST_F(PlotTest, EmptyPathThrows) {
  EXPECT_NE(error_of([&] { write_png(valid_figure(), ""); }).find("empty path"),
            std::string::npos);
}

}  // namespace
