// The VTK files of tools/output/vtk_writer (parsed back: counts, coordinates, connectivity, triangles as 3-vertex
// polygons, fields), the PNG renderings of tools/output/png_render (read back with cairo: signature, size, not
// blank) and the error paths of `shipsim panel mesh` (tools/panel_mesh_command).
#include <cairo.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

#include <unistd.h>

#include "tests/support/source_dir.h"
#include "tools/commands/panel_mesh_command.h"
#include "tools/output/png_render.h"
#include "tools/output/vtk_writer.h"

namespace shipsim::tools {
namespace {

namespace fs = std::filesystem;

fs::path TempRoot() { return fs::temp_directory_path() / ("shipsim_panel_output_" + std::to_string(::getpid())); }

std::string TempDir() {
  fs::create_directories(TempRoot());
  return TempRoot().string();
}

// removes the files the tests wrote
class TempCleanup : public ::testing::Environment {
 public:
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(TempRoot(), ec);
  }
};
[[maybe_unused]] ::testing::Environment* const kCleanup = ::testing::AddGlobalTestEnvironment(new TempCleanup);

std::string Slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// Two quads and a triangle (v[3] == v[2]) on z = 0, normals up; geometry filled by hand.
panel::Mesh SmallMesh() {
  panel::Mesh m;
  m.name = "small";
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 1, 0}, {1, 2, 0}};
  auto add = [&](std::array<int, 4> v, double area) {
    panel::Panel p;
    p.v = v;
    p.area_m2 = area;
    p.normal = Eigen::Vector3d::UnitZ();
    p.diameter_m = std::sqrt(2.0);
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int k : v) c += m.vertices[static_cast<size_t>(k)];
    p.centroid = c / 4;
    m.panels.push_back(p);
  };
  add({0, 1, 4, 3}, 1.0);
  add({1, 2, 5, 4}, 1.0);
  add({3, 4, 6, 6}, 0.5);
  return m;
}

std::vector<std::vector<int>> ExpectedPolygons() { return {{0, 1, 4, 3}, {1, 2, 5, 4}, {3, 4, 6}}; }

// ---- a minimal reader of what the writer produces ---------------------------------------------------------------
struct ReadBack {
  std::vector<Eigen::Vector3d> points;
  std::vector<std::vector<int>> polys;
  std::map<std::string, std::pair<int, std::vector<double>>> cell, point;  // name -> (components, values)
};

std::vector<double> Numbers(const std::string& s) {
  std::vector<double> v;
  std::istringstream in(s);
  for (double x; in >> x;) v.push_back(x);
  EXPECT_TRUE(in.eof()) << "not a number in: " << s.substr(0, 80);
  return v;
}

std::string Attr(const std::string& tag, const std::string& name) {
  const auto a = tag.find(" " + name + "=\"");
  if (a == std::string::npos) return "";
  const auto b = a + name.size() + 3;
  return tag.substr(b, tag.find('"', b) - b);
}

