// camanim_scenegen: writes camanim's default scene, scenes/colonnade.glb.
// Exit codes: 0 written, 2 bad usage or the output exists (without --force),
// 3 the scene could not be built or written.
#include "colonnade.hpp"
#include "glb_writer.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>

int main(int argc, char** argv) {
  CLI::App app{
      "Generate camanim's default scene (a colonnaded courtyard) as a binary glTF file.\n"
      "The output is byte-identical on every run."};
  std::string output_path;
  bool force = false;
  bool quiet = false;
  app.add_option("-o,--output", output_path, "GLB file to write, e.g. scenes/colonnade.glb")->required();
  app.add_flag("--force", force, "Overwrite the output file if it exists");
  app.add_flag("-q,--quiet", quiet, "Do not print the scene summary");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    const int code = app.exit(error);
    return code == 0 ? 0 : 2;
  }

  if (std::filesystem::exists(output_path) && !force) {
    std::fprintf(stderr, "camanim_scenegen: '%s' exists; pass --force to overwrite it\n", output_path.c_str());
    return 2;
  }
  try {
    const scenegen::Scene scene = scenegen::build_colonnade_scene();
    const std::vector<unsigned char> glb = scenegen::encode_glb(scene);
    scenegen::write_file(output_path, glb);
    if (!quiet) {
      std::size_t texture_bytes = 0;
      for (const auto& image : scene.images) texture_bytes += image.png.size();
      std::printf("wrote %s: %zu bytes (%zu in %zu PNG textures)\n", output_path.c_str(), glb.size(),
                  texture_bytes, scene.images.size());
      std::printf("meshes %zu, nodes %zu, materials %zu, lights %zu\n", scene.meshes.size(),
                  scene.nodes.size(), scene.materials.size(), scene.lights.size());
      std::printf("triangles: %zu unique, %zu instanced\n", scene.unique_triangle_count(),
                  scene.instanced_triangle_count());
    }
  } catch (const std::exception& error) {
    std::fprintf(stderr, "camanim_scenegen: %s\n", error.what());
    return 3;
  }
  return 0;
}
