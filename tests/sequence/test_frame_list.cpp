// --frames lists and -o output patterns.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "camanim/base/errors.hpp"
#include "camanim/sequence/frame_list.hpp"

using namespace camanim;

namespace {

std::vector<int> iota(int first, int last, int step = 1) {
  std::vector<int> frames;
  for (int f = first; f <= last; f += step) frames.push_back(f);
  return frames;
}

}  // namespace

TEST_CASE("frames: empty text and 'all' select every frame", "[unit][frames]") {
  CHECK(parse_frame_list("", 5) == iota(0, 4));
  CHECK(parse_frame_list("   ", 5) == iota(0, 4));
  CHECK(parse_frame_list("all", 3) == iota(0, 2));
  CHECK(parse_frame_list(" all ", 3) == iota(0, 2));
  CHECK(parse_frame_list("all", 0).empty());
}

TEST_CASE("frames: single frames, ranges and steps", "[unit][frames]") {
  CHECK(parse_frame_list("7", 240) == std::vector<int>{7});
  CHECK(parse_frame_list("0", 1) == std::vector<int>{0});
  CHECK(parse_frame_list("3-6", 240) == iota(3, 6));
  CHECK(parse_frame_list("5-5", 240) == std::vector<int>{5});
  CHECK(parse_frame_list("200-230:5", 240) == iota(200, 230, 5));
  CHECK(parse_frame_list("0-10:4", 240) == std::vector<int>{0, 4, 8});  // stops before the end
  CHECK(parse_frame_list("0-239", 240) == iota(0, 239));

  std::vector<int> expected = iota(1, 100);
  expected.push_back(120);
  for (int f : iota(200, 230, 5)) expected.push_back(f);
  CHECK(parse_frame_list("1-100,120,200-230:5", 240) == expected);
}

TEST_CASE("frames: open ranges and Blender's A..B", "[unit][frames]") {
  CHECK(parse_frame_list("230-", 240) == iota(230, 239));
  CHECK(parse_frame_list("230..", 240) == iota(230, 239));
  CHECK(parse_frame_list("1..3", 240) == iota(1, 3));
  CHECK(parse_frame_list(" 1 .. 3 ", 240) == iota(1, 3));
  CHECK(parse_frame_list("200-:10", 240) == iota(200, 239, 10));
  CHECK(parse_frame_list("0..10:5", 240) == std::vector<int>{0, 5, 10});
  CHECK(parse_frame_list("239-", 240) == std::vector<int>{239});
  CHECK_THROWS_WITH(parse_frame_list("240-", 240), "--frames: frame 240 is beyond the shot's last frame 239");
  CHECK_THROWS_WITH(parse_frame_list("3..1", 240), "--frames: '3..1': range end before start");
  CHECK_THROWS_WITH(parse_frame_list("..5", 240), Catch::Contains("'..5': missing range start"));
  CHECK_THROWS_WITH(parse_frame_list("1...5", 240), Catch::Contains("bad range end '.5'"));
}

TEST_CASE("frames: spaces allowed, result sorted and unique", "[unit][frames]") {
  CHECK(parse_frame_list(" 10 , 2 - 4 : 2 ,3, 10 ", 20) == std::vector<int>{2, 3, 4, 10});
  CHECK(parse_frame_list("9,1-3,2", 20) == std::vector<int>{1, 2, 3, 9});
  CHECK(parse_frame_list("+4", 20) == std::vector<int>{4});
}

