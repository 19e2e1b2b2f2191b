// `shipsim panel mesh SHIP|BODY`: panel meshes of a body's mean wetted surface and of the free surface around it,
// their quality and the body's hydrostatics; writes them as VTK (ParaView), a PNG rendering and JSON.
//
// BODY: `hemisphere`, `box`, `wigley`, `cylinder` (vertical, truncated), or a ship file with a `hull_geometry:`
// section (its offsets file). Progress goes to stderr; with --json stdout is one JSON object and nothing else.
#pragma once

#include <expected>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rt_core/panel/mesh.h"
#include "tools/commands/command.h"

namespace shipsim::tools {

struct PanelMeshOptions {
  std::string body;                // hemisphere | box | wigley | cylinder | a ship file
  std::string out_dir = "out";
  bool json = false;
  std::string vtk_format = "xml";  // xml (.vtp) | legacy (.vtk)
  // panel density: `panels` per characteristic direction, or the generator's counts explicitly
  std::optional<int> panels, n_azimuth, n_polar, n_vertical, n_radial, n_length, n_girth, n_beam, n_depth;
  std::optional<int> n_end;  // ship: panels across a bluff end (the S-175's bulb cut at the FP, a transom); default 1
  // analytic bodies' dimensions [m]
  std::optional<double> radius_m, draft_over_radius, length_m, beam_m, draft_m;
  std::optional<std::vector<double>> wigley_c;  // c1, c2, c3
  // KG above the keel [m] (default: a ship file's, else at the waterline), water density, gravity
  std::optional<double> kg_m, rho_kgpm3, g_mps2;
  // free surface [m]; defaults from the characteristic length (1.5 and 0.5 of it, panels an eighth)
  std::optional<double> fs_distance_m, fs_panel_m, beach_width_m;
  // or the panel size from the shortest wavelength to resolve: lambda / panels_per_wavelength
  std::optional<double> shortest_wavelength_m;
  double panels_per_wavelength = 20;
  double fs_growth = 1.15;
  bool no_free_surface = false;
  // PNG: colour by none | area | diameter (body panels) | beach_weight (free surface); view azimuth, elevation
  std::string color_by = "none";
  std::vector<double> view_deg = {-60, 25};
  std::string png_fit = "all";     // all | body: fit the view to both meshes or to the body (free surface clipped)
  int png_width = 1200, png_height = 750;
};

// A bad input (unknown body, missing or invalid file, an option that does not apply, a nonsense number): exit 2;
// anything else that failed (a file that could not be written): exit 1.
struct PanelMeshError {
  int exit_code = 2;
  std::string message;       // without the "shipsim panel mesh: " prefix
  bool diagnostics = false;  // the message is config errors, one "FILE:LINE: KEY: message" a line, printed as is
};

struct PanelMeshResult {
  std::string name;        // file stem: the body's kind or the ship file's stem
  std::string kind;        // hemisphere | box | wigley | cylinder | ship
  std::string title;       // for people: the ship's name or the body and its dimensions
  panel::Mesh body, free_surface;  // free_surface empty with no_free_surface
  panel::MeshQuality quality;
  panel::Hydrostatics hydrostatics;
  double rho_kgpm3 = 1025, g_mps2 = 9.81, kg_m = 0, z_g_m = 0, draft_m = 0;
  panel::FreeSurfaceSpec fs_spec;
  nlohmann::json parameters;  // the body's dimensions and panel counts, as used
  nlohmann::json reference;   // exact values (analytic bodies) or the ship file's particulars; may be null
};

// Builds the meshes and hydrostatics; `progress` (may be empty) gets one line per step.
std::expected<PanelMeshResult, PanelMeshError> BuildPanelMesh(const PanelMeshOptions& opt,
                                                              const std::function<void(const std::string&)>& progress);

// The body's characteristic length a of ka: the radius of the hemisphere and the cylinder, the half-beam of the
// others. The Froude number's length: a ship's Lpp, the waterline's length of the other bodies (0: no waterline).
double CharacteristicLength(const PanelMeshResult& r);
double FroudeLength(const PanelMeshResult& r);

// BuildPanelMesh for the commands that go on to solve on the body: a failure is reported (its diagnostics as they
// are, else through `say`) and its exit code returned; the mesh-quality problems are passed to `say` as warnings.
std::expected<PanelMeshResult, int> BuildPanelBody(const PanelMeshOptions& opt,
                                                   const std::function<void(const std::string&)>& say);

// The --json object: hydrostatics (SI keys), panel counts, quality, parameters; `files` (may be null) as given.
nlohmann::json PanelMeshJson(const PanelMeshResult& r, const nlohmann::json& files);

// The subcommand: writes DIR/<name>_body.vtp (.vtk), <name>_fs.vtp, <name>_mesh.png, <name>_hydrostatics.json.
// Exit 0 ok, 2 bad input, 1 failed.
int PanelMeshMain(const PanelMeshOptions& opt);

// BODY (positional, required) and the body's options (panel density, dimensions, KG, water), shared by the `panel`
// subcommands.
void AddPanelBodyOptions(CLI::App* c, PanelMeshOptions* opt);

// Adds `mesh` under the `panel` group (tools/commands/panel_command.h).
CommandHandler AddPanelMeshCommand(CLI::App* panel);

}  // namespace shipsim::tools
