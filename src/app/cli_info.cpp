// `camanim info SCENE`: what a glTF file contains, as the renderer will see it:
// counts, world bounds and the file's cameras (text, or --json for tools).
#include <cmath>
#include <iostream>
#include <memory>
#include <string>

#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include "app/cli_common.hpp"
#include "app/commands.hpp"
#include "camanim/base/errors.hpp"
#include "camanim/base/text.hpp"
#include "camanim/scene/gltf_loader.hpp"

namespace camanim::app {

namespace {

struct InfoJob {
  std::string scene_file;
  int scene_index = -1;
  bool lenient = false;
  bool allow_outside_uris = false;
  bool json = false;
};

constexpr double kDegreesPerRadian = 57.295779513082320876798;

// Camera-to-world rotation as a unit quaternion (the loader keeps the camera
// frame orthonormal).
glm::dquat orientation(const SceneCamera& camera) {
  return glm::normalize(glm::quat_cast(glm::dmat3(camera.world_from_camera)));
}

std::string vec_text(const glm::dvec3& v) {
  return "(" + format_double(v.x) + ", " + format_double(v.y) + ", " + format_double(v.z) + ")";
}

std::string quat_text(const glm::dquat& q) {
  return "[" + format_double(q.x) + ", " + format_double(q.y) + ", " + format_double(q.z) + ", " +
         format_double(q.w) + "]";
}

nlohmann::json vec_json(const glm::dvec3& v) { return nlohmann::json::array({v.x, v.y, v.z}); }

nlohmann::json info_json(const Scene& scene) {
  nlohmann::json out;
  out["scene"] = scene.source;
  out["triangles"] = {{"unique", scene.unique_triangle_count()},
                      {"instanced", scene.instanced_triangle_count()}};
  out["meshes"] = scene.meshes.size();
  out["primitives"] = scene.primitive_count();
  out["instances"] = scene.instances.size();
  out["materials"] = scene.materials.size();
  out["textures"] = scene.images.size();
  out["lights"] = scene.lights.size();
  out["cameras"] = scene.cameras.size();
  out["bounds"] = {{"min", vec_json(scene.world_bounds.lower)}, {"max", vec_json(scene.world_bounds.upper)}};
  nlohmann::json cameras = nlohmann::json::array();
  for (std::size_t i = 0; i < scene.cameras.size(); ++i) {
    const SceneCamera& camera = scene.cameras[i];
    const glm::dquat q = orientation(camera);
    nlohmann::json entry = {{"index", i},
                            {"name", camera.name},
                            {"node", camera.node},
                            {"type", camera.perspective ? "perspective" : "orthographic"},
                            {"position", vec_json(glm::dvec3(camera.world_from_camera[3]))},
                            {"orientation", {q.x, q.y, q.z, q.w}},
                            {"znear", camera.znear},
                            {"zfar", camera.zfar}};
    if (camera.perspective) {
      entry["yfov_degrees"] = camera.yfov * kDegreesPerRadian;
      entry["aspect_ratio"] = camera.aspect_ratio;
    } else {
      entry["xmag"] = camera.xmag;
      entry["ymag"] = camera.ymag;
    }
    cameras.push_back(std::move(entry));
  }
  out["camera_list"] = std::move(cameras);
  nlohmann::json animations = nlohmann::json::array();
  for (std::size_t a = 0; a < scene.animation.clips.size(); ++a) {
    const AnimationClip& clip = scene.animation.clips[a];
    animations.push_back({{"index", a},
                          {"name", clip.name},
                          {"node_channels", clip.channels.size()},
                          {"weight_channels", clip.weight_channels},
                          {"start", clip.start},
                          {"end", clip.end}});
  }
  out["animations"] = std::move(animations);
  out["not_played"] = scene.animation.unsupported;
  out["warnings"] = scene.warnings;
  return out;
}

void print_info_text(const Scene& scene, std::ostream& out) {
  const Bounds& bounds = scene.world_bounds;
  out << "scene: " << scene.source << '\n'
      << "triangles: " << scene.unique_triangle_count() << " unique, " << scene.instanced_triangle_count()
      << " instanced\n"
      << "meshes: " << scene.meshes.size() << " (" << count_of(scene.primitive_count(), "primitive") << ", "
      << count_of(scene.instances.size(), "instance") << ")\n"
      << "materials: " << scene.materials.size() << '\n'
      << "textures: " << scene.images.size() << '\n'
      << "lights: " << scene.lights.size() << '\n'
      << "cameras: " << scene.cameras.size() << '\n'
      << "bounds: min " << vec_text(bounds.lower) << " max " << vec_text(bounds.upper) << " size "
      << vec_text(bounds.upper - bounds.lower) << " (at rest)\n"
      << "animations: " << scene.animation.clips.size() << '\n';
  for (std::size_t a = 0; a < scene.animation.clips.size(); ++a) {
    const AnimationClip& clip = scene.animation.clips[a];
    out << "animation " << a << " \"" << clip.name << "\": " << count_of(clip.channels.size(), "node channel");
    if (!clip.channels.empty()) out << ", " << format_double(clip.start) << " to " << format_double(clip.end) << " s";
    if (clip.weight_channels > 0) out << ", " << count_of(clip.weight_channels, "morph-weight channel") << " (not played)";
    out << '\n';
  }
  for (const std::string& line : scene.animation.unsupported) out << "not played: " << line << '\n';
  for (std::size_t i = 0; i < scene.cameras.size(); ++i) {
    const SceneCamera& camera = scene.cameras[i];
    out << "camera " << i << " \"" << camera.name << "\" (node " << camera.node << "): ";
    if (camera.perspective) {
      out << "perspective, yfov " << format_double(camera.yfov * kDegreesPerRadian) << " deg";
    } else {
      out << "orthographic, xmag " << format_double(camera.xmag) << ", ymag " << format_double(camera.ymag);
    }
    out << ", position " << vec_text(glm::dvec3(camera.world_from_camera[3])) << ", orientation [x,y,z,w] "
        << quat_text(orientation(camera)) << '\n';
  }
}

}  // namespace

void add_info_command(CLI::App& app, CommandAction& action) {
  auto job = std::make_shared<InfoJob>();
  CLI::App* command = app.add_subcommand(
      "info", "Print a glTF scene's triangle, mesh, material, texture, light and camera counts, "
              "world bounds and cameras");
  command->add_option("SCENE", job->scene_file, "glTF 2.0 file (.gltf or .glb)")->required();
  command->add_option("--scene", job->scene_index, "Scene N of the file (default: its default scene)")
      ->check(CLI::NonNegativeNumber);
  command->add_flag("--lenient", job->lenient,
                    "Missing or unreadable textures become warnings (the texture is dropped)");
  command->add_flag("--allow-outside-uris", job->allow_outside_uris,
                    "Let the scene's buffers and images lie outside its folder");
  command->add_flag("--json", job->json, "Print one JSON object instead of text");
  command->footer(
      "Cameras are listed camera-to-world: position, and orientation as a quaternion [x,y,z,w]; "
      "yfov in degrees. Warnings go to stderr. Exit codes: 0 ok, 2 bad input.");
  command->callback([job, &action] {
    action = [job] {
      GltfLoadOptions options;
      options.scene_index = job->scene_index;
      options.lenient = job->lenient;
      options.allow_outside_uris = job->allow_outside_uris;
      const Scene scene = load_gltf(job->scene_file, options);
      print_warnings(scene.warnings);
      if (job->json) {
        std::cout << info_json(scene).dump(2) << '\n';
      } else {
        print_info_text(scene, std::cout);
      }
      std::cout.flush();
      if (!std::cout) throw OutputError("standard output: write failed");
      return static_cast<int>(ExitCode::ok);
    };
  });
}

}  // namespace camanim::app
