// The outputs of a regression run: a terminal table, a self-contained HTML folder
// (new | reference | diff, worst first) and JUnit XML for CI systems.
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "camanim/base/errors.hpp"
#include "camanim/base/text.hpp"
#include "camanim/regress/regress.hpp"
#include "camanim/base/files.hpp"

namespace camanim {

namespace {

std::vector<const Outcome*> worst_first(const RegressRun& run) {
  std::vector<const Outcome*> sorted;
  for (const Outcome& o : run.outcomes) sorted.push_back(&o);
  std::stable_sort(sorted.begin(), sorted.end(), [](const Outcome* a, const Outcome* b) { return a->badness() > b->badness(); });
  return sorted;
}

std::string fixed(double value, int digits) {
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  std::ostringstream text;
  text << std::fixed << std::setprecision(digits) << value;
  return text.str();
}

std::string general(double value) {
  std::ostringstream text;
  text << std::setprecision(3) << value;
  return text.str();
}

std::string frame_label(const Outcome& o) { return o.frame < 0 ? "poses" : std::to_string(o.frame); }

std::string escape_xml(std::string_view text) {
  std::string out;
  for (char ch : text) {
    switch (ch) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        // XML 1.0 forbids most control characters.
        if (static_cast<unsigned char>(ch) < 0x20 && ch != '\n' && ch != '\t' && ch != '\r') out += ' ';
        else out += ch;
    }
  }
  return out;
}

std::string metrics_text(const Outcome& o) {
  std::ostringstream text;
  if (o.compare) {
    const CompareResult& r = *o.compare;
    text << "max " << general(r.max_error) << " at " << r.max_x << "," << r.max_y << " ch " << r.max_channel << "; mean "
         << general(r.mean_error) << "; RMS " << general(r.rms_error) << "; PSNR " << fixed(r.psnr, 1) << " dB; SSIM "
         << fixed(r.ssim, 5) << "; over fail " << r.pixels_over_fail << " (" << general(r.percent_over_fail())
         << "%), over warn " << r.pixels_over_warn;
  }
  if (o.poses)
    text << "max position " << general(o.poses->max_position_error) << " units, orientation "
         << general(o.poses->max_orientation_error) << " deg, vfov " << general(o.poses->max_vfov_error) << " deg over "
         << o.poses->frames << " frames";
  return text.str();
}

}  // namespace

void print_regress_table(const RegressRun& run, std::ostream& out) {
  std::size_t case_width = 4;
  for (const Outcome& o : run.outcomes) case_width = std::max(case_width, o.case_name.size());
  const int w = static_cast<int>(case_width);
  out << std::left << std::setw(w) << "case" << "  " << std::setw(5) << "frame" << "  " << std::setw(7) << "status" << "  "
      << std::right << std::setw(9) << "max err" << "  " << std::setw(8) << "fail %" << "  " << std::setw(7) << "PSNR" << "  "
      << std::setw(7) << "SSIM" << "  " << std::setw(6) << "|z|" << "  " << std::left << "note\n";
  for (const Outcome* o : worst_first(run)) {
    out << std::left << std::setw(w) << o->case_name << "  " << std::setw(5) << frame_label(*o) << "  " << std::setw(7)
        << to_string(o->status) << "  " << std::right;
    if (o->compare) {
      out << std::setw(9) << general(o->compare->max_error) << "  " << std::setw(8) << fixed(o->compare->percent_over_fail(), 3)
          << "  " << std::setw(7) << fixed(o->compare->psnr, 1) << "  " << std::setw(7) << fixed(o->compare->ssim, 4);
    } else if (o->poses) {
      out << std::setw(9) << general(o->poses->max_position_error) << "  " << std::setw(8) << "-" << "  " << std::setw(7) << "-"
          << "  " << std::setw(7) << "-";
    } else {
      out << std::setw(9) << "-" << "  " << std::setw(8) << "-" << "  " << std::setw(7) << "-" << "  " << std::setw(7) << "-";
    }
    out << "  " << std::setw(6) << (o->statistical ? fixed(o->statistical->max_abs_z, 2) : "-") << "  " << std::left
        << o->message << '\n';
  }
  const int failures = run.failures();
  out << "regress: " << count_of(run.outcomes.size(), "check") << ", " << failures << " failed, "
      << count_of(run.changed.size(), "file") << " written; " << count_of(run.scenes_loaded, "scene") << " loaded, "
      << count_of(run.bvh_builds, "BVH build") << ", "
      << fixed(run.seconds, 2) << " s\n";
}

