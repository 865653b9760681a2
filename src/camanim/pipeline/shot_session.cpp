#include "camanim/pipeline/shot_session.hpp"

#include "camanim/pipeline/shot_fingerprint.hpp"
#include "camanim/base/text.hpp"
#include "camanim/denoise/denoise.hpp"

namespace camanim {

namespace {

// The mean of the batches (colour and alpha, no AOVs): the frame's best estimate.
FrameBuffer mean_of_batches(const std::vector<FrameBuffer>& batches) {
  FrameBuffer mean;
  mean.width = batches.front().width;
  mean.height = batches.front().height;
  mean.rgba.assign(batches.front().rgba.size(), 0.0f);
  for (const FrameBuffer& batch : batches)
    for (std::size_t i = 0; i < mean.rgba.size(); ++i) mean.rgba[i] += batch.rgba[i];
  for (float& value : mean.rgba) value /= static_cast<float>(batches.size());
  return mean;
}

}  // namespace

std::uint64_t batch_seed(std::uint64_t seed, int batch) {
  // SplitMix64 (Steele, Lea, Flood 2014) of the seed offset by the batch.
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (static_cast<std::uint64_t>(batch) + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

ShotSession::ShotSession(ShotPlan plan, SceneLibrary& library, std::ostream& log)
    : plan_(std::move(plan)),
      thread_limit_(plan_.spec().threads),
      scene_(library.get(plan_.spec(), log)),
      settings_(effective_render_settings(plan_.spec())) {
  const Scene& scene = *scene_.scene;
  animator_ = std::make_unique<SceneAnimator>(scene, choose_clips(scene, plan_.spec().animation, plan_.spec().animation_source));
  // Said once per shot: what an animation moves that camanim leaves at rest.
  if (const std::size_t lights = animator_->animated_lights().size(); lights > 0)
    log << "camanim: warning: " << scene.source << ": " << count_of(lights, "light") << " on animated nodes "
        << (lights == 1 ? "stays" : "stay") << " where the scene places it at rest (lights do not follow animation)\n";
  std::size_t emissive = 0;
  for (int instance : animator_->animated_instances())
    for (const MeshPrimitive& primitive : scene.meshes[static_cast<std::size_t>(scene.instances[static_cast<std::size_t>(instance)].mesh)].primitives) {
      const Material& material = render_scene().geometry().material_of(primitive);
      if (glm::dot(material.emissive_factor, glm::vec3(1.0f)) > 0.0f) {
        ++emissive;
        break;
      }
    }
  if (emissive > 0)
    log << "camanim: warning: " << scene.source << ": " << count_of(emissive, "emissive instance") << " on animated nodes "
        << (emissive == 1 ? "lights" : "light") << " the scene from the rest pose (seen directly, it moves)\n";
}

void ShotSession::pose_scene(int frame, FrameStats* stats) const {
  if (!scene_.render_scene->animatable()) return;
  const ShotPlan::SceneWindow window = plan_.scene_window(frame);
  const render::MotionUpdateStats update = scene_.render_scene->pose(*animator_, window.start, window.end, window.instant);
  if (stats) {
    stats->motion_seconds = update.seconds + update.evaluation_seconds;
    stats->moved_instances = update.instances;
  }
}

void ShotSession::pose_at_shot_time(double shot_time) const {
  if (!scene_.render_scene->animatable()) return;
  const double t = shot_time + plan_.spec().scene_time_offset;
  scene_.render_scene->pose(*animator_, t, t, true);
}

RenderedFrame ShotSession::render(int frame, std::uint64_t seed) const {
  RenderedFrame result;
  render(frame, seed, result);
  return result;
}

void ShotSession::render(int frame, std::uint64_t seed, RenderedFrame& result, const TileProgress& progress) const {
  result.frame = frame;
  result.stats = {};
  result.batches.clear();
  pose_scene(frame, &result.stats);
  result.sample = plan_.shot().sample(frame);
  result.camera = shot_camera(plan_.path(), result.sample, plan_.width(), plan_.height());
  const std::optional<double> focus = auto_focus(result.camera);
  if (focus) result.camera.focus_distance = *focus;
  result.seed = seed;
  RenderSettings settings = settings_;
  settings.seed = seed;
  const std::optional<CameraMotion> motion = plan_.motion(frame, focus);
  const CameraMotion* moving = motion ? &*motion : nullptr;
  const int batches = plan_.spec().batches;
  if (batches <= 1 && plan_.spec().denoise) {
    RenderSettings with_features = settings;
    with_features.aov_depth = with_features.aov_normal = with_features.aov_albedo = with_features.aov_variance =
        with_features.aov_specular = true;
    FrameBuffer image = render_frame(render_scene(), result.camera, with_features, frame, &result.stats, moving, progress);
    result.image = denoise::denoise_buffer(image, result.camera, settings.transparent_background, {});
    if (!settings.aov_depth) result.image.depth.clear();
    if (!settings.aov_normal) result.image.normal.clear();
    if (!settings.aov_albedo) result.image.albedo.clear();
    if (!settings.aov_variance) result.image.variance.clear();
    if (!settings.aov_specular)
      for (std::vector<float>* values : {&result.image.diffuse, &result.image.specular, &result.image.diffuse_half,
                                         &result.image.specular_half})
        values->clear();
    return;
  }
  if (batches <= 1) {
    render_frame(render_scene(), result.camera, settings, frame, result.image, &result.stats, moving, progress);
    return;
  }
  settings.spp = settings.samples_per_pixel() / batches;
  for (int k = 0; k < batches; ++k) {
    settings.seed = batch_seed(seed, k);
    FrameStats stats;
    TileProgress batch_progress;
    if (progress) batch_progress = [&progress, k, batches](int done, int total) { progress(k * total + done, batches * total); };
    result.batches.push_back(render_frame(render_scene(), result.camera, settings, frame, &stats, moving, batch_progress));
    result.stats.seconds += stats.seconds;
    result.stats.rays += stats.rays;
    result.stats.nonfinite_samples += stats.nonfinite_samples;
  }
  result.image = mean_of_batches(result.batches);
}

FrameBuffer ShotSession::render_view(const FrameCamera& camera, int frame) const {
  pose_scene(frame);
  return render_frame(render_scene(), camera, settings_, frame);
}

std::optional<double> ShotSession::auto_focus(const FrameCamera& camera) const {
  if (plan_.path().focus != FocusMode::auto_depth) return std::nullopt;
  const std::optional<double> depth = centre_depth(render_scene(), camera);
  if (!depth || !(*depth >= kMinFocusDistance)) return std::nullopt;
  return depth;
}

glm::vec4 ShotSession::render_pixel(int frame, int x, int y) const {
  pose_scene(frame);
  FrameCamera frame_camera = plan_.camera(frame);
  const std::optional<double> focus = auto_focus(frame_camera);
  if (focus) frame_camera.focus_distance = *focus;
  const std::optional<CameraMotion> motion = plan_.motion(frame, focus);
  return camanim::render_pixel(render_scene(), frame_camera, settings_, frame, x, y, motion ? &*motion : nullptr);
}

std::string ShotSession::settings_text(std::string_view extra) const { return shot_settings_text(plan_, extra); }

std::string ShotSession::fingerprint(int frame, std::string_view extra) const {
  return frame_fingerprint(plan_, scene_.content_hash, frame, extra);
}

FrameMetadata ShotSession::metadata(const RenderedFrame& frame, std::string_view extra) const {
  FrameMetadata metadata;
  metadata.frame = frame.frame;
  metadata.time = frame.sample.time;
  metadata.fps = plan_.shot().fps();
  const glm::dvec3& position = frame.sample.pose.position;
  metadata.position = {position.x, position.y, position.z};
  metadata.rotation_xyzw = quat_to_xyzw(short_arc(frame.sample.pose.rotation));
  metadata.vfov_degrees = frame.sample.pose.vfov_degrees;
  metadata.fingerprint = fingerprint(frame.frame, extra);
  metadata.settings = settings_text(extra);
  return metadata;
}

}  // namespace camanim