TEST_CASE("frames: malformed lists are InputErrors quoting the item", "[unit][frames]") {
  // Found by fuzz_frame_list: "+-" slipped a negative start past the sign check
  // and the range then expanded to 722 million frames.
  CHECK_THROWS_WITH(parse_frame_list("+-722000210..1", 1000), "--frames: '+-722000210..1': bad range start '+-722000210'");
  CHECK_THROWS_WITH(parse_frame_list("+-3", 1000), "--frames: '+-3': bad range start '+'");
  using Catch::Contains;
  CHECK_THROWS_WITH(parse_frame_list("300-200", 400), "--frames: '300-200': range end before start");
  CHECK_THROWS_WITH(parse_frame_list("500", 240), "--frames: frame 500 is beyond the shot's last frame 239");
  CHECK_THROWS_WITH(parse_frame_list("200-300:5", 240),
                    "--frames: '200-300:5': frame 300 is beyond the shot's last frame 239 "
                    "(write '200-' for frames 200 to the end)");
  CHECK_THROWS_WITH(parse_frame_list("1-10:0", 240), Contains("'1-10:0': bad step '0'"));
  CHECK_THROWS_WITH(parse_frame_list("1-10:-2", 240), Contains("bad step '-2'"));
  CHECK_THROWS_WITH(parse_frame_list("1-10:x", 240), Contains("bad step 'x'"));
  CHECK_THROWS_WITH(parse_frame_list("1-10:", 240), Contains("bad step ''"));
  CHECK_THROWS_WITH(parse_frame_list("4:2", 240), "--frames: '4:2': a step needs a range (A-B:S)");
  CHECK_THROWS_WITH(parse_frame_list("-5", 240), Contains("'-5': negative frame"));
  CHECK_THROWS_WITH(parse_frame_list("-5-10", 240), Contains("negative range start"));
  CHECK_THROWS_WITH(parse_frame_list("5--3", 240), Contains("negative range end"));
  CHECK_THROWS_WITH(parse_frame_list("abc", 240), "--frames: 'abc': bad frame 'abc'");
  CHECK_THROWS_WITH(parse_frame_list("1.5", 240), Contains("bad frame '1.5'"));
  CHECK_THROWS_WITH(parse_frame_list("1,,2", 240), Contains("empty item"));
  CHECK_THROWS_WITH(parse_frame_list("1,", 240), Contains("empty item"));
  CHECK_THROWS_WITH(parse_frame_list("99999999999", 240), Contains("frame too large"));
  CHECK_THROWS_WITH(parse_frame_list("1-3 4", 240), Contains("bad range end '3 4'"));
  CHECK_THROWS_WITH(parse_frame_list("0", 0), "--frames: frame 0 is beyond the shot, which has no frames");
  CHECK_THROWS_AS(parse_frame_list("0-1:1:1", 240), InputError);
}

TEST_CASE("frames: output patterns with #### and %0Nd", "[unit][frames]") {
  CHECK(frame_output_path("frame_####.png", 7) == "frame_0007.png");
  CHECK(frame_output_path("out/frame_####.png", 11) == "out/frame_0011.png");
  CHECK(frame_output_path("f#.png", 42) == "f42.png");  // wider than the padding: printed in full
  CHECK(frame_output_path("f##.exr", 12345) == "f12345.exr");
  CHECK(frame_output_path("frame_%04d.png", 7) == "frame_0007.png");
  CHECK(frame_output_path("frame_%d.png", 7) == "frame_7.png");
  CHECK(frame_output_path("frame_%06d.tif", 123) == "frame_000123.tif");
  CHECK(frame_output_path("100%%_%03d.png", 5) == "100%_005.png");
  CHECK(frame_output_path("####", 0) == "0000");
  CHECK_NOTHROW(validate_frame_pattern("shot/####.jpg"));
}

TEST_CASE("frames: patterns need exactly one supported placeholder", "[unit][frames]") {
  CHECK_THROWS_WITH(frame_output_path("x.png", 1), "-o: pattern 'x.png' has no frame placeholder (#### or %04d)");
  CHECK_THROWS_WITH(frame_output_path("100%%.png", 1), Catch::Contains("has no frame placeholder"));
  CHECK_THROWS_WITH(frame_output_path("##_##.png", 1),
                    "-o: pattern '##_##.png' has more than one frame placeholder");
  CHECK_THROWS_WITH(frame_output_path("#_%04d.png", 1), Catch::Contains("more than one"));
  CHECK_THROWS_WITH(frame_output_path("f_%s.png", 1), Catch::Contains("unsupported placeholder"));
  CHECK_THROWS_WITH(frame_output_path("f_%4d.png", 1), Catch::Contains("unsupported placeholder"));
  CHECK_THROWS_WITH(frame_output_path("f_%0d.png", 1), Catch::Contains("unsupported placeholder"));
  CHECK_THROWS_WITH(frame_output_path("f_%", 1), Catch::Contains("unsupported placeholder"));
  CHECK_THROWS_AS(validate_frame_pattern("plain.png"), InputError);
}
