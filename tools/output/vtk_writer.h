// Panel meshes (rt_core/panel/mesh.h) and fields on them as VTK polydata, for ParaView and VisIt: the XML
// PolyData format (`.vtp`, ASCII data arrays) or the legacy ASCII format (`.vtk`). A quadrilateral panel is written
// as a 4-vertex polygon, a triangle (v[3] == v[2], or any repeated neighbouring vertex) as a 3-vertex one.
//
// Fields are per panel (cell data) or per vertex (point data), any number of components, stored panel- or
// vertex-major: values[i * components + c]. The solver adds its own (pressure, potential, wave elevation) next to
// the geometric ones of GeometryFields().
#pragma once

#include <expected>
#include <string>
#include <vector>

#include "rt_core/panel/mesh.h"

namespace shipsim::tools {

struct VtkField {
  enum class Where { kCell, kPoint };
  std::string name;            // no white space (the legacy format forbids it); unique within a file
  std::vector<double> values;  // size: (panels or vertices) * components; finite
  int components = 1;          // 1 scalar, 3 vector, any other count a plain array
  Where where = Where::kCell;
};

// area_m2, normal (3 components), diameter_m, and beach_weight when the mesh has a numerical beach.
std::vector<VtkField> GeometryFields(const panel::Mesh& mesh);

// One mesh with its fields. Several parts (a body and its free surface) go into one polydata: their vertices and
// panels concatenated, a cell field `part` (0, 1, ...) added, and a field some part lacks filled with zeros there
// (parts that have it must agree on its components and association).
struct VtkPart {
  const panel::Mesh* mesh = nullptr;
  std::vector<VtkField> fields;
};

enum class VtkFormat {
  kAuto,    // from the path's extension: `.vtk` legacy, anything else XML
  kXml,     // VTKFile type="PolyData" (`.vtp`)
  kLegacy,  // "# vtk DataFile Version 3.0", ASCII, DATASET POLYDATA (`.vtk`)
};

// The file's text. Errors (a field of the wrong size, a bad name, a non-finite value, an empty mesh) name the
// part and the field.
std::expected<std::string, std::string> VtkText(const std::vector<VtkPart>& parts, VtkFormat format,
                                                const std::string& title = "shipsim panel mesh");

// Writes VtkText() to `path`; errors as above or the file that could not be written.
std::expected<void, std::string> WriteVtk(const std::string& path, const std::vector<VtkPart>& parts,
                                          VtkFormat format = VtkFormat::kAuto,
                                          const std::string& title = "shipsim panel mesh");
std::expected<void, std::string> WriteVtk(const std::string& path, const panel::Mesh& mesh,
                                          const std::vector<VtkField>& fields, VtkFormat format = VtkFormat::kAuto);

}  // namespace shipsim::tools
