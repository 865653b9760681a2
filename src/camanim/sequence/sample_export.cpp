#include "camanim/sequence/sample_export.hpp"

#include "camanim/base/name_table.hpp"
#include "camanim/base/text.hpp"

namespace camanim {

std::optional<SampleFormat> parse_sample_format(std::string_view name) { return value_in(kSampleFormats, name); }

namespace {

void write_jsonl(const PathSample& s, std::ostream& out) {
  const Quat q = short_arc(s.pose.rotation);
  const auto& p = s.pose.position;
  out << "{\"frame\":" << s.frame << ",\"time\":" << format_double(s.time) << ",\"position\":["
      << format_double(p.x) << ',' << format_double(p.y) << ',' << format_double(p.z) << "],\"rotation\":["
      << format_double(q.x) << ',' << format_double(q.y) << ',' << format_double(q.z) << ','
      << format_double(q.w) << "],\"vfov\":" << format_double(s.pose.vfov_degrees)
      << ",\"speed\":" << format_double(s.speed) << "}\n";
}

void write_csv(const PathSample& s, std::ostream& out) {
  const Quat q = short_arc(s.pose.rotation);
  const auto& p = s.pose.position;
  out << s.frame << ',' << format_double(s.time) << ',' << format_double(p.x) << ',' << format_double(p.y) << ','
      << format_double(p.z) << ',' << format_double(q.x) << ',' << format_double(q.y) << ','
      << format_double(q.z) << ',' << format_double(q.w) << ',' << format_double(s.pose.vfov_degrees) << ','
      << format_double(s.speed) << '\n';
}

}  // namespace

void write_samples(const Shot& shot, SampleFormat format, std::ostream& out) {
  if (format == SampleFormat::csv) out << "frame,time,px,py,pz,qx,qy,qz,qw,vfov,speed\n";
  for (int frame = 0; frame < shot.frame_count(); ++frame) {
    const PathSample sample = shot.sample(frame);
    if (format == SampleFormat::csv)
      write_csv(sample, out);
    else
      write_jsonl(sample, out);
  }
}

}  // namespace camanim
