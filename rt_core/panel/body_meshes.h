// Meshes of the analytic bodies' mean wetted surfaces: hemisphere, box, truncated vertical cylinder, modified Wigley
// hull (frame and conventions: mesh_types.h). Each is a structured grid from the waterline down (row 0 touches
// z = 0), columns counter-clockwise seen from above. Bad dimensions or counts throw std::invalid_argument.
#pragma once

#include "rt_core/panel/mesh_types.h"

namespace shipsim::panel {

// Floating hemisphere of radius a, centre on the waterplane at the origin: n_azimuth panels around, n_polar from
// the waterline to the bottom pole (the ring at the pole is triangles). Waterline vertices first (row 0 touches
// z = 0).
Mesh MakeHemisphere(double radius_m, int n_azimuth, int n_polar);

// Rectangular box, waterplane length x beam, draft: sides and bottom, nx x ny x nz panels along x, y, z.
Mesh MakeBox(double length_m, double beam_m, double draft_m, int nx, int ny, int nz);

// Truncated vertical circular cylinder: side n_azimuth x n_vertical, flat bottom n_bottom_radial rings (the centre
// ring is triangles). vertical_growth > 1 grades the side panels geometrically from the waterline down (each panel
// that much taller than the one above: a deep cylinder resolved where the wave's e^{kz} is).
Mesh MakeVerticalCylinder(double radius_m, double draft_m, int n_azimuth, int n_vertical, int n_bottom_radial,
                          double vertical_growth = 1.0);

// Modified Wigley hull: y = (B/2) [(1 - zeta^2)(1 - xi^2)(1 + c1 xi^2 + c2 xi^4) + c3 zeta^2 (1 - zeta^8)(1 - xi^2)^4],
// xi = 2x/L, zeta = z/T (panel_method_reference.md 1c). c = (0,0,0) is the classical Wigley, (0.2,0,1) Wigley I.
struct WigleyForm {
  double length_m = 3.0, beam_m = 0.3, draft_m = 0.1875;
  double c1 = 0.2, c2 = 0.0, c3 = 1.0;
};
// n_length panels along, n_depth per side from the waterline to the keel; the two sides meet on the centreline at
// the stem, the stern post and the keel (a periodic grid).
Mesh MakeWigley(const WigleyForm& form, int n_length, int n_depth);
// The half-breadth y [m] of that form at xi = 2x/L in [-1, 1], zeta = z/T in [-1, 0] (negative where a form's
// coefficients make it so; MakeWigley clips to 0).
double WigleyHalfBreadth(const WigleyForm& form, double xi, double zeta);

}  // namespace shipsim::panel