// XML PolyData with ASCII DataArrays; checks well-formedness of what it needs on the way.
ReadBack ReadXml(const std::string& text) {
  ReadBack r;
  EXPECT_EQ(text.rfind("<?xml version=\"1.0\"?>", 0), 0u);
  EXPECT_NE(text.find("<VTKFile type=\"PolyData\""), std::string::npos);
  EXPECT_NE(text.find("</VTKFile>"), std::string::npos);
  const auto piece_at = text.find("<Piece ");
  const std::string piece = text.substr(piece_at, text.find('>', piece_at) - piece_at);
  const size_t n_points = std::stoul(Attr(piece, "NumberOfPoints")), n_polys = std::stoul(Attr(piece, "NumberOfPolys"));
  EXPECT_EQ(text.find("<Piece ", piece_at + 1), std::string::npos) << "one piece";
  std::vector<double> connectivity, offsets;
  const auto cell_at = text.find("<CellData"), cell_end = text.find("</CellData>");
  const auto point_at = text.find("<PointData"), point_end = text.find("</PointData>");
  for (size_t at = text.find("<DataArray"); at != std::string::npos; at = text.find("<DataArray", at + 1)) {
    const auto close = text.find('>', at);
    const std::string tag = text.substr(at, close - at);
    const auto end = text.find("</DataArray>", close);
    const std::vector<double> values = Numbers(text.substr(close + 1, end - close - 1));
    EXPECT_EQ(Attr(tag, "format"), "ascii");
    const std::string name = Attr(tag, "Name");
    const int comps = Attr(tag, "NumberOfComponents").empty() ? 1 : std::stoi(Attr(tag, "NumberOfComponents"));
    if (name == "Points") {
      EXPECT_EQ(comps, 3);
      EXPECT_EQ(values.size(), 3 * n_points);
      for (size_t i = 0; i + 2 < values.size(); i += 3) r.points.push_back({values[i], values[i + 1], values[i + 2]});
    } else if (name == "connectivity") {
      connectivity = values;
    } else if (name == "offsets") {
      offsets = values;
    } else if (cell_at != std::string::npos && at > cell_at && at < cell_end) {
      EXPECT_EQ(values.size(), n_polys * static_cast<size_t>(comps)) << name;
      r.cell[name] = {comps, values};
    } else if (point_at != std::string::npos && at > point_at && at < point_end) {
      EXPECT_EQ(values.size(), n_points * static_cast<size_t>(comps)) << name;
      r.point[name] = {comps, values};
    } else {
      ADD_FAILURE() << "DataArray " << name << " outside CellData/PointData";
    }
  }
  EXPECT_EQ(offsets.size(), n_polys);
  size_t start = 0;
  for (double o : offsets) {
    const auto end = static_cast<size_t>(o);
    EXPECT_GT(end, start);
    EXPECT_LE(end, connectivity.size());
    std::vector<int> poly;
    for (size_t i = start; i < end && i < connectivity.size(); ++i) poly.push_back(static_cast<int>(connectivity[i]));
    r.polys.push_back(poly);
    start = end;
  }
  EXPECT_EQ(start, connectivity.size());
  // the Piece's children in the order VTK's reader expects
  const auto pts = text.find("<Points>"), polys = text.find("<Polys>");
  EXPECT_LT(pts, polys);
  if (cell_at != std::string::npos) {
    EXPECT_LT(cell_at, pts);
  }
  return r;
}

// Legacy ASCII: the sections the writer uses (POINTS, POLYGONS, CELL_DATA/POINT_DATA with SCALARS, VECTORS, FIELD).
ReadBack ReadLegacy(const std::string& text) {
  ReadBack r;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "# vtk DataFile Version 3.0");
  std::getline(in, line);  // title
  EXPECT_LE(line.size(), 256u);
  std::getline(in, line);
  EXPECT_EQ(line, "ASCII");
  std::getline(in, line);
  EXPECT_EQ(line, "DATASET POLYDATA");
  std::string word;
  size_t n_points = 0, n_polys = 0;
  auto* target = &r.cell;
  size_t tuples = 0;
  while (in >> word) {
    if (word == "POINTS") {
      std::string type;
      in >> n_points >> type;
      EXPECT_EQ(type, "double");
      for (size_t i = 0; i < n_points; ++i) {
        Eigen::Vector3d p;
        in >> p.x() >> p.y() >> p.z();
        r.points.push_back(p);
      }
    } else if (word == "POLYGONS") {
      size_t size = 0, used = 0;
      in >> n_polys >> size;
      for (size_t i = 0; i < n_polys; ++i) {
        size_t k = 0;
        in >> k;
        std::vector<int> poly(k);
        for (auto& v : poly) in >> v;
        used += k + 1;
        r.polys.push_back(poly);
      }
      EXPECT_EQ(used, size);
    } else if (word == "CELL_DATA" || word == "POINT_DATA") {
      in >> tuples;
      target = word == "CELL_DATA" ? &r.cell : &r.point;
      EXPECT_EQ(tuples, word == "CELL_DATA" ? n_polys : n_points);
    } else if (word == "SCALARS" || word == "VECTORS") {
      std::string name, type;
      int comps = 3;
      in >> name >> type;
      EXPECT_EQ(type, "double");
      if (word == "SCALARS") {
        std::getline(in, line);
        comps = line.empty() ? 1 : std::stoi(line);
        std::getline(in, line);
        EXPECT_EQ(line, "LOOKUP_TABLE default");
      }
      std::vector<double> v(tuples * static_cast<size_t>(comps));
      for (auto& x : v) in >> x;
      (*target)[name] = {comps, v};
    } else if (word == "FIELD") {
      std::string fd;
      int arrays = 0;
      in >> fd >> arrays;
      for (int a = 0; a < arrays; ++a) {
        std::string name, type;
        int comps = 0;
        size_t n = 0;
        in >> name >> comps >> n >> type;
        EXPECT_EQ(n, tuples);
        std::vector<double> v(n * static_cast<size_t>(comps));
        for (auto& x : v) in >> x;
        (*target)[name] = {comps, v};
      }
    } else {
      ADD_FAILURE() << "unexpected keyword " << word;
      break;
    }
    EXPECT_FALSE(in.fail()) << "after " << word;
  }
  return r;
}

