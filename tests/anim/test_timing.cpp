// Shot timing: ease profiles, arc length, and constant-speed reparametrisation.
#include <catch2/catch.hpp>

#include <vector>

#include "camanim/anim/camera_track.hpp"
#include "camanim/anim/timing.hpp"
#include "test_helpers.hpp"

using namespace camanim;
using camanim::testing::Random;
using camanim::testing::distance;

namespace {

std::vector<CameraKey> random_track_keys(Random& random, std::size_t count) {
  std::vector<CameraKey> keys;
  double t = 0.0;
  for (std::size_t i = 0; i < count; ++i) {
    keys.push_back({t, random.vec3(), random.rotation(), random.uniform(20, 80)});
    t += random.uniform(0.3, 2.0);
  }
  return keys;
}

// Arc length between two track times by a dense polyline (independent of the table).
double polyline_length(const CameraTrack& track, double t0, double t1, int steps = 20000) {
  double length = 0.0;
  glm::dvec3 previous = track.pose_at(t0).position;
  for (int i = 1; i <= steps; ++i) {
    const glm::dvec3 p = track.pose_at(t0 + (t1 - t0) * i / steps).position;
    length += distance(previous, p);
    previous = p;
  }
  return length;
}

}  // namespace

TEST_CASE("timing: ease profile runs from 0 to 1 with a continuous trapezoidal rate", "[unit][timing]") {
  const EaseProfile ease{10.0, 2.0, 3.0};
  REQUIRE(ease.progress(0.0) == 0.0);
  REQUIRE(ease.progress(10.0) == Approx(1.0));
  REQUIRE(ease.rate(0.0) == 0.0);
  REQUIRE(ease.rate(10.0) == Approx(0.0).margin(1e-15));
  double previous = 0.0;
  double integral = 0.0;
  const int steps = 100000;
  for (int i = 1; i <= steps; ++i) {
    const double x = 10.0 * i / steps;
    REQUIRE(ease.progress(x) >= previous);
    previous = ease.progress(x);
    integral += ease.rate(x - 5e-5) * 1e-4;  // midpoint rule
  }
  REQUIRE(integral == Approx(1.0).epsilon(1e-6));
  REQUIRE(ease.rate(2.0) == Approx(ease.rate(5.0)));  // ramps meet the plateau
  REQUIRE(ease.rate(7.0) == Approx(ease.rate(5.0)));
  const EaseProfile linear{4.0, 0.0, 0.0};
  REQUIRE(linear.progress(1.0) == Approx(0.25));
}

TEST_CASE("timing: arc length of a straight segment is exact", "[unit][timing]") {
  const std::vector<CameraKey> keys{{0.0, glm::dvec3(0), Quat(1, 0, 0, 0), 45}, {2.0, glm::dvec3(3, 4, 0), Quat(1, 0, 0, 0), 45}};
  const CameraTrack track(keys, {});
  const ArcLengthTable table(track.position_segments());
  REQUIRE(table.total_length() == Approx(5.0).epsilon(1e-12));
}

TEST_CASE("timing: arc length table agrees with a dense polyline and inverts", "[unit][timing]") {
  Random random(31);
  const CameraTrack track(random_track_keys(random, 6), {});
  const ArcLengthTable table(track.position_segments());
  const double length = polyline_length(track, track.begin_time(), track.end_time());
  REQUIRE(table.total_length() == Approx(length).epsilon(1e-6));
  for (int i = 0; i <= 50; ++i) {
    const double s = table.total_length() * i / 50.0;
    REQUIRE(table.length_at(table.time_at_length(s)) == Approx(s).margin(1e-9 * table.total_length()));
  }
}

TEST_CASE("timing: constant-speed frames are equally spaced along the path to 1e-4 of its length", "[unit][timing]") {
  Random random(32);
  for (const TimingOptions& options : {TimingOptions{TimingMode::constant_speed, 0.0, 0.0}}) {
    const CameraTrack track(random_track_keys(random, 7), {});
    const ShotClock clock(track, options);
    const int frames = 120;
    std::vector<double> track_times;
    for (int f = 0; f <= frames; ++f) track_times.push_back(clock.track_time(clock.duration() * f / frames));
    const double total = clock.path_length();
    for (int f = 0; f < frames; ++f) {
      const double step = polyline_length(track, track_times[static_cast<std::size_t>(f)],
                                          track_times[static_cast<std::size_t>(f) + 1], 2000);
      REQUIRE(std::abs(step - total / frames) < 1e-4 * total);
    }
    REQUIRE(clock.speed(1.0) == Approx(total / clock.duration()));
  }
}

TEST_CASE("timing: ease-in and ease-out start and stop at rest and cover the whole path", "[unit][timing]") {
  Random random(33);
  const CameraTrack track(random_track_keys(random, 5), {});
  const ShotClock clock(track, {TimingMode::constant_speed, 1.0, 1.5});
  REQUIRE(clock.speed(0.0) == 0.0);
  REQUIRE(clock.speed(clock.duration()) == Approx(0.0).margin(1e-12));
  REQUIRE(clock.track_time(0.0) == Approx(track.begin_time()));
  REQUIRE(clock.track_time(clock.duration()) == Approx(track.end_time()));
  const ShotClock keys_clock(track, {TimingMode::keys, 1.0, 1.0});
  REQUIRE(keys_clock.speed(0.0) == 0.0);
}

TEST_CASE("timing: keys mode passes each key at its time", "[unit][timing]") {
  Random random(34);
  const auto keys = random_track_keys(random, 5);
  const CameraTrack track(keys, {});
  const ShotClock clock(track, {});
  for (const CameraKey& key : keys) REQUIRE(clock.track_time(key.time - keys.front().time) == Approx(key.time));
  REQUIRE(clock.speed(0.3) == Approx(glm::length(track.velocity_at(keys.front().time + 0.3))));
}

TEST_CASE("timing: constant speed on a zero-length path is refused", "[unit][timing]") {
  const std::vector<CameraKey> keys{{0.0, glm::dvec3(1), Quat(1, 0, 0, 0), 45}, {1.0, glm::dvec3(1), Quat(0, 1, 0, 0), 45}};
  const CameraTrack track(keys, {});
  REQUIRE_THROWS_AS(ShotClock(track, {TimingMode::constant_speed, 0.0, 0.0}), std::invalid_argument);
  REQUIRE_NOTHROW(ShotClock(track, {}));
}
