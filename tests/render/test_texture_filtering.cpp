// Texture level of detail: mip pyramids keep the mean (in linear light for sRGB),
// a known footprint picks the expected level and anisotropy, camera footprints
// have the analytic size on a plane, and KHR_texture_transform scales them.
#include <catch2/catch.hpp>

#include <cmath>

#include "camanim/camera/look_at.hpp"
#include "camanim/image/mip_pyramid.hpp"
#include "camanim/image/srgb.hpp"
#include "camanim/render/ray_footprint.hpp"
#include "camanim/render/surface.hpp"
#include "camanim/render/texture_sampler.hpp"
#include "test_scenes.hpp"

using namespace camanim;
using namespace camanim::render;

namespace {

// A size x size checker of `square`-texel squares, black and white.
TextureImage checker_image(int size, int square) {
  TextureImage image;
  image.width = image.height = size;
  image.name = "checker";
  image.rgba.resize(static_cast<std::size_t>(size * size * 4));
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const std::uint8_t value = ((x / square + y / square) % 2) ? 255 : 0;
      std::uint8_t* texel = &image.rgba[static_cast<std::size_t>((y * size + x) * 4)];
      texel[0] = texel[1] = texel[2] = value;
      texel[3] = 255;
    }
  return image;
}

Scene checker_scene(int size, int square) {
  Scene scene;
  scene.images.push_back(checker_image(size, square));
  Material material;
  material.base_color_texture.image = 0;
  scene.materials.push_back(material);
  return scene;
}

}  // namespace

TEST_CASE("texture lod: a known footprint picks the expected level and probes", "[unit][texture]") {
  SECTION("isotropic footprints") {
    const LodChoice four = choose_lod({4.0f, 0.0f}, {0.0f, 4.0f});
    CHECK_FALSE(four.magnified);
    CHECK(four.probes == 1);
    CHECK(four.lod == Approx(2.0f));
    CHECK(choose_lod({0.0f, 16.0f}, {16.0f, 0.0f}).lod == Approx(4.0f));
    const LodChoice diagonal = choose_lod({2.0f, 2.0f}, {-2.0f, 2.0f});
    CHECK(diagonal.lod == Approx(std::log2(std::sqrt(8.0f))));
  }
  SECTION("magnification: at most one texel keeps level 0 and the magnification filter") {
    const LodChoice half = choose_lod({0.5f, 0.0f}, {0.0f, 0.5f});
    CHECK(half.magnified);
    CHECK(half.lod == 0.0f);
    CHECK(half.probes == 1);
    CHECK(choose_lod({0.0f, 0.0f}, {0.0f, 0.0f}).magnified);
  }
  SECTION("anisotropic footprints probe along the major axis") {
    const LodChoice stretched = choose_lod({0.0f, 16.0f}, {2.0f, 0.0f});
    CHECK(stretched.probes == 8);
    CHECK(stretched.lod == Approx(1.0f));  // 16 / 8 texels per probe
    CHECK(stretched.major_axis == glm::vec2(0.0f, 16.0f));
    const LodChoice grazing = choose_lod({64.0f, 0.0f}, {0.0f, 1.0f});
    CHECK(grazing.probes == kMaxAnisotropy);
    CHECK(grazing.lod == Approx(3.0f));  // capped anisotropy: 64 / 8
    CHECK(choose_lod({3.0f, 0.0f}, {0.0f, 0.25f}).probes == 3);  // never more probes than texels
    CHECK(choose_lod({0.0f, 16.0f}, {2.0f, 0.0f}, 1).lod == Approx(4.0f));
  }
}