void ExpectSmall(const ReadBack& r, const panel::Mesh& m) {
  ASSERT_EQ(r.points.size(), m.vertices.size());
  for (size_t i = 0; i < m.vertices.size(); ++i) EXPECT_EQ(r.points[i], m.vertices[i]) << i;  // exact round trip
  EXPECT_EQ(r.polys, ExpectedPolygons());
  ASSERT_TRUE(r.cell.contains("area_m2"));
  EXPECT_EQ(r.cell.at("area_m2").second, (std::vector<double>{1.0, 1.0, 0.5}));
  ASSERT_TRUE(r.cell.contains("normal"));
  EXPECT_EQ(r.cell.at("normal").first, 3);
  EXPECT_EQ(r.cell.at("normal").second, (std::vector<double>{0, 0, 1, 0, 0, 1, 0, 0, 1}));
  EXPECT_TRUE(r.cell.contains("diameter_m"));
  EXPECT_FALSE(r.cell.contains("beach_weight")) << "no beach on this mesh";
}

TEST(VtkWriter, XmlRoundTripWithTriangle) {
  const panel::Mesh m = SmallMesh();
  const std::string path = TempDir() + "/small.vtp";
  ASSERT_TRUE(WriteVtk(path, m, GeometryFields(m)).has_value());
  ExpectSmall(ReadXml(Slurp(path)), m);
}

TEST(VtkWriter, LegacyRoundTripWithTriangle) {
  const panel::Mesh m = SmallMesh();
  const std::string path = TempDir() + "/small.vtk";  // the extension picks the legacy format
  ASSERT_TRUE(WriteVtk(path, m, GeometryFields(m)).has_value());
  const std::string text = Slurp(path);
  EXPECT_EQ(text.rfind("# vtk DataFile Version 3.0\nsmall\n", 0), 0u);
  ExpectSmall(ReadLegacy(text), m);
}

TEST(VtkWriter, AnyComponentsAndPointData) {
  const panel::Mesh m = SmallMesh();
  std::vector<VtkField> fields = {
      {"pressure_pa", {1.5, -2.25, 1e-300}, 1, VtkField::Where::kCell},
      {"added_mass_row", std::vector<double>(3 * 6, 0.125), 6, VtkField::Where::kCell},
      {"wave_elevation_m", {0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6}, 1, VtkField::Where::kPoint},
      {"velocity_mps", std::vector<double>(7 * 3, -1.0), 3, VtkField::Where::kPoint},
  };
  for (auto format : {VtkFormat::kXml, VtkFormat::kLegacy}) {
    auto text = VtkText({VtkPart{&m, fields}}, format);
    ASSERT_TRUE(text.has_value()) << text.error();
    const ReadBack r = format == VtkFormat::kXml ? ReadXml(*text) : ReadLegacy(*text);
    EXPECT_EQ(r.polys, ExpectedPolygons());
    EXPECT_EQ(r.cell.at("pressure_pa").second, fields[0].values) << "shortest round-trip formatting";
    EXPECT_EQ(r.cell.at("added_mass_row").first, 6);
    EXPECT_EQ(r.cell.at("added_mass_row").second, fields[1].values);
    EXPECT_EQ(r.point.at("wave_elevation_m").second, fields[2].values);
    EXPECT_EQ(r.point.at("velocity_mps").first, 3);
    EXPECT_EQ(r.point.at("velocity_mps").second, fields[3].values);
  }
}

TEST(VtkWriter, PartsAreConcatenatedWithAPartField) {
  const panel::Mesh a = SmallMesh();
  panel::Mesh b = SmallMesh();
  b.name = "other";
  for (auto& v : b.vertices) v.z() = -1;
  const std::vector<VtkField> only_b = {{"beach_weight", {0, 0.5, 1}, 1, VtkField::Where::kCell}};
  auto text = VtkText({VtkPart{&a, GeometryFields(a)}, VtkPart{&b, only_b}}, VtkFormat::kXml);
  ASSERT_TRUE(text.has_value()) << text.error();
  const ReadBack r = ReadXml(*text);
  ASSERT_EQ(r.points.size(), 14u);
  EXPECT_EQ(r.points[7], Eigen::Vector3d(0, 0, -1));
  ASSERT_EQ(r.polys.size(), 6u);
  EXPECT_EQ(r.polys[5], (std::vector<int>{10, 11, 13})) << "the second part's indices shifted by 7";
  EXPECT_EQ(r.cell.at("part").second, (std::vector<double>{0, 0, 0, 1, 1, 1}));
  EXPECT_EQ(r.cell.at("beach_weight").second, (std::vector<double>{0, 0, 0, 0, 0.5, 1})) << "zero where absent";
  EXPECT_EQ(r.cell.at("area_m2").second, (std::vector<double>{1, 1, 0.5, 0, 0, 0}));
}

