// Builders for the colonnade's pieces: each returns geometry in its own local
// frame (metres, +Y up, standing on y = 0 unless stated) for the layout to
// instance. Shapes are plain structs so the layout can read their sizes.
#pragma once

#include "mesh.hpp"

namespace scenegen {

// A classical column: square plinth, two base tori, a fluted shaft with
// entasis, a necking ring, a quarter-round echinus and a square abacus.
// Centred on the Y axis, from y = 0 to `height`.
struct ColumnShape {
  float height = 4.0f;
  float plinth_half_width = 0.48f;
  float plinth_height = 0.18f;
  float shaft_bottom_radius = 0.34f;
  float shaft_top_radius = 0.29f;
  int flutes = 20;
  float flute_depth = 0.022f;
  float abacus_half_width = 0.50f;
  float abacus_height = 0.18f;
  int segments = 96;        // around the axis, for the round mouldings
  int shaft_rings = 16;     // along the shaft, enough for the entasis curve
};
MeshData build_column(const ColumnShape& shape);

// A wall slab in the local XY plane, `2 * half_depth` thick along Z, pierced
// by a round-headed opening: vertical jambs from `bottom` to `spring`, then a
// semicircle of `opening_radius` centred at (0, spring). With spring ==
// bottom it is an arcade bay that rests on two columns; with a taller spring
// it is a gateway standing on the floor. A cornice caps it and a keystone
// marks the crown.
struct ArchedWallShape {
  float half_width = 1.5f;
  float half_depth = 0.3f;
  float bottom = 0.0f;
  float spring = 0.0f;
  float top = 2.0f;
  float opening_radius = 1.2f;
  int arc_segments = 64;
  float cornice_height = 0.3f;
  float cornice_overhang = 0.12f;  // beyond the faces (and the ends, if `cornice_caps_ends`)
  bool cornice_caps_ends = false;  // arcade bays abut, so their cornice stops at the ends
};
MeshData build_arched_wall(const ArchedWallShape& shape);
// Height of the opening's crown (the top of the semicircle).
inline float crown_height(const ArchedWallShape& shape) {
  return shape.spring + shape.opening_radius;
}

// A straight flight of `steps` slabs rising toward -Z: the lowest riser at
// z = 0, the top step's back edge at z = -steps * tread, width along X.
struct StairShape {
  int steps = 8;
  float rise = 0.15f;
  float tread = 0.45f;
  float half_width = 3.8f;
};
MeshData build_stairs(const StairShape& shape);

// Floor rectangle at y = 0 with UVs that repeat every `texture_period`
// metres and a +X tangent for the normal map.
MeshData build_floor(float half_x, float half_z, float texture_period);

// Round stone pedestal standing on y = 0; its top is at `pedestal_height`.
constexpr float pedestal_height = 1.05f;
MeshData build_pedestal();

// Amphora-like urn, `height` tall, standing on y = 0.
MeshData build_urn(float height);

// Hanging lantern: the origin is its suspension point, everything hangs
// below it. The frame is iron, the glass glows.
struct LanternParts {
  MeshData frame;
  MeshData glass;
};
constexpr float lantern_glass_center = -0.76f;  // below the suspension point
constexpr float lantern_bottom = -0.95f;
LanternParts build_lantern();

// Standing brazier: a bowl on a stem with a flame in it.
struct BrazierParts {
  MeshData bowl;
  MeshData flame;
};
constexpr float brazier_flame_top = 1.75f;
BrazierParts build_brazier();

}  // namespace scenegen