TEST_CASE("texture lod: mip levels average in linear light and keep odd sizes exact", "[unit][texture]") {
  const TextureImage checker = checker_image(4, 1);
  CHECK(mip_level_count(4, 4) == 3);
  CHECK(mip_level_count(5, 3) == 3);
  CHECK(mip_level_count(1, 1) == 1);
  const MipPyramid srgb(checker, true), raw(checker, false);
  REQUIRE(srgb.level_count() == 3);
  const MipLevel coarsest = srgb.level(2);
  CHECK(coarsest.width == 1);
  CHECK(coarsest.height == 1);
  // Half black, half white: linear 0.5, stored sRGB-encoded (188), not 128.
  CHECK(static_cast<int>(coarsest.rgba[0]) == static_cast<int>(std::lround(srgb_oetf(0.5f) * 255.0f)));
  CHECK(static_cast<int>(coarsest.rgba[3]) == 255);
  CHECK(static_cast<int>(raw.level(2).rgba[0]) == 128);
  CHECK(srgb.level(0).rgba == checker.rgba.data());  // level 0 is the texture itself

  // 3 x 3 with one white texel: level 1 is 1 x 1 and exactly its area share.
  TextureImage odd;
  odd.width = odd.height = 3;
  odd.rgba.assign(36, 0);
  for (std::size_t i = 0; i < 36; i += 4) odd.rgba[i + 3] = 255;
  odd.rgba[4 * 4] = 255;  // the centre texel's red
  const MipPyramid odd_levels(odd, false);
  REQUIRE(odd_levels.level_count() == 2);
  CHECK(odd_levels.level(1).width == 1);
  CHECK(static_cast<int>(odd_levels.level(1).rgba[0]) == static_cast<int>(std::lround(255.0 / 9.0)));
}

TEST_CASE("texture lod: lookups filter over the footprint as the sampler asks", "[unit][texture]") {
  Scene scene = checker_scene(64, 1);
  TextureSet textures(scene);
  TextureRef ref = scene.materials[0].base_color_texture;
  const glm::vec2 uv(0.3f, 0.6f);
  const UvFootprint wide{{8.0f / 64.0f, 0.0f}, {0.0f, 8.0f / 64.0f}};
  // A footprint of 8 texels over 1-texel checks: the linear mean, 0.5.
  CHECK(textures.sample(ref, uv, wide, true).r == Approx(0.5f).margin(0.01f));
  // Without a footprint, or with minFilter NEAREST/LINEAR (no mip-maps): one texel.
  const float point = textures.sample(ref, glm::vec2(0.5f / 64.0f, 0.5f / 64.0f), {}, true).r;
  CHECK((point == 0.0f || point == 1.0f));
  ref.mipmap = MipmapMode::none;
  ref.min_filter = FilterMode::nearest;
  const float unfiltered = textures.sample(ref, glm::vec2(0.5f / 64.0f, 0.5f / 64.0f), wide, true).r;
  CHECK((unfiltered == 0.0f || unfiltered == 1.0f));
  // Anisotropic: 16 texels along u, 1/4 texel along v, on checks 4 texels wide in v
  // (a checker of 4-texel squares): probes average along u only, keeping v sharp.
  Scene stripes = checker_scene(64, 4);
  TextureSet stripe_textures(stripes);
  const TextureRef stripe_ref = stripes.materials[0].base_color_texture;
  const UvFootprint thin{{16.0f / 64.0f, 0.0f}, {0.0f, 0.25f / 64.0f}};
  CHECK(stripe_textures.sample(stripe_ref, glm::vec2(0.5f, 2.0f / 64.0f), thin, true).r == Approx(0.5f).margin(0.02f));
}

TEST_CASE("texture lod: KHR_texture_transform scales the footprint with the coordinates", "[unit][texture]") {
  // A 4-texel footprint picks level 2 on a checker of 2-texel squares, whose
  // level 2 is uniform grey; scaled by 1/4 the footprint is one texel and the
  // lookup stays at level 0 (the black check at the origin).
  Scene scene = checker_scene(64, 2);
  const TextureSet textures(scene);
  TexCoords coords;
  coords.uv0 = glm::vec2(0.5f / 64.0f, 0.5f / 64.0f);
  coords.footprint0 = {{4.0f / 64.0f, 0.0f}, {0.0f, 4.0f / 64.0f}};
  TextureRef ref = scene.materials[0].base_color_texture;
  const float plain = sample_texture(textures, ref, coords, true).r;
  CHECK(plain > 0.2f);
  CHECK(plain < 0.8f);
  ref.transform = UvTransform{{0.0f, 0.0f}, 0.0f, {0.25f, 0.25f}};
  coords.uv0 *= 4.0f;
  CHECK(sample_texture(textures, ref, coords, true).r == Approx(0.0f).margin(1e-6f));
}