TEST(VtkWriter, RejectsBadFields) {
  const panel::Mesh m = SmallMesh();
  auto err = [&](std::vector<VtkField> f) {
    auto t = VtkText({VtkPart{&m, std::move(f)}}, VtkFormat::kXml);
    return t ? std::string() : t.error();
  };
  EXPECT_NE(err({{"p", {1, 2}, 1, VtkField::Where::kCell}}).find("field p: 2 values, expected 3 panels"),
            std::string::npos);
  EXPECT_NE(err({{"bad name", {1, 2, 3}, 1, VtkField::Where::kCell}}).find("white space"), std::string::npos);
  EXPECT_NE(err({{"p", {1, NAN, 3}, 1, VtkField::Where::kCell}}).find("not finite"), std::string::npos);
  EXPECT_NE(err({{"p", {1, 2, 3}, 0, VtkField::Where::kCell}}).find("components"), std::string::npos);
  EXPECT_NE(err({{"p", {1, 2, 3}, 1, VtkField::Where::kCell}, {"p", {1, 2, 3}, 1, VtkField::Where::kCell}})
                .find("given twice"),
            std::string::npos);
  const panel::Mesh empty;
  EXPECT_FALSE(VtkText({VtkPart{&empty, {}}}, VtkFormat::kXml).has_value());
  EXPECT_FALSE(WriteVtk("/nonexistent/dir/x.vtp", m, {}).has_value());
}

TEST(VtkWriter, HemisphereAndFreeSurface) {
  const panel::Mesh body = panel::MakeHemisphere(1.0, 24, 6);
  const panel::Mesh fsm = panel::MakeFreeSurface(body, {3.0, 1.0, 0.4, 1.15});
  int triangles = 0;
  for (const auto& p : body.panels) triangles += p.v[3] == p.v[2] ? 1 : 0;
  EXPECT_GT(triangles, 0) << "the ring at the pole";
  const std::string dir = TempDir();
  for (const char* ext : {".vtp", ".vtk"}) {
    ASSERT_TRUE(WriteVtk(dir + "/body" + ext, body, GeometryFields(body)).has_value());
    ASSERT_TRUE(WriteVtk(dir + "/fs" + ext, fsm, GeometryFields(fsm)).has_value());
    const std::string b = Slurp(dir + "/body" + ext), f = Slurp(dir + "/fs" + ext);
    const ReadBack rb = std::string(ext) == ".vtp" ? ReadXml(b) : ReadLegacy(b);
    const ReadBack rf = std::string(ext) == ".vtp" ? ReadXml(f) : ReadLegacy(f);
    ASSERT_EQ(rb.polys.size(), body.panels.size());
    ASSERT_EQ(rb.points.size(), body.vertices.size());
    int tri = 0;
    for (size_t i = 0; i < rb.polys.size(); ++i) {
      const auto& v = body.panels[i].v;
      const bool is_tri = v[3] == v[2];
      tri += rb.polys[i].size() == 3 ? 1 : 0;
      EXPECT_EQ(rb.polys[i].size(), is_tri ? 3u : 4u) << i;
      EXPECT_EQ(std::set<int>(rb.polys[i].begin(), rb.polys[i].end()).size(), rb.polys[i].size()) << i;
      for (size_t k = 0; k < rb.polys[i].size(); ++k) EXPECT_EQ(rb.polys[i][k], v[k]) << i;
    }
    EXPECT_EQ(tri, triangles);
    for (size_t i = 0; i < body.panels.size(); ++i) {
      EXPECT_NEAR(rb.cell.at("area_m2").second[i], body.panels[i].area_m2, 1e-15);
    }
    ASSERT_EQ(rf.polys.size(), fsm.panels.size());
    ASSERT_TRUE(rf.cell.contains("beach_weight"));
    const auto& w = rf.cell.at("beach_weight").second;
    EXPECT_DOUBLE_EQ(*std::min_element(w.begin(), w.end()), 0.0);
    EXPECT_GT(*std::max_element(w.begin(), w.end()), 0.5);
  }
}

