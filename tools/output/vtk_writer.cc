#include "tools/output/vtk_writer.h"

#include <algorithm>
#include <cmath>
#include <fstream>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace shipsim::tools {
namespace {

using Where = VtkField::Where;

// Panel vertices with repeated neighbours dropped (cyclically): 4 for a quad, 3 for a triangle.
std::vector<int> PolygonOf(const panel::Panel& p) {
  std::vector<int> poly;
  for (int v : p.v) {
    if (poly.empty() || poly.back() != v) poly.push_back(v);
  }
  while (poly.size() > 1 && poly.front() == poly.back()) poly.pop_back();
  return poly;
}

struct Merged {
  std::vector<Eigen::Vector3d> points;
  std::vector<std::vector<int>> polys;
  std::vector<VtkField> cell, point;
};

bool NameOk(const std::string& n) {
  if (n.empty()) return false;
  return std::none_of(n.begin(), n.end(), [](char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '"' || c == '<' || c == '>' || c == '&';
  });
}

std::expected<Merged, std::string> Merge(const std::vector<VtkPart>& parts) {
  if (parts.empty()) return std::unexpected("no mesh to write");
  Merged m;
  struct Slot {
    std::string name;
    int components;
    Where where;
  };
  std::vector<Slot> slots;  // every field name, in order of first appearance
  for (size_t k = 0; k < parts.size(); ++k) {
    const panel::Mesh* mesh = parts[k].mesh;
    const std::string part = fmt::format("part {}", k);
    if (mesh == nullptr) return std::unexpected(part + ": no mesh");
    const std::string what = mesh->name.empty() ? part : fmt::format("{} ({})", part, mesh->name);
    if (mesh->panels.empty()) return std::unexpected(what + ": the mesh has no panels");
    for (const auto& f : parts[k].fields) {
      if (!NameOk(f.name)) return std::unexpected(fmt::format("{}: field name '{}' is empty or has white space "
                                                              "or one of \"<>&",
                                                              what, f.name));
      if (f.components < 1) {
        return std::unexpected(fmt::format("{}: field {}: {} components", what, f.name, f.components));
      }
      const size_t n = f.where == Where::kCell ? mesh->panels.size() : mesh->vertices.size();
      if (f.values.size() != n * static_cast<size_t>(f.components)) {
        return std::unexpected(fmt::format("{}: field {}: {} values, expected {} {} x {} components", what, f.name,
                                           f.values.size(), n, f.where == Where::kCell ? "panels" : "vertices",
                                           f.components));
      }
      for (size_t i = 0; i < f.values.size(); ++i) {
        if (!std::isfinite(f.values[i])) {
          return std::unexpected(fmt::format("{}: field {}: value {} (of {} {}) is not finite", what, f.name, i,
                                             f.where == Where::kCell ? "panel" : "vertex",
                                             i / static_cast<size_t>(f.components)));
        }
      }
      if (parts.size() > 1 && f.name == "part") return std::unexpected(what + ": field name 'part' is reserved");
      auto s = std::find_if(slots.begin(), slots.end(), [&](const Slot& x) { return x.name == f.name; });
      if (s == slots.end()) {
        slots.push_back({f.name, f.components, f.where});
      } else if (s->components != f.components || s->where != f.where) {
        return std::unexpected(fmt::format("{}: field {}: {} components on {}, another part has {} on {}", what,
                                           f.name, f.components, f.where == Where::kCell ? "panels" : "vertices",
                                           s->components, s->where == Where::kCell ? "panels" : "vertices"));
      } else {
        const auto dup = std::count_if(parts[k].fields.begin(), parts[k].fields.end(),
                                       [&](const VtkField& x) { return x.name == f.name; });
        if (dup > 1) return std::unexpected(fmt::format("{}: field {} given twice", what, f.name));
      }
    }
    const int offset = static_cast<int>(m.points.size());
    for (const auto& v : mesh->vertices) {
      if (!v.allFinite()) return std::unexpected(what + ": a vertex is not finite");
      m.points.push_back(v);
    }
    for (size_t i = 0; i < mesh->panels.size(); ++i) {
      std::vector<int> poly = PolygonOf(mesh->panels[i]);
      if (poly.size() < 3) {
        return std::unexpected(fmt::format("{}: panel {} has fewer than 3 distinct vertices", what, i));
      }
      for (int& v : poly) {
        if (v < 0 || v >= static_cast<int>(mesh->vertices.size())) {
          return std::unexpected(fmt::format("{}: panel {} refers to vertex {} of {}", what, i, v,
                                             mesh->vertices.size()));
        }
        v += offset;
      }
      m.polys.push_back(std::move(poly));
    }
  }
  for (const auto& s : slots) {
    VtkField out{s.name, {}, s.components, s.where};
    for (const auto& part : parts) {
      auto f = std::find_if(part.fields.begin(), part.fields.end(),
                            [&](const VtkField& x) { return x.name == s.name; });
      if (f != part.fields.end()) {
        out.values.insert(out.values.end(), f->values.begin(), f->values.end());
      } else {
        const size_t n = s.where == Where::kCell ? part.mesh->panels.size() : part.mesh->vertices.size();
        out.values.insert(out.values.end(), n * static_cast<size_t>(s.components), 0.0);
      }
    }
    (s.where == Where::kCell ? m.cell : m.point).push_back(std::move(out));
  }
  if (parts.size() > 1) {
    VtkField part{"part", {}, 1, Where::kCell};
    for (size_t k = 0; k < parts.size(); ++k) {
      part.values.insert(part.values.end(), parts[k].mesh->panels.size(), static_cast<double>(k));
    }
    m.cell.push_back(std::move(part));
  }
  return m;
}

// values, `per_line` to a line
void AppendValues(std::string& s, const std::vector<double>& v, int per_line, const char* indent) {
  for (size_t i = 0; i < v.size(); ++i) {
    if (i % static_cast<size_t>(per_line) == 0) s += indent;
    s += fmt::format("{}", v[i]);
    s += (i + 1) % static_cast<size_t>(per_line) == 0 || i + 1 == v.size() ? '\n' : ' ';
  }
}

std::string OneLine(const std::string& t) {
  std::string s = t.substr(0, 255);
  std::replace_if(s.begin(), s.end(), [](char c) { return c == '\n' || c == '\r'; }, ' ');
  return s;
}

std::string Legacy(const Merged& m, const std::string& title) {
  std::string s = "# vtk DataFile Version 3.0\n" + OneLine(title) + "\nASCII\nDATASET POLYDATA\n";
  s += fmt::format("POINTS {} double\n", m.points.size());
  for (const auto& p : m.points) s += fmt::format("{} {} {}\n", p.x(), p.y(), p.z());
  size_t size = 0;
  for (const auto& p : m.polys) size += p.size() + 1;
  s += fmt::format("POLYGONS {} {}\n", m.polys.size(), size);
  for (const auto& p : m.polys) s += fmt::format("{} {}\n", p.size(), fmt::join(p, " "));
  auto section = [&](const char* kind, size_t n, const std::vector<VtkField>& fields) {
    if (fields.empty()) return;
    s += fmt::format("{} {}\n", kind, n);
    std::vector<const VtkField*> rest;
    for (const auto& f : fields) {
      if (f.components == 3) {
        s += fmt::format("VECTORS {} double\n", f.name);
      } else if (f.components <= 4) {
        s += fmt::format("SCALARS {} double {}\nLOOKUP_TABLE default\n", f.name, f.components);
      } else {
        rest.push_back(&f);
        continue;
      }
      AppendValues(s, f.values, f.components == 1 ? 6 : f.components, "");
    }
    if (rest.empty()) return;
    s += fmt::format("FIELD FieldData {}\n", rest.size());
    for (const VtkField* f : rest) {
      s += fmt::format("{} {} {} double\n", f->name, f->components, n);
      AppendValues(s, f->values, f->components, "");
    }
  };
  section("CELL_DATA", m.polys.size(), m.cell);
  section("POINT_DATA", m.points.size(), m.point);
  return s;
}

std::string Xml(const Merged& m, const std::string& title) {
  std::string t = OneLine(title);
  for (size_t i; (i = t.find("--")) != std::string::npos;) t.replace(i, 2, "- ");
  std::string s = "<?xml version=\"1.0\"?>\n<!-- " + t + " -->\n";
  s += "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n  <PolyData>\n";
  s += fmt::format("    <Piece NumberOfPoints=\"{}\" NumberOfVerts=\"0\" NumberOfLines=\"0\" NumberOfStrips=\"0\" "
                   "NumberOfPolys=\"{}\">\n",
                   m.points.size(), m.polys.size());
  auto data = [&](const char* tag, const std::vector<VtkField>& fields) {
    if (fields.empty()) return;
    std::string attrs;
    auto first = [&](auto pred) { return std::find_if(fields.begin(), fields.end(), pred); };
    if (auto f = first([](const VtkField& x) { return x.components == 1; }); f != fields.end()) {
      attrs += fmt::format(" Scalars=\"{}\"", f->name);
    }
    if (auto f = first([](const VtkField& x) { return x.components == 3; }); f != fields.end()) {
      attrs += fmt::format(" Vectors=\"{}\"", f->name);
    }
    s += fmt::format("      <{}{}>\n", tag, attrs);
    for (const auto& f : fields) {
      s += fmt::format("        <DataArray type=\"Float64\" Name=\"{}\" NumberOfComponents=\"{}\" format=\"ascii\">\n",
                       f.name, f.components);
      AppendValues(s, f.values, f.components == 1 ? 6 : f.components, "          ");
      s += "        </DataArray>\n";
    }
    s += fmt::format("      </{}>\n", tag);
  };
  data("PointData", m.point);
  data("CellData", m.cell);
  s += "      <Points>\n        <DataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\" "
       "format=\"ascii\">\n";
  for (const auto& p : m.points) s += fmt::format("          {} {} {}\n", p.x(), p.y(), p.z());
  s += "        </DataArray>\n      </Points>\n      <Polys>\n";
  s += "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (const auto& p : m.polys) s += fmt::format("          {}\n", fmt::join(p, " "));
  s += "        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  size_t end = 0;
  std::vector<size_t> offsets;
  for (const auto& p : m.polys) offsets.push_back(end += p.size());
  for (size_t i = 0; i < offsets.size(); i += 10) {
    s += fmt::format("          {}\n",
                     fmt::join(offsets.begin() + static_cast<std::ptrdiff_t>(i),
                               offsets.begin() + static_cast<std::ptrdiff_t>(std::min(i + 10, offsets.size())), " "));
  }
  s += "        </DataArray>\n      </Polys>\n    </Piece>\n  </PolyData>\n</VTKFile>\n";
  return s;
}

}  // namespace