std::string regress_junit_xml(const RegressRun& run, const Manifest& manifest) {
  std::vector<std::string> order;
  for (const Outcome& o : run.outcomes)
    if (std::find(order.begin(), order.end(), o.case_name) == order.end()) order.push_back(o.case_name);
  std::ostringstream xml;
  double total_seconds = 0.0;
  for (const Outcome& o : run.outcomes) total_seconds += o.seconds;
  xml << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  xml << "<testsuites name=\"" << escape_xml("camanim regress " + manifest.file.string()) << "\" tests=\""
      << run.outcomes.size() << "\" failures=\"" << run.failures() << "\" errors=\"0\" time=\"" << fixed(total_seconds, 3)
      << "\">\n";
  for (const std::string& name : order) {
    int tests = 0, failures = 0;
    double seconds = 0.0;
    for (const Outcome& o : run.outcomes)
      if (o.case_name == name) {
        ++tests;
        failures += o.failed() ? 1 : 0;
        seconds += o.seconds;
      }
    xml << "  <testsuite name=\"" << escape_xml(name) << "\" tests=\"" << tests << "\" failures=\"" << failures
        << "\" errors=\"0\" skipped=\"0\" time=\"" << fixed(seconds, 3) << "\">\n";
    for (const Outcome& o : run.outcomes) {
      if (o.case_name != name) continue;
      const std::string test = o.frame < 0 ? "poses" : "frame_" + std::to_string(o.frame);
      xml << "    <testcase classname=\"regress." << escape_xml(name) << "\" name=\"" << test << "\" time=\""
          << fixed(o.seconds, 3) << "\"";
      const std::string metrics = metrics_text(o);
      if (o.failed()) {
        xml << ">\n      <failure type=\"" << to_string(o.status) << "\" message=\"" << escape_xml(o.message) << "\">"
            << escape_xml(metrics) << "</failure>\n    </testcase>\n";
      } else if (!metrics.empty() || !o.message.empty()) {
        xml << ">\n      <system-out>" << escape_xml(o.message + (o.message.empty() ? "" : "\n") + metrics)
            << "</system-out>\n    </testcase>\n";
      } else {
        xml << "/>\n";
      }
    }
    xml << "  </testsuite>\n";
  }
  xml << "</testsuites>\n";
  return xml.str();
}

namespace {

std::string html_report(const RegressRun& run, const Manifest& manifest) {
  std::ostringstream html;
  const int failures = run.failures();
  html << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>camanim regress: "
       << escape_xml(manifest.file.filename().string()) << "</title>\n<style>\n"
       << "body{font-family:sans-serif;margin:1.5em;background:#fafafa;color:#222}\n"
       << "h1{font-size:1.4em} .summary{margin-bottom:1em}\n"
       << ".case{border:1px solid #ccc;background:#fff;margin:0 0 1em 0;padding:.6em .8em;border-left:8px solid #4a4}\n"
       << ".case.fail,.case.missing{border-left-color:#d33} .case.warn{border-left-color:#db3}"
       << " .case.created,.case.updated{border-left-color:#38d}\n"
       << ".title{font-weight:bold;margin-bottom:.3em} .status{display:inline-block;padding:0 .5em;border-radius:3px;color:#fff;"
          "background:#4a4;margin-right:.5em}\n"
       << ".fail .status,.missing .status{background:#d33} .warn .status{background:#b91}"
       << " .created .status,.updated .status{background:#38d}\n"
       << ".images{display:flex;gap:8px;flex-wrap:wrap} figure{margin:0} figcaption{font-size:.8em;color:#555}\n"
       << "img{width:400px;image-rendering:pixelated;border:1px solid #999;background:#000}\n"
       << ".metrics,.message{font-size:.85em;font-family:monospace;margin:.3em 0}\n"
       << "</style></head><body>\n";
  html << "<h1>camanim regress: " << escape_xml(manifest.file.string()) << "</h1>\n";
  if (!manifest.description.empty()) html << "<p>" << escape_xml(manifest.description) << "</p>\n";
  html << "<p class=\"summary\"><b>" << run.outcomes.size() << "</b> checks, <b>" << failures << "</b> failed, "
       << run.changed.size() << " files written, " << fixed(run.seconds, 2)
       << " s. Worst first. Diff images show |new - reference| amplified (diff_scale) and sRGB-encoded.</p>\n";
  if (!run.changed.empty()) {
    html << "<p>Written under --update:</p><ul>\n";
    for (const std::string& line : run.changed) html << "<li><code>" << escape_xml(line) << "</code></li>\n";
    html << "</ul>\n";
  }
  for (const Outcome* o : worst_first(run)) {
    std::string status(to_string(o->status));
    std::transform(status.begin(), status.end(), status.begin(), [](char ch) { return static_cast<char>(std::tolower(ch)); });
    html << "<div class=\"case " << status << "\"><div class=\"title\"><span class=\"status\">" << to_string(o->status)
         << "</span>" << escape_xml(o->case_name) << " &middot; " << (o->frame < 0 ? "pose golden" : "frame " + std::to_string(o->frame))
         << "</div>\n";
    if (!o->message.empty()) html << "<div class=\"message\">" << escape_xml(o->message) << "</div>\n";
    const std::string metrics = metrics_text(*o);
    if (!metrics.empty()) html << "<div class=\"metrics\">" << escape_xml(metrics) << "</div>\n";
    if (!o->new_image.empty()) {
      html << "<div class=\"images\">";
      const auto figure = [&](const std::string& file, const char* caption) {
        if (file.empty())
          html << "<figure><div style=\"width:400px;padding:2em 0;text-align:center;border:1px dashed #999\">no " << caption
               << "</div><figcaption>" << caption << "</figcaption></figure>";
        else
          html << "<figure><a href=\"" << escape_xml(file) << "\"><img src=\"" << escape_xml(file) << "\" alt=\"" << caption
               << "\"></a><figcaption>" << caption << "</figcaption></figure>";
      };
      figure(o->new_image, "new");
      figure(o->reference_image, "reference");
      figure(o->diff_image, "diff");
      html << "</div>\n";
    }
    html << "</div>\n";
  }
  html << "</body></html>\n";
  return html.str();
}

}  // namespace

void write_regress_outputs(const RegressRun& run, const Manifest& manifest, const RegressOptions& options) {
  if (!options.report_dir.empty()) write_file_atomically(options.report_dir / "index.html", html_report(run, manifest));
  if (!options.junit_file.empty()) write_file_atomically(options.junit_file, regress_junit_xml(run, manifest));
}

}  // namespace camanim