// ---- PNG --------------------------------------------------------------------------------------------------------
struct Pixels {
  int width = 0, height = 0;
  int non_background = 0;  // pixels that are not the white background
  int colours = 0;         // distinct colours (quantised)
};

Pixels ReadPng(const std::string& path) {
  Pixels p;
  cairo_surface_t* s = cairo_image_surface_create_from_png(path.c_str());
  EXPECT_EQ(cairo_surface_status(s), CAIRO_STATUS_SUCCESS) << path;
  if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(s);
    return p;
  }
  p.width = cairo_image_surface_get_width(s);
  p.height = cairo_image_surface_get_height(s);
  const int stride = cairo_image_surface_get_stride(s);
  const unsigned char* data = cairo_image_surface_get_data(s);
  std::set<uint32_t> colours;
  for (int y = 0; y < p.height; ++y) {
    const auto* row = reinterpret_cast<const uint32_t*>(data + static_cast<ptrdiff_t>(y) * stride);
    for (int x = 0; x < p.width; ++x) {
      const uint32_t px = row[x] & 0xffffff;
      if (px != 0xffffff) ++p.non_background;
      colours.insert(row[x] & 0xf0f0f0);
    }
  }
  p.colours = static_cast<int>(colours.size());
  cairo_surface_destroy(s);
  return p;
}

TEST(PngRender, HemisphereWithFreeSurfaceIsNotBlank) {
  const panel::Mesh body = panel::MakeHemisphere(1.0, 24, 6);
  const panel::Mesh fsm = panel::MakeFreeSurface(body, {3.0, 1.0, 0.4, 1.15});
  RenderLayer b, f;
  b.mesh = &body;
  f.mesh = &fsm;
  f.style = RenderLayer::Style::kTranslucent;
  f.rgb = {0.35, 0.6, 0.85};
  RenderOptions o;
  o.width_px = 640;
  o.height_px = 400;
  o.title = "hemisphere";
  const std::string path = TempDir() + "/hemisphere.png";
  auto w = RenderPng(path, {b, f}, o);
  ASSERT_TRUE(w.has_value()) << w.error();
  const std::string bytes = Slurp(path);
  ASSERT_GE(bytes.size(), 8u);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_GT(bytes.size(), 10000u) << "a non-trivial image";
  const Pixels p = ReadPng(path);
  EXPECT_EQ(p.width, 640);
  EXPECT_EQ(p.height, 400);
  EXPECT_GT(p.non_background, 640 * 400 / 10) << "the meshes cover a good part of the image";
  EXPECT_GT(p.colours, 50) << "shading, not one flat colour";
}

TEST(PngRender, ScalarColoursWithColourBarAndWireframe) {
  const panel::Mesh body = panel::MakeHemisphere(1.0, 24, 6);
  const panel::Mesh fsm = panel::MakeFreeSurface(body, {3.0, 1.0, 0.4, 1.15});
  RenderLayer b, f;
  b.mesh = &body;
  for (const auto& q : body.panels) b.scalar.push_back(q.centroid.z());
  f.mesh = &fsm;
  f.style = RenderLayer::Style::kWireframe;
  RenderOptions o;
  o.width_px = 640;
  o.height_px = 400;
  o.elevation_deg = -30;  // from below
  o.scalar_label = "z [m]";
  const std::string dir = TempDir();
  ASSERT_TRUE(RenderPng(dir + "/scalar.png", {b, f}, o).has_value());
  const Pixels p = ReadPng(dir + "/scalar.png");
  EXPECT_GT(p.non_background, 640 * 400 / 20);
  // the colour bar's ends: viridis dark purple at the bottom, yellow at the top (x at 88 % + half the bar)
  cairo_surface_t* s = cairo_image_surface_create_from_png((dir + "/scalar.png").c_str());
  ASSERT_EQ(cairo_surface_status(s), CAIRO_STATUS_SUCCESS);
  const int stride = cairo_image_surface_get_stride(s);
  const unsigned char* data = cairo_image_surface_get_data(s);
  const int x = static_cast<int>(0.88 * 640 + 5);
  bool purple = false, yellow = false;
  for (int y = 0; y < 400; ++y) {
    const uint32_t px = reinterpret_cast<const uint32_t*>(data + static_cast<ptrdiff_t>(y) * stride)[x];
    const int r = (px >> 16) & 0xff, g = (px >> 8) & 0xff, bl = px & 0xff;
    purple = purple || (r < 90 && g < 30 && bl > 70);
    yellow = yellow || (r > 220 && g > 200 && bl < 60);
  }
  cairo_surface_destroy(s);
  EXPECT_TRUE(purple && yellow) << "colour bar";

  RenderLayer bad = b;
  bad.scalar.pop_back();
  auto e = RenderPng(dir + "/bad.png", {bad}, o);
  ASSERT_FALSE(e.has_value());
  EXPECT_NE(e.error().find("scalar values for"), std::string::npos) << e.error();
  EXPECT_FALSE(RenderPng("/nonexistent/dir/x.png", {b}, o).has_value());
  const panel::Mesh empty;
  RenderLayer nothing;
  nothing.mesh = &empty;
  EXPECT_FALSE(RenderPng(dir + "/empty.png", {nothing}, o).has_value());
}