std::vector<VtkField> GeometryFields(const panel::Mesh& mesh) {
  VtkField area{"area_m2", {}, 1, Where::kCell}, normal{"normal", {}, 3, Where::kCell},
      diameter{"diameter_m", {}, 1, Where::kCell}, beach{"beach_weight", {}, 1, Where::kCell};
  bool has_beach = false;
  for (const auto& p : mesh.panels) {
    area.values.push_back(p.area_m2);
    normal.values.insert(normal.values.end(), {p.normal.x(), p.normal.y(), p.normal.z()});
    diameter.values.push_back(p.diameter_m);
    beach.values.push_back(p.beach_weight);
    has_beach = has_beach || p.beach_weight != 0;
  }
  std::vector<VtkField> out{std::move(area), std::move(normal), std::move(diameter)};
  if (has_beach) out.push_back(std::move(beach));
  return out;
}

std::expected<std::string, std::string> VtkText(const std::vector<VtkPart>& parts, VtkFormat format,
                                                const std::string& title) {
  auto m = Merge(parts);
  if (!m) return std::unexpected(m.error());
  return format == VtkFormat::kLegacy ? Legacy(*m, title) : Xml(*m, title);
}

std::expected<void, std::string> WriteVtk(const std::string& path, const std::vector<VtkPart>& parts,
                                          VtkFormat format, const std::string& title) {
  if (format == VtkFormat::kAuto) {
    format = path.size() >= 4 && path.compare(path.size() - 4, 4, ".vtk") == 0 ? VtkFormat::kLegacy : VtkFormat::kXml;
  }
  auto text = VtkText(parts, format, title);
  if (!text) return std::unexpected(path + ": " + text.error());
  std::ofstream f(path, std::ios::binary);
  f << *text;
  f.close();
  if (!f) return std::unexpected(path + ": cannot write the file");
  return {};
}

std::expected<void, std::string> WriteVtk(const std::string& path, const panel::Mesh& mesh,
                                          const std::vector<VtkField>& fields, VtkFormat format) {
  return WriteVtk(path, {VtkPart{&mesh, fields}}, format, mesh.name.empty() ? "shipsim panel mesh" : mesh.name);
}

}  // namespace shipsim::tools