TEST_CASE("texture lod: a camera footprint has the pixel's size on the plane it hits", "[unit][texture]") {
  CameraPose pose;
  pose.position = {0.0, 0.0, 5.0};
  pose.rotation = look_at_rotation(pose.position, glm::dvec3(0.0), {0, 1, 0}, 0.0);
  pose.vfov_degrees = 40.0;
  const FrameCamera camera = make_frame_camera(pose, 200, 100);
  const glm::vec3 forward(camera.forward);
  const RayFootprint footprint = camera_footprint(camera, forward, 1.0f);
  const SurfaceFootprint on_plane = transfer_footprint(footprint, 5.0f, forward, {0.0f, 0.0f, 1.0f});
  const float pixel = static_cast<float>(2.0 * 5.0 * std::tan(glm::radians(20.0)) / 100.0);
  CHECK(glm::length(on_plane.dp_dx) == Approx(pixel).epsilon(1e-4));
  CHECK(glm::length(on_plane.dp_dy) == Approx(pixel).epsilon(1e-4));
  CHECK(on_plane.dp_dx.x > 0.0f);  // image x runs along the camera's right
  CHECK(on_plane.dp_dy.y < 0.0f);  // image y runs down
  // Tilted 60 degrees about x: the footprint stretches by 1 / cos 60 along y only.
  const glm::vec3 tilted(0.0f, std::sin(glm::radians(60.0f)), std::cos(glm::radians(60.0f)));
  const SurfaceFootprint slanted = transfer_footprint(footprint, 5.0f, forward, tilted);
  CHECK(glm::length(slanted.dp_dx) == Approx(pixel).epsilon(1e-4));
  CHECK(glm::length(slanted.dp_dy) == Approx(2.0f * pixel).epsilon(1e-3));
  CHECK(glm::dot(slanted.dp_dy, tilted) == Approx(0.0f).margin(1e-6));  // stays on the plane
  // A bounce continues as a round cone as wide as the beam: width + spread * t.
  const RayFootprint cone = continue_footprint(footprint, 5.0f, {1.0f, 0.0f, 0.0f});
  const SurfaceFootprint later = transfer_footprint(cone, 5.0f, {1.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f});
  CHECK(glm::length(later.dp_dx) == Approx(2.0f * pixel).epsilon(1e-3));
  CHECK(footprint_scale(1) == 1.0f);
  CHECK(footprint_scale(4) == 1.0f);
  CHECK(footprint_scale(16) == 0.5f);
  CHECK(footprint_scale(4096) == 0.125f);
}

TEST_CASE("texture lod: UV footprints follow the triangle's texture mapping", "[unit][texture]") {
  // A right triangle 2 m x 2 m mapped to UV [0, 1]^2: a 0.1 m step is 0.05 in UV.
  const SurfaceFootprint step{{0.1f, 0.0f, 0.0f}, {0.0f, 0.0f, 0.1f}};
  const UvFootprint uv = uv_footprint(step, {2.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 2.0f}, {0.0f, 0.0f}, {1.0f, 0.0f}, {0.0f, 1.0f});
  CHECK(uv.d_dx.x == Approx(0.05f));
  CHECK(uv.d_dx.y == Approx(0.0f).margin(1e-7));
  CHECK(uv.d_dy.y == Approx(0.05f));
  // Degenerate triangles give no footprint rather than infinities.
  const UvFootprint none = uv_footprint(step, {1.0f, 0.0f, 0.0f}, {2.0f, 0.0f, 0.0f}, {0.0f, 0.0f}, {1.0f, 0.0f}, {0.0f, 1.0f});
  CHECK(none.d_dx == glm::vec2(0.0f));
}