TEST(ColourMap, EndsAndClamping) {
  EXPECT_NEAR(ColourMap(0)[0], 0.267, 1e-3);
  EXPECT_NEAR(ColourMap(1)[1], 0.906, 1e-3);
  EXPECT_EQ(ColourMap(-5), ColourMap(0));
  EXPECT_EQ(ColourMap(7), ColourMap(1));
}

// ---- the command's checks -------------------------------------------------------------------------------------------
TEST(PanelMeshCommand, HemisphereHydrostaticsNearExact) {
  PanelMeshOptions o;
  o.body = "hemisphere";
  o.radius_m = 2.0;
  auto r = BuildPanelMesh(o, {});
  ASSERT_TRUE(r.has_value()) << r.error().message;
  const double exact = 2.0 / 3.0 * std::numbers::pi * 8.0;
  EXPECT_NEAR(r->hydrostatics.volume_m3, exact, 0.02 * exact);
  EXPECT_DOUBLE_EQ(r->z_g_m, 0.0) << "G at the waterline by default";
  EXPECT_GT(r->free_surface.size(), 0);
  const nlohmann::json j = PanelMeshJson(*r, nullptr);
  for (const char* k : {"volume_m3", "centre_of_buoyancy_m", "waterplane_area_m2", "lcf_m", "bm_t_m", "bm_l_m",
                        "gm_t_m", "gm_l_m", "c33_n_per_m", "c35_n", "c44_n_m_per_rad", "c55_n_m_per_rad"}) {
    EXPECT_TRUE(j["hydrostatics"].contains(k)) << k;
  }
  EXPECT_EQ(j["hydrostatics"]["centre_of_buoyancy_m"].size(), 3u);
  EXPECT_EQ(j["panels"]["body"], r->body.size());
  EXPECT_DOUBLE_EQ(j["reference"]["volume_m3"].get<double>(), exact);
}

TEST(PanelMeshCommand, BadInputIsExitTwoWithAMessage) {
  auto error = [](PanelMeshOptions o) {
    auto r = BuildPanelMesh(o, {});
    EXPECT_FALSE(r.has_value());
    if (r) return std::string();
    EXPECT_EQ(r.error().exit_code, 2);
    return r.error().message;
  };
  PanelMeshOptions o;
  o.body = "sphere";
  EXPECT_NE(error(o).find("unknown body 'sphere'"), std::string::npos);
  o.body = "no/such/ship.yaml";
  EXPECT_NE(error(o).find("no/such/ship.yaml: no such ship file"), std::string::npos);
  o.body = "box";
  o.n_polar = 4;
  EXPECT_NE(error(o).find("--n-polar does not apply to box"), std::string::npos);
  o = {};
  o.body = "cylinder";
  o.draft_over_radius = -1;
  EXPECT_NE(error(o).find("--draft-over-radius"), std::string::npos);
  o.draft_over_radius = NAN;
  EXPECT_NE(error(o).find("--draft-over-radius"), std::string::npos);
  o = {};
  o.body = "wigley";
  o.wigley_c = std::vector<double>{0, 0, -20};
  EXPECT_NE(error(o).find("half-breadth is negative"), std::string::npos);
  o = {};
  o.body = "hemisphere";
  o.fs_distance_m = 1;
  o.beach_width_m = 2;
  EXPECT_NE(error(o).find("--beach-width"), std::string::npos);
  o = {};
  o.body = shipsim_test::SourcePath("config/ships/kvlcc2.yaml");
  EXPECT_NE(error(o).find("hull_geometry"), std::string::npos);
}

}  // namespace
}  // namespace shipsim::tools
