#include "colonnade.hpp"

#include "architecture.hpp"
#include "textures.hpp"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <string>

namespace scenegen {

namespace {

// --- layout (metres; glTF axes: +Y up, the hall runs along Z) -------------------
// The visitor enters at z = +20 (the open end) and walks toward -Z, to the
// stairs and the dais at the far end.
constexpr float kHallHalfWidth = 8.0f;   // floor, x in [-8, 8]
constexpr float kHallHalfLength = 20.0f;  // floor, z in [-20, 20]
constexpr float kWallInnerX = 7.8f;
constexpr float kWallThickness = 0.4f;
constexpr float kSideWallHeight = 5.0f;
constexpr float kBackWallHeight = 7.0f;

constexpr float kColumnRowX = 4.5f;  // two rows at x = +-4.5: a 9 m wide nave
constexpr float kColumnSpacing = 3.0f;
constexpr float kFirstColumnZ = -9.0f;
constexpr int kColumnsPerRow = 10;  // z = -9 ... 18

constexpr float kGatewayZ = 7.5f;  // between the columns at z = 6 and z = 9

constexpr float kDaisFrontZ = -13.6f;
constexpr float kDaisHeight = 1.2f;
constexpr float kStairsFrontZ = -10.0f;  // 8 steps of 0.45 m reach the dais

constexpr float kFloorTexturePeriod = 4.0f;  // metres covered by one floor texture
constexpr int kFloorTexturePixels = 1024;    // 256 px per metre
constexpr int kFloorTilesPerTexture = 4;     // 1 m tiles

glm::quat yaw(float degrees) { return glm::angleAxis(glm::radians(degrees), glm::vec3(0, 1, 0)); }

Mesh single_material_mesh(std::string name, MeshData geometry, int material) {
  return {std::move(name), {{std::move(geometry), material}}};
}

// --- materials ---------------------------------------------------------------------

struct Materials {
  int floor_marble, ground, column_stone, arcade_stone, wall_plaster, stair_marble;
  int granite, gold, copper, chrome, iron, lantern_glow, flame_glow, strip_glow;
};

Material plain(std::string name, glm::vec3 base_color, float roughness, float metallic = 0.0f) {
  Material material;
  material.name = std::move(name);
  material.base_color = base_color;
  material.roughness = roughness;
  material.metallic = metallic;
  return material;
}

Material glowing(std::string name, glm::vec3 emissive, float strength) {
  Material material = plain(std::move(name), {0.9f, 0.85f, 0.8f}, 0.5f);
  material.emissive = emissive;
  material.emissive_strength = strength;
  return material;
}

int add_floor_material(Scene& scene) {
  const FloorTextures textures = make_floor_textures(kFloorTexturePixels, kFloorTilesPerTexture);
  const auto add_image = [&](std::string name, const RgbImage& image) {
    scene.images.push_back({std::move(name), encode_png(image)});
    return int(scene.images.size() - 1);
  };
  Material floor = plain("floor_marble_tiles", glm::vec3(1.0f), 1.0f);
  floor.base_color_image = add_image("floor_base_color", textures.base_color);
  floor.metallic_roughness_image = add_image("floor_metallic_roughness", textures.metallic_roughness);
  floor.normal_image = add_image("floor_normal", textures.normal);
  return scene.add_material(floor);
}

// Metal colours are the usual measured F0 values (linear RGB).
Materials add_materials(Scene& scene) {
  Materials m{};
  m.floor_marble = add_floor_material(scene);
  m.ground = scene.add_material(plain("ground_gravel", {0.36f, 0.33f, 0.27f}, 0.95f));
  m.column_stone = scene.add_material(plain("column_travertine", {0.80f, 0.74f, 0.62f}, 0.55f));
  m.arcade_stone = scene.add_material(plain("arcade_sandstone", {0.72f, 0.58f, 0.42f}, 0.75f));
  m.wall_plaster = scene.add_material(plain("wall_plaster_ochre", {0.66f, 0.38f, 0.22f}, 0.9f));
  m.stair_marble = scene.add_material(plain("stair_white_marble", {0.85f, 0.84f, 0.80f}, 0.3f));
  m.granite = scene.add_material(plain("pedestal_granite", {0.05f, 0.05f, 0.06f}, 0.25f));
  m.gold = scene.add_material(plain("polished_gold", {1.0f, 0.766f, 0.336f}, 0.12f, 1.0f));
  m.copper = scene.add_material(plain("polished_copper", {0.955f, 0.638f, 0.538f}, 0.22f, 1.0f));
  m.chrome = scene.add_material(plain("mirror_chrome", {0.549f, 0.556f, 0.554f}, 0.04f, 1.0f));
  m.iron = scene.add_material(plain("wrought_iron", {0.10f, 0.10f, 0.11f}, 0.55f, 1.0f));
  m.lantern_glow = scene.add_material(glowing("lantern_glow", {1.0f, 0.72f, 0.42f}, 6.0f));
  m.flame_glow = scene.add_material(glowing("brazier_flame", {1.0f, 0.45f, 0.12f}, 10.0f));
  m.strip_glow = scene.add_material(glowing("glow_strip", {0.55f, 0.80f, 1.0f}, 4.0f));
  return m;
}

// --- architecture ------------------------------------------------------------------

void add_floor_walls_and_ground(Scene& scene, const Materials& m) {
  scene.add_mesh_instance(
      "floor",
      scene.add_mesh(single_material_mesh(
          "floor", build_floor(kHallHalfWidth, kHallHalfLength, kFloorTexturePeriod), m.floor_marble)),
      glm::vec3(0.0f));

  // Ground outside the courtyard, a little lower so it never competes with
  // the floor; seen through the open end and in the view back.
  MeshData ground;
  add_box(ground, {-60.0f, -0.12f, -60.0f}, {60.0f, -0.02f, 60.0f}, kNegY);
  scene.add_mesh_instance("ground", scene.add_mesh(single_material_mesh("ground", ground, m.ground)),
                          glm::vec3(0.0f));

  const float half_thickness = 0.5f * kWallThickness;
  MeshData side_wall;
  add_box(side_wall, {-half_thickness, 0.0f, -kHallHalfLength - kWallThickness},
          {half_thickness, kSideWallHeight, kHallHalfLength}, kNegY);
  // A stone cornice along the top of each wall gives the plain plaster an
  // edge against the sky.
  const float cornice_overhang = 0.15f;
  MeshData side_cornice;
  add_box(side_cornice, {-half_thickness - cornice_overhang, kSideWallHeight, -kHallHalfLength - kWallThickness},
          {half_thickness + cornice_overhang, kSideWallHeight + 0.25f, kHallHalfLength}, kNegY);
  const int side_wall_mesh =
      scene.add_mesh({"side_wall", {{side_wall, m.wall_plaster}, {side_cornice, m.arcade_stone}}});
  const float wall_center_x = kWallInnerX + half_thickness;
  scene.add_mesh_instance("wall_west", side_wall_mesh, {-wall_center_x, 0.0f, 0.0f});
  scene.add_mesh_instance("wall_east", side_wall_mesh, {wall_center_x, 0.0f, 0.0f});

  MeshData back_wall;
  add_box(back_wall, {-kWallInnerX, 0.0f, -kHallHalfLength - kWallThickness},
          {kWallInnerX, kBackWallHeight, -kHallHalfLength}, kNegY);
  MeshData back_cornice;
  add_box(back_cornice, {-kWallInnerX, kBackWallHeight, -kHallHalfLength - kWallThickness - cornice_overhang},
          {kWallInnerX, kBackWallHeight + 0.25f, -kHallHalfLength + cornice_overhang}, kNegY);
  scene.add_mesh_instance(
      "wall_back", scene.add_mesh({"back_wall", {{back_wall, m.wall_plaster}, {back_cornice, m.arcade_stone}}}),
      glm::vec3(0.0f));
}

ArchedWallShape arcade_bay_shape(const ColumnShape& column) {
  ArchedWallShape bay;
  bay.half_width = 0.5f * kColumnSpacing;  // centre to centre of two columns
  bay.half_depth = 0.3f;                   // sits within the 1 m abacus
  bay.bottom = bay.spring = column.height;
  bay.top = column.height + 2.0f;
  bay.opening_radius = bay.half_width - 0.3f;  // springs from the abacus
  return bay;
}

// Two rows of columns joined by round arches. Every column is one mesh and
// every bay another, each instanced many times.
void add_colonnades(Scene& scene, const Materials& m) {
  const ColumnShape column;
  const int column_mesh = scene.add_mesh(single_material_mesh("column", build_column(column), m.column_stone));
  const ArchedWallShape bay = arcade_bay_shape(column);
  const int bay_mesh = scene.add_mesh(single_material_mesh("arcade_bay", build_arched_wall(bay), m.arcade_stone));

  const LanternParts lantern = build_lantern();
  const int lantern_mesh = scene.add_mesh({"lantern", {{lantern.frame, m.iron}, {lantern.glass, m.lantern_glow}}});
  const float lantern_hook_y = crown_height(bay) - 0.10f;  // the keystone's underside

  for (const float side : {-1.0f, 1.0f}) {
    const std::string row = side < 0 ? "west" : "east";
    for (int i = 0; i < kColumnsPerRow; ++i) {
      const float z = kFirstColumnZ + kColumnSpacing * float(i);
      scene.add_mesh_instance("column_" + row + "_" + std::to_string(i), column_mesh, {side * kColumnRowX, 0.0f, z});
      if (i + 1 == kColumnsPerRow) continue;
      // Bays are built in their XY plane; a quarter turn lines them up along Z.
      const float bay_z = z + 0.5f * kColumnSpacing;
      scene.add_mesh_instance("arcade_" + row + "_" + std::to_string(i), bay_mesh,
                              {side * kColumnRowX, 0.0f, bay_z}, yaw(90.0f));
      scene.add_mesh_instance("lantern_" + row + "_" + std::to_string(i), lantern_mesh,
                              {side * kColumnRowX, lantern_hook_y, bay_z});
    }
  }
}

// A freestanding gateway across the nave: the fly-through passes under it.
void add_gateway(Scene& scene, const Materials& m) {
  ArchedWallShape gateway;
  gateway.half_width = 3.4f;
  gateway.half_depth = 0.5f;
  gateway.bottom = 0.0f;
  gateway.spring = 3.0f;
  gateway.top = 6.0f;
  gateway.opening_radius = 1.7f;
  gateway.cornice_caps_ends = true;
  scene.add_mesh_instance("gateway",
                          scene.add_mesh(single_material_mesh("gateway", build_arched_wall(gateway), m.arcade_stone)),
                          {0.0f, 0.0f, kGatewayZ});
}

void add_stairs_and_dais(Scene& scene, const Materials& m) {
  MeshData dais;
  add_box(dais, {-kWallInnerX, 0.0f, -kHallHalfLength}, {kWallInnerX, kDaisHeight, kDaisFrontZ},
          kNegY | kNegZ | kNegX | kPosX);
  scene.add_mesh_instance("dais", scene.add_mesh(single_material_mesh("dais", dais, m.stair_marble)),
                          glm::vec3(0.0f));

  const StairShape stairs;
  scene.add_mesh_instance("stairs",
                          scene.add_mesh(single_material_mesh("stairs", build_stairs(stairs), m.stair_marble)),
                          {0.0f, 0.0f, kStairsFrontZ});
}

// Polished metal on dark pedestals along the nave, and an urn on the dais.
void add_ornaments(Scene& scene, const Materials& m) {
  const int pedestal_mesh = scene.add_mesh(single_material_mesh("pedestal", build_pedestal(), m.granite));

  const glm::vec3 sphere_spot(-2.4f, 0.0f, 0.0f);
  const float sphere_radius = 0.42f;
  MeshData sphere;
  add_sphere(sphere, glm::vec3(0.0f), sphere_radius, 96, 48);
  scene.add_mesh_instance("pedestal_gold_sphere", pedestal_mesh, sphere_spot);
  scene.add_mesh_instance("gold_sphere", scene.add_mesh(single_material_mesh("gold_sphere", sphere, m.gold)),
                          sphere_spot + glm::vec3(0.0f, pedestal_height + sphere_radius, 0.0f));

  // The torus stands on edge (ring in a vertical plane), turned toward the
  // approaching camera.
  const glm::vec3 torus_spot(2.4f, 0.0f, -3.5f);
  const float torus_major = 0.36f, torus_minor = 0.12f;
  MeshData torus;
  add_torus(torus, glm::vec3(0.0f), torus_major, torus_minor, 128, 48);
  const glm::quat stand_on_edge = glm::angleAxis(glm::radians(90.0f), glm::vec3(1, 0, 0));
  scene.add_mesh_instance("pedestal_chrome_torus", pedestal_mesh, torus_spot);
  scene.add_mesh_instance("chrome_torus", scene.add_mesh(single_material_mesh("chrome_torus", torus, m.chrome)),
                          torus_spot + glm::vec3(0.0f, pedestal_height + torus_major + torus_minor, 0.0f),
                          yaw(-35.0f) * stand_on_edge);

  scene.add_mesh_instance("copper_urn",
                          scene.add_mesh(single_material_mesh("copper_urn", build_urn(1.6f), m.copper)),
                          {0.0f, kDaisHeight, -17.5f});
}

constexpr float kBrazierX = 3.0f;
constexpr float kBrazierZ = -15.5f;

void add_braziers(Scene& scene, const Materials& m) {
  const BrazierParts brazier = build_brazier();
  const int mesh = scene.add_mesh({"brazier", {{brazier.bowl, m.copper}, {brazier.flame, m.flame_glow}}});
  scene.add_mesh_instance("brazier_west", mesh, {-kBrazierX, kDaisHeight, kBrazierZ});
  scene.add_mesh_instance("brazier_east", mesh, {kBrazierX, kDaisHeight, kBrazierZ});
}

// Thin glowing strips: along the foot of both side walls, and on the dais
// front either side of the stairs.
void add_glow_strips(Scene& scene, const Materials& m) {
  const float wall_strip_half_length = 0.5f * (kHallHalfLength - kDaisFrontZ);
  MeshData wall_strip;
  add_box(wall_strip, {-0.03f, 0.0f, -wall_strip_half_length}, {0.03f, 0.05f, wall_strip_half_length}, kNegY);
  const int wall_strip_mesh = scene.add_mesh(single_material_mesh("wall_glow_strip", wall_strip, m.strip_glow));
  const float strip_z = 0.5f * (kHallHalfLength + kDaisFrontZ);
  scene.add_mesh_instance("glow_strip_west", wall_strip_mesh, {-(kWallInnerX - 0.03f), 0.0f, strip_z});
  scene.add_mesh_instance("glow_strip_east", wall_strip_mesh, {kWallInnerX - 0.03f, 0.0f, strip_z});

  const StairShape stairs;
  const float inner_x = stairs.half_width + 0.1f, outer_x = kWallInnerX - 0.1f;
  MeshData dais_strip;
  add_box(dais_strip, {-0.5f * (outer_x - inner_x), -0.03f, 0.0f}, {0.5f * (outer_x - inner_x), 0.03f, 0.02f}, kNegZ);
  const int dais_strip_mesh = scene.add_mesh(single_material_mesh("dais_glow_strip", dais_strip, m.strip_glow));
  const float center_x = 0.5f * (inner_x + outer_x);
  scene.add_mesh_instance("glow_strip_dais_west", dais_strip_mesh, {-center_x, kDaisHeight - 0.15f, kDaisFrontZ});
  scene.add_mesh_instance("glow_strip_dais_east", dais_strip_mesh, {center_x, kDaisHeight - 0.15f, kDaisFrontZ});
}

// --- lights and camera ---------------------------------------------------------------

void add_light_node(Scene& scene, Light light, glm::vec3 position, glm::quat rotation = glm::quat(1, 0, 0, 0)) {
  Node node;
  node.name = light.name;
  node.translation = position;
  node.rotation = rotation;
  node.light = scene.add_light(std::move(light));
  scene.nodes.push_back(std::move(node));
}

void add_lights(Scene& scene) {
  // Afternoon sun from high on the east, ahead of a visitor walking in: the
  // east arcade's shadow falls across the nave floor, cut by the arches.
  const float elevation = glm::radians(52.0f);
  const glm::vec3 horizontal = glm::normalize(glm::vec3(-0.75f, 0.0f, 0.66f));
  const glm::vec3 sun_travel(std::cos(elevation) * horizontal.x, -std::sin(elevation),
                             std::cos(elevation) * horizontal.z);
  add_light_node(scene, {"sun", LightType::directional, {1.0f, 0.96f, 0.90f}, 4.0f},
                 {0.0f, 30.0f, 0.0f}, rotation_looking_along(sun_travel));

  // Point lights just below a few lanterns (below, not inside, so the glass
  // never shadows its own light), and above the braziers' flames.
  const ColumnShape column;
  const float lantern_light_y = crown_height(arcade_bay_shape(column)) - 0.10f + lantern_bottom - 0.10f;
  for (const int bay : {1, 4, 7}) {
    const float z = kFirstColumnZ + kColumnSpacing * (float(bay) + 0.5f);
    for (const float side : {-1.0f, 1.0f}) {
      const std::string name = std::string("lantern_light_") + (side < 0 ? "west_" : "east_") + std::to_string(bay);
      add_light_node(scene, {name, LightType::point, {1.0f, 0.75f, 0.45f}, 20.0f},
                     {side * kColumnRowX, lantern_light_y, z});
    }
  }
  for (const float side : {-1.0f, 1.0f}) {
    add_light_node(scene,
                   {side < 0 ? "brazier_light_west" : "brazier_light_east", LightType::point,
                    {1.0f, 0.55f, 0.25f}, 30.0f},
                   {side * kBrazierX, kDaisHeight + brazier_flame_top + 0.2f, kBrazierZ});
  }
}

// The camera where the default fly-through (paths/flythrough.json) starts.
void add_camera(Scene& scene) {
  scene.camera = {"entrance_view", 50.0, 16.0f / 9.0f, 0.05f, 500.0f};
  Node node;
  node.name = "entrance_camera";
  node.translation = {0.0f, 1.7f, 17.5f};
  node.rotation = rotation_looking_along(glm::vec3(0.0f, 2.22f, 7.51f) - node.translation);
  node.camera = true;
  scene.nodes.push_back(std::move(node));
}

}  // namespace

Scene build_colonnade_scene() {
  Scene scene;
  scene.name = "colonnade";
  const Materials materials = add_materials(scene);
  add_floor_walls_and_ground(scene, materials);
  add_colonnades(scene, materials);
  add_gateway(scene, materials);
  add_stairs_and_dais(scene, materials);
  add_ornaments(scene, materials);
  add_braziers(scene, materials);
  add_glow_strips(scene, materials);
  add_lights(scene);
  add_camera(scene);
  return scene;
}

}  // namespace scenegen
