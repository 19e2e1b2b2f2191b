// Ship hulls from their offsets: the mean wetted hull cut at the draft (frame and conventions: mesh_types.h).
#pragma once

#include "rt_core/panel/hull_offsets.h"
#include "rt_core/panel/mesh_types.h"

namespace shipsim::panel {

// Mean wetted hull below z_base = draft (even keel): n_length panels along the ship, n_girth per side from the
// waterline down to the keel; both sides (port and starboard). Sections are interpolated linearly in x between
// the given ones and re-sampled by girth length. Errors (too few sections, a section that does not reach the
// draft) are reported by throwing std::invalid_argument naming the section (off the real-time path).
// Stations: every given section is a station when n_length allows (the others are spread to even out the panel
// lengths), so the mesh follows the ruled surface between the sections exactly; across the girth the panels are
// chords, so the volume converges from below as n_girth grows. A section whose keel lies above the draft is dry:
// the wetted hull then ends where the keel line crosses the draft. An end section with wetted area (a transom, or
// the bluff section at the FP of a table that stops there) is closed by a flat patch of panels after the grid,
// end_columns panels across (their vertices evenly spaced on the section's chords, so the patch is the same plane
// and the volume does not change); an end of zero breadth closes on the centreline and the grid is then periodic.
// One panel across (the default, the mesh of the Capytaine peer data) cannot resolve the flow round such an end in
// beam seas, where it carries most of the near-field surge drift (docs/seakeeping.md, "The bluff bow face").
Mesh MakeShipHull(const HullOffsets& offsets, double draft_m, int n_length, int n_girth, int end_columns = 1);

}  // namespace shipsim::panel
