// Panel meshes of the mean wetted body surface and of the free surface around it, in one include: the types and
// their frame (mesh_types.h), the analytic bodies (body_meshes.h), ship hulls from offsets (hull_mesh.h), the
// free surface (free_surface_mesh.h), quality checks (mesh_quality.h) and hydrostatics (hydrostatics.h).
#pragma once

#include "rt_core/panel/body_meshes.h"
#include "rt_core/panel/free_surface_mesh.h"
#include "rt_core/panel/hull_mesh.h"
#include "rt_core/panel/hull_offsets.h"
#include "rt_core/panel/hydrostatics.h"
#include "rt_core/panel/mesh_quality.h"
#include "rt_core/panel/mesh_types.h"
